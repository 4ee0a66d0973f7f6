// Key views taught in the simulator: the ring spec parses and prints back, the ring poses look at the
// target's centre from the goal's distance at their off-axis angles, the taught memory's Z* are the
// teach poses' (and the SIFT scales' within 10 % up to 30 deg off the normal, short beyond), and from
// 75 deg off the poster's normal, where one reference matches nothing, the route through the memory
// ends within 0.5 mm (the intermediate legs on their plane's homography, the last on the paper's features).
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <visp3/core/vpRotationMatrix.h>

#include <siftvs/Exception.h>
#include <siftvs/control/ControllerFactory.h>
#include <siftvs/control/RouteFollower.h>
#include <siftvs/control/RunScore.h>
#include <siftvs/experiments/KeyViews.h>

namespace siftvs::experiments
{
namespace
{

constexpr double kPoseTolerance = 1e-9; // m, rad

// the poster at 640x480, as the benchmark's protocol sees it
SimulatedServoSpec poster()
{
  SimulatedServoSpec spec;
  spec.scene = sim::SceneSpec{"poster", "", "", sim::RenderOptions{640, 480, false, 2000}};
  return spec;
}


TEST(RingViews, ParsesAndPrintsBack)
{
  const RingViews r = parseRingViews("rings:25,50,70:8");
  EXPECT_EQ(r.offAxisDeg, (std::vector<double>{25, 50, 70}));
  EXPECT_EQ(r.azimuths, std::vector<int>{8});
  EXPECT_EQ(toString(r), "rings:25,50,70:8");
  EXPECT_EQ(parseRingViews("rings:12.5:1").offAxisDeg, std::vector<double>{12.5});
  EXPECT_TRUE(r.distancesM.empty());
  const RingViews far = parseRingViews("rings:25,70:6:0.6,0.8");
  EXPECT_EQ(far.distancesM, (std::vector<double>{0.6, 0.8}));
  EXPECT_EQ(toString(far), "rings:25,70:6:0.6,0.8");
  EXPECT_EQ(ringPoses(far, vpHomogeneousMatrix(0, 0, 0.6, 0, 0, 0)).size(), 1u + 2u * 2u * 6u);
  const RingViews dense = parseRingViews("rings:25,50,70:8,12,16:0.6,0.8");
  EXPECT_EQ(dense.azimuths, (std::vector<int>{8, 12, 16}));
  EXPECT_EQ(toString(dense), "rings:25,50,70:8,12,16:0.6,0.8");
  EXPECT_EQ(ringPoses(dense, vpHomogeneousMatrix(0, 0, 0.6, 0, 0, 0)).size(), 1u + 2u * (8u + 12u + 16u));
  for (const char *bad : {"",
                          "rings:",
                          "rings:20",
                          "rings:20:",
                          "rings::8",
                          "ring:20:8",
                          "rings:20,x:8",
                          "rings:90:8",
                          "rings:0:8",
                          "rings:20:0",
                          "rings:20:2.5",
                          "rings:20,:8",
                          "rings:20:8:0",
                          "rings:20:8:",
                          "rings:20:8:0.6,",
                          "rings:20:8:0.6:1",
                          "rings:20,40:8,8,8",
                          "rings:20,40:8,",
                          "rings:20,40:8,2.5",
                          "rings:20:361"}) {
    EXPECT_THROW(parseRingViews(bad), Exception) << bad;
  }
}


TEST(RingViews, PosesLookAtTheCentreFromTheGoalsDistance)
{
  const vpHomogeneousMatrix cdMo(0.0, 0.0, 0.6, 0.0, 0.0, 0.0); // the poster 0.6 m ahead, facing the goal camera
  const std::vector<vpHomogeneousMatrix> poses = ringPoses(parseRingViews("rings:30,60:6"), cdMo);
  ASSERT_EQ(poses.size(), 13u);
  EXPECT_LT((poses[0].getTranslationVector()).frobeniusNorm(), kPoseTolerance);
  for (std::size_t k = 1; k < poses.size(); ++k) {
    const vpHomogeneousMatrix kMo = poses[k].inverse() * cdMo;
    // the centre on the optical axis at the goal's distance
    EXPECT_NEAR(kMo[0][3], 0.0, kPoseTolerance) << k;
    EXPECT_NEAR(kMo[1][3], 0.0, kPoseTolerance) << k;
    EXPECT_NEAR(kMo[2][3], 0.6, kPoseTolerance) << k;
    // the off-axis angle of its ring, between the target's normal and the line to the camera
    const vpTranslationVector c = cdMo.inverse() * poses[k].getTranslationVector();
    const double offAxis = std::acos(-c[2] / c.frobeniusNorm()) * 180.0 / M_PI;
    EXPECT_NEAR(offAxis, k <= 6 ? 30.0 : 60.0, 1e-9) << k;
    // azimuths 60 deg apart, the first towards the goal camera's x
    const double azimuth = std::atan2(c[1], c[0]) * 180.0 / M_PI;
    const double expected = 60.0 * static_cast<double>((k - 1) % 6);
    EXPECT_NEAR(std::remainder(-azimuth - expected, 360.0), 0.0, 1e-9) << k; // y of the poster is down
  }
}


TEST(TeachRingViews, DepthsFromTheTeachPosesAndFromTheScales)
{
  SimulatedServo servo(poster());
  const RingViews rings = parseRingViews("rings:30,60:4");
  const auto taught = teachRingViews(servo, poster(), rings, KeyViewDepth::Teach);
  ASSERT_EQ(taught->size(), 9u);
  EXPECT_EQ(taught->goal(), 0u);
  for (std::size_t i = 0; i < taught->size(); ++i) {
    // each looks at the centre from the goal's distance: Z* = that distance
    EXPECT_NEAR(taught->view(i).desiredDepth, servo.desiredDepth(), 1e-6) << i;
    EXPECT_TRUE(taught->view(i).wMc.has_value());
    ASSERT_TRUE(taught->view(i).plane.has_value());
    EXPECT_NEAR(1.0 / taught->view(i).plane->C, taught->view(i).desiredDepth, 1e-12);
  }
  EXPECT_GE(taught->graph().links().size(), 8u); // every ring view links to a neighbour at least
  // from the SIFT scales: within 10 % on the 30 deg ring; 60 deg off the normal the foreshortened
  // keypoints' scales shrink and read the view 5-30 % nearer than it is (docs/large-views.md)
  const auto scaled = teachRingViews(servo, poster(), rings, KeyViewDepth::Scale);
  EXPECT_DOUBLE_EQ(scaled->view(0).desiredDepth, servo.desiredDepth());
  for (std::size_t i = 1; i < scaled->size(); ++i) {
    const double ratio = scaled->view(i).desiredDepth / servo.desiredDepth();
    if (i <= 4) {
      EXPECT_NEAR(ratio, 1.0, 0.1) << i;
    }
    else {
      EXPECT_GT(ratio, 0.7) << i;
      EXPECT_LT(ratio, 0.95) << i;
    }
  }
  EXPECT_LT(servo.groundTruth().getTranslationVector().frobeniusNorm(), 1e-6); // back at the reference pose
}


// on the objects scene one view of the 50 deg ring at 0.33 m sees too little of the card for a reference
TEST(TeachRingViews, LeavesOutAViewWithTooFewKeypoints)
{
  SimulatedServoSpec objects;
  objects.scene = sim::SceneSpec{"objects", "", "free_camera", sim::RenderOptions{640, 480, false, 2000}};
  objects.match.geometry = perception::Geometry::Fundamental;
  SimulatedServo servo(objects);
  const RingViews rings = parseRingViews("rings:50:8:0.33");
  const auto taught = teachRingViews(servo, objects, rings, KeyViewDepth::Teach); // build() would throw on it
  EXPECT_EQ(taught->size(), ringPoses(rings, servo.referencePose().inverse() * servo.scene().target().wMo).size() - 1);
  EXPECT_EQ(taught->goal(), 0u);
}


// 75 deg off the normal, 0.78 m from the centre, the axis through a point 16 cm from it, rolled 60 deg
sim::Displacement farStart() { return sim::Displacement{577.155, -484.290, 398.121, -70.3150, -36.1974, 60.0}; }


TEST(TeachRingViews, FromFarOffTheNormalOnlyTheMemoryConverges)
{
  SimulatedServo servo(poster());
  control::ControllerConfig config = control::configFor(control::Method::parse("decoupled:full"), {});
  config.dof = 6;
  control::LoopOptions options;
  options.maxIterations = 250;

  const auto single = servo.makeController(config);
  control::RunScorer singleScore;
  const control::LoopOutcome alone = servo.run(farStart(), *single, options, {&singleScore});
  EXPECT_EQ(alone.reason, control::StopReason::TooFewMatches) << alone.message;
  EXPECT_FALSE(singleScore.score().strictSuccess);

  const auto memory = teachRingViews(servo, poster(), parseRingViews("rings:25,50,70:8"), KeyViewDepth::Teach);
  const auto views = renderedMemoryObserver(servo, memory, poster().match);
  control::RouteFollower route(*views, perception::routeControllers(memory, config));
  control::RunScorer score;
  const control::LoopOutcome through =
      servo.run(farStart(), route.controller(), options, {&score}, 1, &route.observer());
  EXPECT_EQ(through.reason, control::StopReason::Settled) << through.message;

  ASSERT_GE(route.route().size(), 2u);
  EXPECT_EQ(route.route().back(), 0u);
  EXPECT_EQ(route.handOvers().size(), route.route().size() - 1);
  EXPECT_TRUE(score.score().strictSuccess)
      << 1e3 * score.score().finalTranslation << " mm, " << score.score().finalRotation * 180.0 / M_PI << " deg";
}

} // namespace
} // namespace siftvs::experiments
