// SimulatedServo: built once at the reference pose (ground truth there is the identity, Z* the
// target's depth), an unreachable start is refused by the robot, not by ground truth, one set-up
// runs several starts, a perturbed poster (ViT-VS) is what the current frames see, drawn by the
// run's seed, while the reference stays the clean one's, and on it the depth read from positions
// with refined correspondences ends within 0.5 mm where the mean SIFT scale does not. The photometric
// method servoes on the rendered image from a small displacement to within 0.5 mm, and an observer
// without images stops it with PerceptionError before any motion.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <siftvs/control/ControllerFactory.h>
#include <siftvs/control/RunScore.h>
#include <siftvs/experiments/SimulatedServo.h>

#include "Reference.h"

namespace siftvs::experiments
{
namespace
{

constexpr double kAtReference = 1e-6;    // m, rad
constexpr double kSceneDepth = 0.25;     // m: both shipped scenes look down from 0.25 m
constexpr double kDepthTolerance = 1e-3; // m

// a spec for a shipped scene at 320x240
SimulatedServoSpec specFor(const std::string &scene)
{
  SimulatedServoSpec spec;
  spec.scene = sim::SceneSpec{scene, "", "", sim::RenderOptions{320, 240, false, 2000}};
  return spec;
}

TEST(SimulatedServo, StartsAtTheReferencePose)
{
  SimulatedServo servo(specFor("katana"));
  const vpHomogeneousMatrix cdMc = servo.groundTruth();
  EXPECT_LT(cdMc.getTranslationVector().frobeniusNorm(), kAtReference);
  EXPECT_NEAR(servo.desiredDepth(), kSceneDepth, kDepthTolerance);
  EXPECT_TRUE(servo.matcher().hasReference());
  EXPECT_EQ(servo.scene().robotKind(), sim::RobotKind::Katana);
}

TEST(SimulatedServo, AnUnreachableStartIsTheRobotsToRefuse)
{
  SimulatedServo servo(specFor("katana"));
  std::string why;
  EXPECT_FALSE(servo.moveToStart(sim::Displacement{0, 0, -400, 0, 0, 0}, &why));
  EXPECT_NE(why.find("cannot reach"), std::string::npos) << why;
  control::ControllerConfig config;
  config.desiredDepth = servo.desiredDepth();
  const auto controller = control::makeController(config);
  const control::LoopOutcome o = servo.run(sim::Displacement{0, 0, -400, 0, 0, 0}, *controller, {}, {});
  EXPECT_EQ(o.reason, control::StopReason::RobotLimit);
  EXPECT_EQ(o.iterations, 0);
}

TEST(SimulatedServo, OneSetUpRunsSeveralStarts)
{
  SimulatedServo servo(specFor("free"));
  control::ControllerConfig config;
  config.dof = 4;
  config.desiredDepth = servo.desiredDepth();
  const auto controller = control::makeController(config);
  control::LoopOptions options;
  options.maxIterations = 60;
  for (const sim::Displacement &start :
       {sim::Displacement{10, 0, 10, 0, 0, 10}, sim::Displacement{-8, 6, 0, 0, 0, -8}}) {
    control::RunScorer scorer;
    const control::LoopOutcome o = servo.run(start, *controller, options, {&scorer});
    EXPECT_EQ(o.reason, control::StopReason::Settled) << o.message;
    EXPECT_TRUE(scorer.score().strictSuccess) << 1e3 * scorer.score().finalTranslation << " mm";
  }
}

// the poster scene with the ViT-VS perturbation at \p width x \p height
SimulatedServoSpec perturbedPoster(int width, int height)
{
  SimulatedServoSpec spec;
  spec.scene = sim::SceneSpec{"poster", "", "", sim::RenderOptions{width, height, false, 2000}};
  spec.perturbations.texture = TexturePerturbation::Vitvs;
  return spec;
}

// mean absolute grey difference of two images
double meanDifference(const cv::Mat &a, const cv::Mat &b)
{
  cv::Mat d;
  cv::absdiff(a, b, d);
  return cv::mean(d)[0];
}

TEST(SimulatedServo, APerturbedTextureIsWhatTheCurrentFramesSee)
{
  SimulatedServo servo(perturbedPoster(320, 240));
  EXPECT_EQ(servo.textureDraw().brightness, 1.0) << "nothing drawn before a run";
  const cv::Mat clean = servo.observer().renderGray().clone(); // at the reference pose, before any run
  control::ControllerConfig config;
  config.desiredDepth = servo.desiredDepth();
  const auto controller = control::makeController(config);
  control::LoopOptions once;
  once.maxIterations = 1;
  const sim::Displacement atGoal{};
  const auto renderedAfterRun = [&](unsigned int seed) {
    servo.run(atGoal, *controller, once, {}, seed);
    servo.moveToStart(atGoal);
    return servo.observer().renderGray().clone();
  };
  const cv::Mat first = renderedAfterRun(1);
  const TexturePerturbationDraw draw = servo.textureDraw();
  EXPECT_NE(draw.brightness, 1.0);
  EXPECT_GT(meanDifference(first, clean), 5.0) << "the current frame sees the perturbed poster";
  EXPECT_EQ(meanDifference(renderedAfterRun(1), first), 0.0) << "the same seed, the same poster";
  EXPECT_GT(meanDifference(renderedAfterRun(2), first), 5.0) << "another start, another poster";
  EXPECT_NE(servo.textureDraw().brightness, draw.brightness);
  EXPECT_EQ(servo.matcher().reference()->size(), servo.reference()->size());
}

TEST(SimulatedServo, OnThePerturbedPosterTheSpreadWithRefinementEndsWithinHalfAMillimetre)
{
  // start 3 of the look-at benchmark (seed 1) and its run seed: there the mean SIFT scale of the
  // perturbed poster holds the paper's scheme 2.1 mm off the goal (docs/results/lookat/vitvs)
  const sim::Displacement start{-114.656, -314.041, -95.56, 0.018, 4.466, -83.247};
  constexpr unsigned int kRunSeed = 702860606;
  const auto finalMm = [&](ScaleMode depthFeature, bool refine) {
    SimulatedServoSpec spec = perturbedPoster(640, 480);
    spec.match.refine.enabled = refine;
    SimulatedServo servo(spec);
    control::ControllerConfig config;
    config.dof = 6;
    config.depthFeature = depthFeature;
    config.desiredDepth = servo.desiredDepth();
    const auto controller = control::makeController(config);
    control::LoopOptions options;
    options.maxIterations = 200;
    control::RunScorer scorer;
    const control::LoopOutcome o = servo.run(start, *controller, options, {&scorer}, kRunSeed);
    EXPECT_EQ(o.reason, control::StopReason::Settled) << o.message;
    EXPECT_LT(scorer.score().finalRotation * 180.0 / M_PI, 0.5);
    return 1e3 * scorer.score().finalTranslation;
  };
  EXPECT_GT(finalMm(ScaleMode::Mean, false), 1.0) << "the premise: the defaults settle off the goal here";
  EXPECT_LT(finalMm(ScaleMode::Spread, true), 0.5);
}

} // namespace
} // namespace siftvs::experiments

