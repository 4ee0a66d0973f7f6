// makeController and Method: every method name parses and prints back, lists parse, the factory
// rejects what it cannot build with a clear InvalidArgument and runs a caller's MomentServo.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include <siftvs/Exception.h>
#include <siftvs/control/ControllerFactory.h>

#include "ImageMomentsController.h"
#include "MomentController.h"
#include "PhotometricController.h"
#include "PointIbvsController.h"
#include "PointStageController.h"

namespace siftvs::control
{
namespace
{

// the code of the exception f throws (its message into \p message), or a failure
template <typename F>
Exception::Code codeOf(F &&f, std::string *message = nullptr)
{
  try {
    f();
  }
  catch (const Exception &e) {
    if (message != nullptr) {
      *message = e.what();
    }
    return e.code();
  }
  ADD_FAILURE() << "no exception";
  return Exception::Code::IoError;
}

// a configuration with Z* given (makeController refuses one without)
ControllerConfig withDesiredDepth()
{
  ControllerConfig config;
  config.desiredDepth = 0.25;
  return config;
}

// an image with gradients in every direction (the photometric controller refuses a blank one)
std::shared_ptr<const vpImage<unsigned char>> texturedImage(unsigned int rows, unsigned int cols)
{
  auto I = std::make_shared<vpImage<unsigned char>>(rows, cols);
  for (unsigned int i = 0; i < rows; ++i) {
    for (unsigned int j = 0; j < cols; ++j) {
      (*I)[i][j] = static_cast<unsigned char>(128 + 60 * std::sin(0.13 * i) * std::cos(0.07 * j + 0.002 * i * j));
    }
  }
  return I;
}

TEST(Method, EveryNameRoundTrips)
{
  const std::vector<Method> all = Method::all();
  ASSERT_EQ(all.size(), 7u);
  for (const Method &m : all) {
    EXPECT_EQ(Method::parse(m.name()), m) << m.name();
  }
  EXPECT_EQ(Method::parse("decoupled"), Method::parse("decoupled:full"));
  EXPECT_EQ(Method::parse("coupled:one-to-one").scheme, FeatureScheme::Coupled);
  EXPECT_TRUE(Method::parse("coupled:one-to-one").oneToOne);
  EXPECT_TRUE(Method::parse("photometric").servoesOnImage());
  EXPECT_FALSE(Method::parse("points").servoesOnImage());
}

TEST(Method, ListsParseInOrder)
{
  const std::vector<Method> list = Method::parseList("points,decoupled:one-to-one,moments");
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0].name(), "points");
  EXPECT_EQ(list[1].name(), "decoupled:one-to-one");
  EXPECT_EQ(list[2].name(), "moments");
}

TEST(Method, UnknownNamesAreRejected)
{
  for (const char *bad :
       {"hybrid", "decoupled:diagonal", "points:full", "photometric:full", "", "decoupled:", ":full"}) {
    EXPECT_EQ(codeOf([bad] { Method::parse(bad); }), Exception::Code::InvalidArgument) << bad;
  }
  EXPECT_EQ(codeOf([] { Method::parseList(""); }), Exception::Code::InvalidArgument);
  EXPECT_EQ(codeOf([] { Method::parseList("points,,moments"); }), Exception::Code::InvalidArgument);
}

TEST(ControllerFactory, BuildsTheRightController)
{
  ControllerConfig config = withDesiredDepth();
  config.method = Method::parse("decoupled:one-to-one");
  config.dof = 6;
  config.gain = 3.0;
  const auto moment = makeController(config);
  const auto *mc = dynamic_cast<const MomentController *>(moment.get());
  ASSERT_NE(mc, nullptr);
  EXPECT_EQ(mc->servo().scheme(), Scheme::Decoupled6Dof);
  EXPECT_EQ(mc->servo().controller(), Controller::OneToOne);
  EXPECT_DOUBLE_EQ(moment->gain(), 3.0);
  config.featureGains = {1, 1, 0.25, 1, 1, 0.5}; // the slowest row sets the rate the loop settles on
  EXPECT_DOUBLE_EQ(makeController(config)->gain(), 0.75);
  config.featureGains.clear();
  config.method = Method::parse("coupled");
  config.dof = 4;
  EXPECT_EQ(dynamic_cast<const MomentController &>(*makeController(config)).servo().scheme(), Scheme::Coupled4Dof);
  config.method = Method::parse("points");
  EXPECT_NE(dynamic_cast<const PointIbvsController *>(makeController(config).get()), nullptr);
  config.method = Method::parse("moments");
  EXPECT_NE(dynamic_cast<const ImageMomentsController *>(makeController(config).get()), nullptr);
  config.method = Method::parse("photometric");
  config.referenceImage = texturedImage(240, 320);
  config.camera.emplace();
  config.camera->initPersProjWithoutDistortion(250, 250, 159.5, 119.5);
  const auto photometric = makeController(config);
  EXPECT_NE(dynamic_cast<const PhotometricController *>(photometric.get()), nullptr);
  EXPECT_TRUE(photometric->servoesOnImage());
}

