// PlaneHomographyController on points of a known plane seen from known poses, the plane fronto-parallel
// or 70 deg oblique in the desired view: its error is the true pose error, its twist ViSP's PBVS law
// within the limits, and in a closed loop it brings the camera to the desired pose along a nearly
// straight line from 60 deg of roll and 0.2 m away; too few, NaN or degenerate input is refused.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <visp3/core/vpThetaUVector.h>

#include <siftvs/Exception.h>
#include <siftvs/control/PlaneHomographyController.h>
#include <siftvs/control/RunScore.h>
#include <siftvs/control/ServoLoop.h>
#include <siftvs/control/SimulatorCameraRobot.h>

#include "PoseScenes.h"

namespace siftvs::control
{
namespace
{

using test::planeOf;

constexpr double kPoseTolerance = 1e-8; // m, rad: a homography of exact points

TEST(PlaneHomographyController, ErrorAndTwistAreThePoseErrorsPbvs)
{
  for (const double tiltDeg : {0.0, 40.0, 70.0}) {
    const test::PoseScene scene(vpMath::rad(tiltDeg), 0.3, 3);
    PlaneHomographyController c(planeOf(scene.normal, scene.distance), 2.0, 10.0, 10.0); // limits out of the way
    const vpHomogeneousMatrix cdMc(0.02, -0.015, 0.03, vpMath::rad(4), vpMath::rad(-3), vpMath::rad(20));
    const vpColVector &v = c.computeControlLaw(scene.seenFrom(cdMc));
    const vpTranslationVector t = cdMc.getTranslationVector();
    const vpThetaUVector tu(cdMc.getRotationMatrix());
    const vpTranslationVector ctcd = cdMc.inverse().getTranslationVector();
    for (unsigned int i = 0; i < 3; ++i) {
      EXPECT_NEAR(c.error()[i], t[i], kPoseTolerance) << tiltDeg << " " << i;
      EXPECT_NEAR(c.error()[i + 3], tu[i], kPoseTolerance) << tiltDeg << " " << i;
      EXPECT_NEAR(v[i], 2.0 * ctcd[i], 2.0 * kPoseTolerance) << tiltDeg << " " << i;
      EXPECT_NEAR(v[i + 3], -2.0 * tu[i], 2.0 * kPoseTolerance) << tiltDeg << " " << i;
    }
    EXPECT_EQ(c.featureNames().size(), 6u);
  }
}


TEST(PlaneHomographyController, TheLimitsScaleTheWholeTwist)
{
  const test::PoseScene scene(vpMath::rad(30.0), 0.3, 5);
  PlaneHomographyController free(planeOf(scene.normal, scene.distance), 7.5, 100.0, 100.0);
  PlaneHomographyController limited(planeOf(scene.normal, scene.distance), 7.5, 0.2, 1.0);
  const Correspondences seen = scene.seenFrom(vpHomogeneousMatrix(0.1, 0.05, -0.08, 0.2, -0.1, 0.9));
  const vpColVector a = free.computeControlLaw(seen);
  const vpColVector b = limited.computeControlLaw(seen);
  const double linear = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  const double angular = std::sqrt(b[3] * b[3] + b[4] * b[4] + b[5] * b[5]);
  EXPECT_LE(linear, 0.2 + 1e-12);
  EXPECT_LE(angular, 1.0 + 1e-12);
  EXPECT_TRUE(std::abs(linear - 0.2) < 1e-12 || std::abs(angular - 1.0) < 1e-12); // one limit reached
  const double k = b[0] / a[0];
  for (unsigned int i = 0; i < 6; ++i) {
    EXPECT_NEAR(b[i], k * a[i], 1e-12) << i; // the direction kept
  }
}


TEST(PlaneHomographyController, ServoesToAnObliqueViewAlongAStraightLine)
{
  const test::PoseScene scene(vpMath::rad(70.0), 0.2, 9);
  PlaneHomographyController c(planeOf(scene.normal, scene.distance), 7.5, 0.2, 1.0);
  const vpHomogeneousMatrix cdMc0(0.1, -0.12, -0.1, vpMath::rad(10), vpMath::rad(-15), vpMath::rad(60));
  SimulatorCameraRobot robot(cdMc0); // world frame = desired camera frame
  struct PlaneObserver : Observer
  {
    const test::PoseScene &scene;
    const Robot &robot;
    ObservationStats stats;
    PlaneObserver(const test::PoseScene &s, const Robot &r) : scene(s), robot(r) {}
    void observe(Correspondences &out) override { out = scene.seenFrom(robot.pose()); }
    const ObservationStats &lastStats() const override { return stats; }
  } observer(scene, robot);
  LoopOptions options;
  options.maxIterations = 300;
  ServoLoop loop(observer, c, robot, options);
  RunScorer scorer;
  loop.addListener(scorer);
  loop.setGroundTruth([&robot] { return robot.pose(); });
  const LoopOutcome outcome = loop.run();
  EXPECT_EQ(outcome.reason, StopReason::Settled) << outcome.message;
  EXPECT_TRUE(scorer.score().strictSuccess) << 1e3 * scorer.score().finalTranslation << " mm";
  EXPECT_LT(scorer.score().pathRatio, 1.02); // PBVS: a straight line, as the rotation and translation go together
}


TEST(PlaneHomographyController, RefusesWhatItCannotUse)
{
  const test::PoseScene scene(0.0, 0.3, 1);
  const PlaneDepth plane = planeOf(scene.normal, scene.distance);
  EXPECT_THROW(PlaneHomographyController(PlaneDepth{0.0, 0.0, -1.0}, 1.0, 1.0, 1.0), Exception);
  EXPECT_THROW(PlaneHomographyController(PlaneDepth{std::nan(""), 0.0, 1.0}, 1.0, 1.0, 1.0), Exception);
  EXPECT_THROW(PlaneHomographyController(plane, 0.0, 1.0, 1.0), Exception);
  EXPECT_THROW(PlaneHomographyController(plane, 1.0, std::numeric_limits<double>::infinity(), 1.0), Exception);
  PlaneHomographyController c(plane, 1.0, 1.0, 1.0);
  Correspondences seen = scene.seenFrom(vpHomogeneousMatrix(0.01, 0, 0, 0, 0, 0.1));
  Correspondences few(seen.begin(), seen.begin() + 7);
  try {
    c.computeControlLaw(few);
    ADD_FAILURE() << "7 correspondences accepted";
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::TooFewCorrespondences);
  }
  Correspondences bad = seen;
  bad[3].current.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(c.computeControlLaw(bad), Exception);
  Correspondences same = seen;
  for (Correspondence &k : same) {
    k.current = seen[0].current; // every point at one place
    k.desired = seen[0].desired;
  }
  EXPECT_THROW(c.computeControlLaw(same), Exception);
}

} // namespace
} // namespace siftvs::control