namespace siftvs::experiments
{
namespace
{

TEST(SimulatedServo, PhotometricConvergesFromASmallDisplacementOnThePoster)
{
  SimulatedServoSpec spec;
  spec.scene = sim::SceneSpec{"poster", "", "", sim::RenderOptions{640, 480, false, 2000}};
  SimulatedServo servo(spec);
  ASSERT_EQ(servo.referenceImage()->getCols(), 640u);
  control::ControllerConfig config = control::configFor(control::Method::parse("photometric"), {});
  config.dof = 6;
  const auto controller = servo.makeController(config); // the reference image and the camera filled in
  ASSERT_TRUE(controller->servoesOnImage());
  control::LoopOptions options;
  options.maxIterations = 200;
  control::RunScorer scorer;
  const control::LoopOutcome o = servo.run(sim::Displacement{10, -10, 20, 1, -1, 3}, *controller, options, {&scorer});
  EXPECT_EQ(o.reason, control::StopReason::Settled) << o.message;
  EXPECT_LT(1e3 * scorer.score().finalTranslation, 0.5);
  EXPECT_LT(scorer.score().finalRotation * 180.0 / M_PI, 0.5);
  EXPECT_TRUE(scorer.score().strictSuccess);
}

TEST(SimulatedServo, PhotometricNeedsAnImageTheIdealObserverDoesNotHave)
{
  SimulatedServo servo(specFor("free"));
  control::ControllerConfig config = control::configFor(control::Method::parse("photometric"), {});
  const auto controller = servo.makeController(config);
  struct NoImage : control::Observer // correspondences only, as IdealObserver and a user's tracker
  {
    control::ObservationStats stats;
    void observe(Correspondences &) override {}
    const control::ObservationStats &lastStats() const override { return stats; }
  } observer;
  const control::LoopOutcome o = servo.run(sim::Displacement{5, 0, 0, 0, 0, 0}, *controller, {}, {}, 1, &observer);
  EXPECT_EQ(o.reason, control::StopReason::PerceptionError);
  EXPECT_NE(o.message.find("no image"), std::string::npos) << o.message;
  EXPECT_EQ(o.iterations, 0);
}

} // namespace
} // namespace siftvs::experiments