TEST(ControllerFactory, PhotometricTakesViSPsGainAndNeedsTheReferenceImage)
{
  ControllerConfig config = withDesiredDepth();
  config.gain = 3.0;
  config.robust = true;
  const ControllerConfig photometric = configFor(Method::parse("photometric"), config);
  EXPECT_DOUBLE_EQ(photometric.gain, kPhotometricGain) << "ViSP's example's lambda";
  EXPECT_FALSE(photometric.robust) << "a baseline takes no SIFT-moment setting";
  EXPECT_DOUBLE_EQ(configFor(Method::parse("points"), config).gain, 3.0) << "the others keep the caller's gain";
  EXPECT_EQ(codeOf([&] { makeController(photometric); }), Exception::Code::NotInitialized);
  // a reference image without its intrinsics: refused, not servoed with ViSP's default camera
  ControllerConfig noCamera = photometric;
  noCamera.referenceImage = texturedImage(240, 320);
  std::string message;
  EXPECT_EQ(codeOf([&] { makeController(noCamera); }, &message), Exception::Code::NotInitialized);
  EXPECT_NE(message.find("ControllerConfig::camera"), std::string::npos) << message;
  ControllerConfig small = photometric;
  small.referenceImage = std::make_shared<const vpImage<unsigned char>>(60, 80, 128);
  small.camera.emplace();
  small.camera->initPersProjWithoutDistortion(250, 250, 39.5, 29.5);
  EXPECT_EQ(codeOf([&] { makeController(small); }), Exception::Code::InvalidArgument);
}

TEST(ControllerFactory, RunsTheCallersServo)
{
  MomentServo servo(Scheme::Coupled4Dof);
  servo.setLambda(2.0);
  const auto controller = makeController(servo);
  const auto *mc = dynamic_cast<const MomentController *>(controller.get());
  ASSERT_NE(mc, nullptr);
  EXPECT_EQ(&mc->servo(), &servo);
  EXPECT_DOUBLE_EQ(controller->gain(), 2.0 * servo.minFeatureGain());
  servo.setLambda(4.0); // the caller's settings apply
  EXPECT_DOUBLE_EQ(controller->gain(), 4.0 * servo.minFeatureGain());
}

TEST(ControllerFactory, RejectsUnsupportedCombinations)
{
  ControllerConfig config = withDesiredDepth();
  config.method = Method{FeatureScheme::Points, true};
  EXPECT_EQ(codeOf([&] { makeController(config); }), Exception::Code::InvalidArgument);
  config.method = Method::parse("moments");
  config.featureGains = {1, 1, 1, 1};
  EXPECT_EQ(codeOf([&] { makeController(config); }), Exception::Code::InvalidArgument);
  config = withDesiredDepth();
  config.dof = 5;
  EXPECT_EQ(codeOf([&] { makeController(config); }), Exception::Code::InvalidArgument);
  config.dof = 4;
  config.gain = -1.0;
  EXPECT_EQ(codeOf([&] { makeController(config); }), Exception::Code::InvalidArgument);
  config.gain = 1.0;
  config.desiredDepth = std::nan("");
  EXPECT_EQ(codeOf([&] { makeController(config); }), Exception::Code::InvalidArgument);
  config.desiredDepth = 0.3;
  config.featureGains = {1, 1}; // 4DOF has four rows
  EXPECT_EQ(codeOf([&] { makeController(config); }), Exception::Code::InvalidArgument);
  config = withDesiredDepth();
  config.method = Method::parse("points");
  EXPECT_NE(makeController(config), nullptr) << "the default depth feature is no request";
  config.depthFeature = ScaleMode::Mean; // point IBVS has no f_z
  EXPECT_EQ(codeOf([&] { makeController(config); }), Exception::Code::InvalidArgument);
  config.method = Method::parse("decoupled:full");
  EXPECT_NE(makeController(config), nullptr);
}

