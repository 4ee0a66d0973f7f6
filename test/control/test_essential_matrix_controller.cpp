// EssentialMatrixController on points with relief (a plane and points up to 5 cm above it) seen from known
// poses, the plane fronto-parallel or 60 deg oblique in the desired view: its error is the true pose error,
// its twist ViSP's PBVS law within the limits; at the view's centre only the rotation, for coplanar points
// the plane's homography; in a closed loop it brings the camera to the desired pose along a nearly straight
// line; too few or NaN input is refused.
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <visp3/core/vpThetaUVector.h>

#include <siftvs/Exception.h>
#include <siftvs/control/EssentialMatrixController.h>
#include <siftvs/control/RunScore.h>
#include <siftvs/control/ServoLoop.h>
#include <siftvs/control/SimulatorCameraRobot.h>

#include "PoseScenes.h"

namespace siftvs::control
{
namespace
{

using test::planeOf;

constexpr double kPoseTolerance = 1e-7; // m, rad: E from exact points, through a 9x9 eigensolver
constexpr double kReliefShare = 0.3;    // of the points, above the plane (the median depth ratio stays the plane's)

TEST(EssentialMatrixController, ErrorAndTwistAreThePoseErrorsPbvs)
{
  for (const double tiltDeg : {0.0, 30.0, 60.0}) {
    const test::PoseScene scene(vpMath::rad(tiltDeg), 0.3, 3, 80, 0.05, kReliefShare);
    EssentialMatrixController c(planeOf(scene.normal, scene.distance), 2.0, 10.0, 10.0); // limits out of the way
    for (const vpHomogeneousMatrix &cdMc :
         {vpHomogeneousMatrix(0.02, -0.015, 0.03, vpMath::rad(4), vpMath::rad(-3), vpMath::rad(20)),
          vpHomogeneousMatrix(-0.1, 0.08, -0.05, vpMath::rad(-15), vpMath::rad(10), vpMath::rad(-120))}) {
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
    }
    EXPECT_EQ(c.featureNames().size(), 6u);
  }
}


TEST(EssentialMatrixController, TheLimitsScaleTheWholeTwist)
{
  const test::PoseScene scene(vpMath::rad(30.0), 0.3, 5, 80, 0.05, kReliefShare);
  EssentialMatrixController free(planeOf(scene.normal, scene.distance), 7.5, 100.0, 100.0);
  EssentialMatrixController limited(planeOf(scene.normal, scene.distance), 7.5, 0.2, 1.0);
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


// the hand-over's distance: a route switches 20 mm from a key view, where E must still be determined
TEST(EssentialMatrixController, StillDeterminedTwoCentimetresFromTheView)
{
  const test::PoseScene scene(vpMath::rad(60.0), 0.3, 7, 80, 0.05, kReliefShare);
  EssentialMatrixController c(planeOf(scene.normal, scene.distance), 1.0, 10.0, 10.0);
  const vpHomogeneousMatrix cdMc(0.012, -0.01, 0.012, vpMath::rad(3), vpMath::rad(-2), vpMath::rad(4));
  c.computeControlLaw(scene.seenFrom(cdMc));
  const vpTranslationVector t = cdMc.getTranslationVector();
  for (unsigned int i = 0; i < 3; ++i) {
    EXPECT_NEAR(c.error()[i], t[i], kPoseTolerance) << i;
  }
}


TEST(EssentialMatrixController, ServoesToAnObliqueViewAlongAStraightLine)
{
  const test::PoseScene scene(vpMath::rad(60.0), 0.25, 9, 80, 0.05, kReliefShare);
  EssentialMatrixController c(planeOf(scene.normal, scene.distance), 7.5, 0.2, 1.0);
  const vpHomogeneousMatrix cdMc0(0.1, -0.12, -0.1, vpMath::rad(10), vpMath::rad(-15), vpMath::rad(60));
  SimulatorCameraRobot robot(cdMc0); // world frame = desired camera frame
  struct ReliefObserver : Observer
  {
    const test::PoseScene &scene;
    const Robot &robot;
    ObservationStats stats;
    ReliefObserver(const test::PoseScene &s, const Robot &r) : scene(s), robot(r) {}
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
  // the last millimetres are below the parallax the relief shows (the rotation absorbs the rest): the pure
  // rotation then, t = 0; 3.8 mm measured here, a fifth of the hand-over's 20 mm
  EXPECT_EQ(outcome.reason, StopReason::Settled) << outcome.message;
  EXPECT_LT(scorer.score().finalTranslation, 0.005) << outcome.message;
  EXPECT_LT(scorer.score().pathRatio, 1.02); // PBVS: a straight line
}


TEST(EssentialMatrixController, RefusesWhatItCannotUse)
{
  const test::PoseScene scene(0.0, 0.3, 1, 80, 0.05, kReliefShare);
  const PlaneDepth plane = planeOf(scene.normal, scene.distance);
  try {
    EssentialMatrixController(PlaneDepth{0.0, 0.0, -1.0}, 1.0, 1.0, 1.0);
    ADD_FAILURE() << "a plane behind the camera accepted";
  }
  catch (const Exception &e) {
    EXPECT_NE(std::string(e.what()).find("EssentialMatrixController"), std::string::npos) << e.what();
  }
  EXPECT_THROW(EssentialMatrixController(PlaneDepth{std::nan(""), 0.0, 1.0}, 1.0, 1.0, 1.0), Exception);
  EXPECT_THROW(EssentialMatrixController(plane, 0.0, 1.0, 1.0), Exception);
  EXPECT_THROW(EssentialMatrixController(plane, 1.0, std::numeric_limits<double>::infinity(), 1.0), Exception);
  EssentialMatrixController c(plane, 1.0, 1.0, 1.0);
  const Correspondences seen = scene.seenFrom(vpHomogeneousMatrix(0.05, 0, 0, 0, 0, 0.1));
  const auto codeOf = [&c](const Correspondences &input) {
    try {
      c.computeControlLaw(input);
    }
    catch (const Exception &e) {
      return e.code();
    }
    ADD_FAILURE() << "accepted, error " << c.error().t();
    return Exception::Code::InvalidArgument; // no controller error has this code
  };
  EXPECT_EQ(codeOf(Correspondences(seen.begin(), seen.begin() + 7)), Exception::Code::TooFewCorrespondences);
  Correspondences bad = seen;
  bad[3].current.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(codeOf(bad), Exception::Code::InvalidValue);
}


// every point on the plane: E undetermined, the plane's homography gives the pose
TEST(EssentialMatrixController, CoplanarPointsTakeThePlanesHomography)
{
  const test::PoseScene flat(vpMath::rad(40.0), 0.3, 2, 80, 0.0, kReliefShare);
  EssentialMatrixController c(planeOf(flat.normal, flat.distance), 1.0, 10.0, 10.0);
  const vpHomogeneousMatrix cdMc(0.05, 0.02, 0.01, 0.1, 0.0, 0.3);
  c.computeControlLaw(flat.seenFrom(cdMc));
  const vpTranslationVector t = cdMc.getTranslationVector();
  const vpThetaUVector tu(cdMc.getRotationMatrix());
  for (unsigned int i = 0; i < 3; ++i) {
    EXPECT_NEAR(c.error()[i], t[i], kPoseTolerance) << i;
    EXPECT_NEAR(c.error()[i + 3], tu[i], kPoseTolerance) << i;
  }
}


// at the view's centre E says nothing: the pose is the pure rotation, no translation, so the loop settles there
TEST(EssentialMatrixController, AtTheViewsCentreOnlyTheRotation)
{
  const test::PoseScene scene(vpMath::rad(50.0), 0.3, 4, 80, 0.05, kReliefShare);
  EssentialMatrixController c(planeOf(scene.normal, scene.distance), 1.0, 10.0, 10.0);
  // 0.2 mm: below what the parallax shows; the rotation takes up its flow, about t/Z = 7e-4 rad
  for (const auto &[shiftM, tolerance] : {std::pair{0.0, kPoseTolerance}, std::pair{0.0002, 1e-3}}) {
    const vpHomogeneousMatrix cdMc(shiftM, 0.0, 0.0, 0.1, -0.05, 0.4);
    c.computeControlLaw(scene.seenFrom(cdMc));
    const vpThetaUVector tu(cdMc.getRotationMatrix());
    for (unsigned int i = 0; i < 3; ++i) {
      EXPECT_EQ(c.error()[i], 0.0) << i;
      EXPECT_NEAR(c.error()[i + 3], tu[i], tolerance) << i;
    }
  }
}

} // namespace
} // namespace siftvs::control
