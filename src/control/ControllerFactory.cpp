#include <siftvs/control/ControllerFactory.h>

#include <cmath>
#include <sstream>
#include <tuple>

#include <siftvs/Exception.h>

#include "ImageMomentsController.h"
#include "MomentController.h"
#include "PhotometricController.h"
#include "PointIbvsController.h"
#include "PointStageController.h"

#include "Numeric.h"

namespace siftvs::control
{
namespace
{

// the MomentServo scheme of a SIFT-moment method
Scheme schemeOf(const ControllerConfig &config)
{
  const bool decoupled = config.method.scheme == FeatureScheme::Decoupled;
  if (config.dof == 4) {
    return decoupled ? Scheme::Decoupled4Dof : Scheme::Coupled4Dof;
  }
  return decoupled ? Scheme::Decoupled6Dof : Scheme::Coupled6Dof;
}


// a MomentController configured like the baselines
std::unique_ptr<TwistController> makeMomentController(const ControllerConfig &config)
{
  auto controller = std::make_unique<MomentController>(
      schemeOf(config), config.method.oneToOne ? Controller::OneToOne : Controller::FullInteraction);
  MomentServo &servo = controller->servo();
  servo.setLambda(config.gain);
  servo.setDesiredDepth(config.desiredDepth);
  servo.setVelocityLimits(config.maxLinear, config.maxAngular);
  servo.setDepthMode(config.depth);
  servo.setOutlierRejection(config.robust);
  servo.setScaleMode(config.depthFeature);
  if (!config.featureGains.empty()) {
    vpColVector gains(static_cast<unsigned int>(config.featureGains.size()));
    for (unsigned int k = 0; k < gains.size(); ++k) {
      gains[k] = config.featureGains[k];
    }
    servo.setFeatureGains(gains); // throws for a wrong count
  }
  if (config.finalStage == FinalStage::Points) {
    return std::make_unique<PointStageController>(
        std::move(controller), config.finalStageError,
        std::make_unique<PointIbvsController>(
            BaselineSettings{config.dof, config.gain, config.desiredDepth, config.maxLinear, config.maxAngular}));
  }
  return controller;
}

} // namespace


// "decoupled:full", ..., "points", "moments"
Method Method::parse(const std::string &name)
{
  const std::size_t colon = name.find(':');
  const std::string controller = colon == std::string::npos ? "" : name.substr(colon + 1);
  for (const EnumName<FeatureScheme> &entry : EnumNames<FeatureScheme>::table) {
    if (name.compare(0, colon, entry.name) != 0) {
      continue;
    }
    Method method;
    method.scheme = entry.value;
    const bool momentScheme = entry.value == FeatureScheme::Decoupled || entry.value == FeatureScheme::Coupled;
    if (colon == std::string::npos || (momentScheme && (controller == "full" || controller == "one-to-one"))) {
      method.oneToOne = controller == "one-to-one";
      return method;
    }
  }
  throw Exception(Exception::Code::InvalidArgument,
                  "unknown method '" + name +
                      "' (decoupled:full, decoupled:one-to-one, coupled:full, coupled:one-to-one, points, moments, "
                      "photometric)");
}


// comma-separated names
std::vector<Method> Method::parseList(const std::string &names)
{
  std::vector<Method> methods;
  std::stringstream stream(names);
  std::string item;
  while (std::getline(stream, item, ',')) {
    methods.push_back(parse(item));
  }
  if (methods.empty()) {
    throw Exception(Exception::Code::InvalidArgument, "no method given");
  }
  return methods;
}


// every method
std::vector<Method> Method::all()
{
  return {{FeatureScheme::Decoupled, false},  {FeatureScheme::Decoupled, true}, {FeatureScheme::Coupled, false},
          {FeatureScheme::Coupled, true},     {FeatureScheme::Points, false},   {FeatureScheme::Moments, false},
          {FeatureScheme::Photometric, false}};
}


// the canonical name
std::string Method::name() const
{
  const bool momentScheme = scheme == FeatureScheme::Decoupled || scheme == FeatureScheme::Coupled;
  return nameOf(scheme) + (momentScheme ? (oneToOne ? ":one-to-one" : ":full") : "");
}


namespace
{

// what a ViSP baseline does not take, as one tuple: configFor() resets it and makeController() compares it
template <typename Config>
auto siftMomentSettings(Config &c)
{
  return std::tie(c.method.oneToOne, c.featureGains, c.depth, c.robust, c.depthFeature, c.finalStage,
                  c.finalStageError);
}

bool isBaseline(FeatureScheme scheme)
{
  return scheme == FeatureScheme::Points || scheme == FeatureScheme::Moments || scheme == FeatureScheme::Photometric;
}

} // namespace


// a baseline gets the defaults of the SIFT-moment settings
ControllerConfig configFor(const Method &method, ControllerConfig config)
{
  config.method = method;
  if (isBaseline(method.scheme)) {
    const ControllerConfig defaults;
    siftMomentSettings(config) = siftMomentSettings(defaults);
  }
  if (method.scheme == FeatureScheme::Photometric) {
    config.gain = kPhotometricGain; // its schedule is ViSP's example's, lambda included
  }
  return config;
}


// the controller for a configuration
std::unique_ptr<TwistController> makeController(const ControllerConfig &config)
{
  if (config.dof != 4 && config.dof != 6) {
    throw Exception(Exception::Code::InvalidArgument, "the number of servoed axes (dof) must be 4 or 6");
  }
  if (config.desiredDepth == 0.0) {
    throw Exception(Exception::Code::NotInitialized,
                    "ControllerConfig::desiredDepth is not set: give Z*, the target's depth along the optical axis "
                    "at the reference pose, m");
  }
  for (double value : {config.gain, config.desiredDepth, config.maxLinear, config.maxAngular, config.finalStageError}) {
    if (!detail::isPositiveFinite(value)) {
      throw Exception(Exception::Code::InvalidArgument,
                      "the gain, the desired depth, the speed limits and the final stage's threshold must be finite "
                      "and > 0");
    }
  }
  if (config.depth == DepthMode::UserPlane) { // a configuration holds no plane to use
    throw Exception(Exception::Code::InvalidArgument,
                    "depth: a user plane is set on MomentServo (setDepthPlane), not through a ControllerConfig; "
                    "choose desired, scale or plane");
  }
  switch (config.method.scheme) {
  case FeatureScheme::Decoupled:
  case FeatureScheme::Coupled:
    return makeMomentController(config);
  case FeatureScheme::Points:
  case FeatureScheme::Moments:
  case FeatureScheme::Photometric:
    break;
  }
  const ControllerConfig accepted = configFor(config.method, config);
  if (siftMomentSettings(config) != siftMomentSettings(accepted)) {
    throw Exception(Exception::Code::InvalidArgument, "the one-to-one controller, feature gains, depth from scale, "
                                                      "robust means, a depth feature and a final stage other than the "
                                                      "default apply to the SIFT-moment schemes (decoupled, coupled) "
                                                      "only");
  }
  const BaselineSettings settings{config.dof, config.gain, config.desiredDepth, config.maxLinear, config.maxAngular};
  if (config.method.scheme == FeatureScheme::Points) {
    return std::make_unique<PointIbvsController>(settings);
  }
  if (config.method.scheme == FeatureScheme::Photometric) {
    if (!config.referenceImage) {
      throw Exception(Exception::Code::NotInitialized,
                      "photometric: ControllerConfig::referenceImage (and camera) must hold the reference image");
    }
    if (!config.camera) { // ViSP's default intrinsics would servo on the wrong geometry without a word
      throw Exception(Exception::Code::NotInitialized,
                      "photometric: ControllerConfig::camera must hold the intrinsics of the reference image");
    }
    return std::make_unique<PhotometricController>(settings, *config.referenceImage, *config.camera);
  }
  return std::make_unique<ImageMomentsController>(settings);
}


// the caller's servo behind the interface
std::unique_ptr<TwistController> makeController(MomentServo &servo)
{
  return std::make_unique<MomentController>(servo);
}

} // namespace siftvs::control