// the final stage wraps the SIFT-moment schemes only; a baseline given one is refused, configFor() drops it
TEST(ControllerFactory, AFinalStageWrapsTheMomentSchemesOnly)
{
  ControllerConfig config = withDesiredDepth();
  config.dof = 6;
  config.finalStage = FinalStage::Points;
  for (const char *name : {"decoupled:full", "coupled:one-to-one"}) {
    config.method = Method::parse(name);
    EXPECT_NE(dynamic_cast<const PointStageController *>(makeController(config).get()), nullptr) << name;
  }
  config.method = Method::parse("points");
  std::string message;
  EXPECT_EQ(codeOf([&] { makeController(config); }, &message), Exception::Code::InvalidArgument);
  EXPECT_NE(message.find("final stage"), std::string::npos) << message;
  EXPECT_EQ(configFor(Method::parse("moments"), config).finalStage, FinalStage::None);
  EXPECT_EQ(configFor(Method::parse("decoupled:full"), config).finalStage, FinalStage::Points);
  config.method = Method::parse("decoupled:full");
  for (double threshold : {0.0, -0.01, std::nan(""), HUGE_VAL}) {
    config.finalStageError = threshold;
    EXPECT_EQ(codeOf([&] { makeController(config); }), Exception::Code::InvalidArgument) << threshold;
  }
  EXPECT_EQ(parseName<FinalStage>("points"), FinalStage::Points);
  EXPECT_EQ(nameOf(FinalStage::None), "none");
}

// no silent default: a configuration without Z* is refused, naming the field, for every method
TEST(ControllerFactory, AConfigurationWithoutZStarIsRefused)
{
  for (const Method &method : Method::all()) {
    ControllerConfig config;
    config.method = method;
    std::string message;
    EXPECT_EQ(codeOf([&] { makeController(config); }, &message), Exception::Code::NotInitialized) << method.name();
    EXPECT_NE(message.find("ControllerConfig::desiredDepth"), std::string::npos) << message;
  }
}

TEST(ControllerFactory, DepthFeatureNamesRoundTrip)
{
  for (ScaleMode mode : {ScaleMode::Mean, ScaleMode::LogMean, ScaleMode::Spread}) {
    EXPECT_EQ(parseName<ScaleMode>(nameOf(mode)), mode);
  }
  EXPECT_EQ(nameOf(ScaleMode::Mean), "scale");
  EXPECT_EQ(ControllerConfig().depthFeature, ScaleMode::Spread) << "the default since the look-at study";
  EXPECT_EQ(codeOf([] { parseName<ScaleMode>("area"); }), Exception::Code::InvalidArgument);
}

} // namespace
} // namespace siftvs::control

namespace siftvs::control
{
namespace
{

// the one place that says what each method takes: the baselines lose the SIFT-moment settings, which
// makeController() refuses for them, and the SIFT-moment schemes keep everything
TEST(ControllerFactory, ConfigForGivesEachMethodWhatItTakes)
{
  ControllerConfig config = withDesiredDepth();
  config.dof = 6;
  config.featureGains = {1, 1, 0.5, 1, 1, 1};
  config.depth = DepthMode::ScalePlane;
  config.robust = true;
  config.depthFeature = ScaleMode::Mean;
  config.gain = 3.0;
  config.referenceImage = texturedImage(240, 320); // photometric's, with its intrinsics
  config.camera.emplace();
  config.camera->initPersProjWithoutDistortion(250, 250, 159.5, 119.5);
  for (const Method &method : Method::all()) {
    const ControllerConfig c = configFor(method, config);
    EXPECT_EQ(c.method, method);
    EXPECT_EQ(c.gain, method.servoesOnImage() ? kPhotometricGain : 3.0) << "every other method keeps the gain";
    const bool baseline = method.scheme == FeatureScheme::Points || method.scheme == FeatureScheme::Moments ||
                          method.scheme == FeatureScheme::Photometric;
    EXPECT_EQ(c.featureGains.empty(), baseline) << method.name();
    EXPECT_EQ(c.depth == DepthMode::ConstantDesired, baseline) << method.name();
    EXPECT_EQ(c.robust, !baseline) << method.name();
    EXPECT_EQ(c.depthFeature == ControllerConfig().depthFeature, baseline) << method.name();
    EXPECT_NE(makeController(c), nullptr) << method.name() << ": what configFor gives is accepted";
    ControllerConfig asked = config;
    asked.method = method;
    if (baseline) {
      EXPECT_THROW(makeController(asked), Exception) << method.name() << " refuses what configFor removes";
    }
  }
}

} // namespace
} // namespace siftvs::control
