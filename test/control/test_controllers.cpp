// Every controller of siftvs::control that reads correspondences (all but photometric) on ideal correspondences, through the library's one loop
// (synthetic::runSyntheticServo): each servoes a simulated camera to the goal in 4DOF and 6DOF
// (so signs and frames of the ViSP baselines are wired right), 4DOF twists leave wx, wy at zero,
// and too few correspondences throw for every method.
#include <cmath>

#include <gtest/gtest.h>

#include <siftvs/Exception.h>
#include <siftvs/control/ControllerFactory.h>
#include <siftvs/synthetic/SyntheticScene.h>
#include <siftvs/synthetic/SyntheticServoLoop.h>

namespace siftvs::control
{
namespace
{

using namespace siftvs::synthetic;

constexpr double kDeg = M_PI / 180.0;
constexpr double kZstar = 0.3;               // m
constexpr int kMaxIterationsToConverge = 80; // at 0.3 per iteration, ~15 are expected
constexpr double kMaskedAxis = 1e-12;        // vpServo's camera-DoF mask leaves rounding only

TEST(Controllers, EveryMethodConvergesOnIdealCorrespondences)
{
  const SyntheticScene scene(SceneOptions{});
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  for (const Method &method : Method::all()) {
    if (method.servoesOnImage()) {
      continue; // photometric reads images, not correspondences: test_photometric_controller
    }
    for (int dof : {4, 6}) {
      ControllerConfig config;
      config.method = method;
      config.dof = dof;
      config.desiredDepth = kZstar;
      const auto controller = makeController(config);
      const vpHomogeneousMatrix start = dof == 4
                                            ? displacedPose(cdMo, 0.02, 0.0, 0.04, 0, 0, 25 * kDeg)
                                            : displacedPose(cdMo, 0.02, -0.01, 0.03, 5 * kDeg, -5 * kDeg, 20 * kDeg);
      SyntheticLoopOptions options;
      options.maxIterations = 200;
      const SyntheticLoopResult r = runSyntheticServo(scene, *controller, cdMo, start, options);
      const std::string what = method.name() + " " + std::to_string(dof) + "DOF";
      EXPECT_TRUE(r.converged) << what << ": " << r.stopReason;
      EXPECT_EQ(r.reason, StopReason::Settled) << what << ": " << r.stopReason;
      EXPECT_GT(r.iterationsToConverge, 0) << what;
      EXPECT_LT(r.iterationsToConverge, kMaxIterationsToConverge) << what;
      for (const SyntheticLoopSample &s : r.history) {
        if (dof == 4 && s.velocity.size() == 6) {
          EXPECT_NEAR(s.velocity[3], 0.0, kMaskedAxis) << what;
          EXPECT_NEAR(s.velocity[4], 0.0, kMaskedAxis) << what;
        }
      }
      const std::size_t rows = controller->error().size();
      if (method.scheme == FeatureScheme::Points) {
        EXPECT_TRUE(controller->featureNames().empty());
        EXPECT_GT(rows, 6u);
      }
      else {
        EXPECT_EQ(controller->featureNames().size(), rows) << what;
        EXPECT_EQ(rows, static_cast<std::size_t>(dof)) << what;
      }
      EXPECT_DOUBLE_EQ(controller->gain(), config.gain);
    }
  }
}

TEST(Controllers, TooFewCorrespondencesThrowForEveryMethod)
{
  const SyntheticScene scene(SceneOptions{});
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  Correspondences c = scene.correspondences(cdMo, cdMo);
  c.resize(3);
  for (const Method &method : Method::all()) {
    if (method.servoesOnImage()) {
      continue; // photometric reads images, not correspondences: test_photometric_controller
    }
    ControllerConfig config;
    config.method = method;
    config.desiredDepth = kZstar;
    const auto controller = makeController(config);
    EXPECT_THROW(controller->computeControlLaw(c), Exception) << method.name();
  }
}

TEST(Controllers, ANonFiniteCorrespondenceThrowsForEveryMethod)
{
  const SyntheticScene scene(SceneOptions{});
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  Correspondences c = scene.correspondences(displacedPose(cdMo, 0.01, 0, 0, 0, 0, 0), cdMo);
  c[3].current.x = std::nan("");
  for (const Method &method : Method::all()) {
    if (method.servoesOnImage()) {
      continue; // photometric reads images, not correspondences: test_photometric_controller
    }
    ControllerConfig config;
    config.method = method;
    config.desiredDepth = kZstar;
    const auto controller = makeController(config);
    EXPECT_THROW(controller->computeControlLaw(c), vpException) << method.name();
  }
}

} // namespace
} // namespace siftvs::control