namespace siftvs::experiments
{
namespace
{

// The tabletop's relief: the defaults (homography on the goal's top face, Z*) bring a look-at-like start, 0.3 m
// 0.19 m and 45° off (the camera looking at the goal, cans and boxes in parallax around it), within the strict rule.
TEST(SimulatedServo, DefaultsConvergeOnTheTabletop)
{
  SimulatedServoSpec spec;
  spec.scene = sim::SceneSpec{"tabletop", "", "", sim::RenderOptions{640, 480, false, 2000}};
  SimulatedServo servo(spec);
  EXPECT_NEAR(servo.desiredDepth(), 0.50, 1e-6);
  control::ControllerConfig config = control::configFor(control::Method::parse("decoupled:full"), {});
  config.dof = 6;
  const auto controller = servo.makeController(config);
  control::LoopOptions options;
  options.maxIterations = 200;
  control::RunScorer scorer;
  const control::LoopOutcome o =
      servo.run(sim::Displacement{-150, 100, -50, 10, 15, 40}, *controller, options, {&scorer});
  EXPECT_EQ(o.reason, control::StopReason::Settled) << o.message;
  EXPECT_LT(1e3 * scorer.score().finalTranslation, 0.5);
  EXPECT_LT(scorer.score().finalRotation * 180.0 / M_PI, 0.5);
  EXPECT_TRUE(scorer.score().strictSuccess);
}

// The final stage on the points (FinalStage::Points), the tabletops' setting: on the second arrangement, from two
// look-at starts that settled 0.52 and 0.56 mm off without it in the benchmark, the run ends nearer the goal with
// the stage than with the moments alone (0.07 against 0.17 mm and 0.03 against 0.18 mm when measured), within the
// strict rule.
TEST(SimulatedServo, TheFinalStageEndsNearerOnTheSecondTabletop)
{
  SimulatedServoSpec spec;
  spec.scene = sim::SceneSpec{"tabletop_b", "", "", sim::RenderOptions{640, 480, false, 2000}};
  SimulatedServo servo(spec);
  for (const sim::Displacement &start : {sim::Displacement{-444.06, -185.06, -1.30, -19.17, 38.46, -77.37},
                                         sim::Displacement{-127.48, -408.13, 22.77, -42.78, 14.21, -113.48}}) {
    double finalMm[2] = {0.0, 0.0};
    for (control::FinalStage stage : {control::FinalStage::None, control::FinalStage::Points}) {
      control::ControllerConfig config = control::configFor(control::Method::parse("decoupled:full"), {});
      config.dof = 6;
      config.finalStage = stage;
      const auto controller = servo.makeController(config);
      control::LoopOptions options;
      options.maxIterations = 200;
      control::RunScorer scorer;
      const control::LoopOutcome o = servo.run(start, *controller, options, {&scorer});
      EXPECT_EQ(o.reason, control::StopReason::Settled) << o.message;
      finalMm[static_cast<int>(stage)] = 1e3 * scorer.score().finalTranslation;
      if (stage == control::FinalStage::Points) {
        EXPECT_TRUE(scorer.score().strictSuccess) << finalMm[1] << " mm";
      }
    }
    EXPECT_LT(finalMm[1], finalMm[0]) << "with the stage " << finalMm[1] << " mm, alone " << finalMm[0] << " mm";
  }
}

} // namespace
} // namespace siftvs::experiments
