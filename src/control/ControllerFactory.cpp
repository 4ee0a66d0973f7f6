#include <siftvs/control/ControllerFactory.h>

#include <cmath>
#include <sstream>

#include <siftvs/Exception.h>

#include "ImageMomentsController.h"
#include "MomentController.h"
#include "PointIbvsController.h"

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
  return controller;
}

} // namespace


// "decoupled:full", ..., "points", "moments"
Method Method::parse(const std::string &name)
{
  const std::size_t colon = name.find(':');
  const std::string scheme = name.substr(0, colon);
  const std::string controller = colon == std::string::npos ? "" : name.substr(colon + 1);
  Method method;
  if (scheme == "decoupled" || scheme == "coupled") {
    method.scheme = scheme == "decoupled" ? FeatureScheme::Decoupled : FeatureScheme::Coupled;
    if ((colon == std::string::npos && controller.empty()) || controller == "full" || controller == "one-to-one") {
      method.oneToOne = controller == "one-to-one";
      return method;
    }
  }
  else if ((scheme == "points" || scheme == "moments") && colon == std::string::npos) {
    method.scheme = scheme == "points" ? FeatureScheme::Points : FeatureScheme::Moments;
    return method;
  }
  throw Exception(Exception::Code::InvalidArgument,
                  "unknown method '" + name +
                      "' (decoupled:full, decoupled:one-to-one, coupled:full, coupled:one-to-one, points, moments)");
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
  return {{FeatureScheme::Decoupled, false}, {FeatureScheme::Decoupled, true}, {FeatureScheme::Coupled, false},
          {FeatureScheme::Coupled, true},    {FeatureScheme::Points, false},   {FeatureScheme::Moments, false}};
}


// the canonical name
std::string Method::name() const
{
  switch (scheme) {
  case FeatureScheme::Decoupled:
    return oneToOne ? "decoupled:one-to-one" : "decoupled:full";
  case FeatureScheme::Coupled:
    return oneToOne ? "coupled:one-to-one" : "coupled:full";
  case FeatureScheme::Points:
    return "points";
  case FeatureScheme::Moments:
    break;
  }
  return "moments";
}


// command-line depth names
DepthMode parseDepthMode(const std::string &name)
{
  if (name == "desired") {
    return DepthMode::ConstantDesired;
  }
  if (name == "scale") {
    return DepthMode::ScaleRatio;
  }
  if (name == "plane") {
    return DepthMode::ScalePlane;
  }
  throw Exception(Exception::Code::InvalidArgument, "unknown depth model '" + name + "' (desired, scale or plane)");
}


// and back
std::string depthModeName(DepthMode mode)
{
  switch (mode) {
  case DepthMode::ConstantDesired:
    return "desired";
  case DepthMode::ScaleRatio:
    return "scale";
  case DepthMode::ScalePlane:
    return "plane";
  case DepthMode::UserPlane:
    break;
  }
  return "user";
}


// "scale", "log-scale", "spread"
ScaleMode parseScaleMode(const std::string &name)
{
  if (name == "scale") {
    return ScaleMode::Mean;
  }
  if (name == "log-scale") {
    return ScaleMode::LogMean;
  }
  if (name == "spread") {
    return ScaleMode::Spread;
  }
  throw Exception(Exception::Code::InvalidArgument,
                  "unknown depth feature '" + name + "' (scale, log-scale or spread)");
}


// and back
std::string scaleModeName(ScaleMode mode)
{
  switch (mode) {
  case ScaleMode::Mean:
    break;
  case ScaleMode::LogMean:
    return "log-scale";
  case ScaleMode::Spread:
    return "spread";
  }
  return "scale";
}


// the controller for a configuration
std::unique_ptr<TwistController> makeController(const ControllerConfig &config)
{
  if (config.dof != 4 && config.dof != 6) {
    throw Exception(Exception::Code::InvalidArgument, "the number of servoed axes (dof) must be 4 or 6");
  }
  for (double value : {config.gain, config.desiredDepth, config.maxLinear, config.maxAngular}) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw Exception(Exception::Code::InvalidArgument,
                      "the gain, the desired depth and the speed limits must be finite and > 0");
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
    break;
  }
  if (config.method.oneToOne || !config.featureGains.empty() || config.depth != DepthMode::ConstantDesired ||
      config.robust || config.depthFeature != ControllerConfig().depthFeature) {
    throw Exception(Exception::Code::InvalidArgument, "the one-to-one controller, feature gains, depth from scale, "
                                                      "robust means and a depth feature other than the default apply "
                                                      "to the SIFT-moment schemes (decoupled, coupled) only");
  }
  const BaselineSettings settings{config.dof, config.gain, config.desiredDepth, config.maxLinear, config.maxAngular};
  if (config.method.scheme == FeatureScheme::Points) {
    return std::make_unique<PointIbvsController>(settings);
  }
  return std::make_unique<ImageMomentsController>(settings);
}


// the caller's servo behind the interface
std::unique_ptr<TwistController> makeController(MomentServo &servo)
{
  return std::make_unique<MomentController>(servo);
}

} // namespace siftvs::control
