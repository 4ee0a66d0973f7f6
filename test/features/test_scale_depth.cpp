// ScaleDepthEstimator: on ideal keypoints the plane fitted to the scale-ratio depths is the true
// plane; with keypoint noise and wrong matches it stays close where a plain mean would not; it
// falls back to a constant when the plane is not determined; and MomentServo's interaction matrix
// with DepthMode::ScalePlane is exact for the plane it used (finite differences with that plane).
#include "ScaleDepth.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <siftvs/MomentServo.h>
#include <siftvs/synthetic/SyntheticScene.h>

#include "FiniteDifference.h"

namespace siftvs
{
using namespace siftvs::synthetic;
namespace
{

constexpr double kDeg = M_PI / 180.0;
constexpr double kZstar = 0.3;                // m
constexpr double kIdealTolerance = 1e-9;      // relative, ideal keypoints
constexpr double kNoisyCTolerance = 0.02;     // relative error of 1/Z at the principal point, noisy
constexpr double kNoisySlopeTolerance = 0.15; // |A|, |B| error relative to C, noisy
constexpr double kInteractionTolerance = 1e-6;

// 300 keypoints over the 0.3 m target
SyntheticScene scene(unsigned int seed = 5)
{
  SceneOptions options;
  options.count = 300;
  options.halfWidth = 0.12;
  options.halfHeight = 0.09;
  options.seed = seed;
  return SyntheticScene(options);
}

TEST(ScaleDepth, IdealKeypointsGiveTheTruePlane)
{
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  ScaleDepthEstimator estimator;
  for (const auto &d :
       {std::array<double, 6>{0, 0, 0.1, 0, 0, 0}, std::array<double, 6>{0.03, -0.02, -0.06, 15, -10, 40},
        std::array<double, 6>{-0.04, 0.01, 0.05, -20, 5, 170}}) {
    const vpHomogeneousMatrix cMo = displacedPose(cdMo, d[0], d[1], d[2], d[3] * kDeg, d[4] * kDeg, d[5] * kDeg);
    const PlaneDepth truth = SyntheticScene::planeInCamera(cMo);
    bool used = false;
    const PlaneDepth p = estimator.plane(scene().correspondences(cMo, cdMo), kZstar, &used);
    EXPECT_TRUE(used);
    EXPECT_NEAR(p.C, truth.C, kIdealTolerance * truth.C);
    EXPECT_NEAR(p.A, truth.A, kIdealTolerance * truth.C);
    EXPECT_NEAR(p.B, truth.B, kIdealTolerance * truth.C);
  }
  // fronto-parallel: the constant is exact too
  const vpHomogeneousMatrix closer = displacedPose(cdMo, 0.01, 0, 0.1, 0, 0, 0.3);
  EXPECT_NEAR(estimator.constant(scene().correspondences(closer, cdMo), kZstar).C, 1.0 / 0.2, 1e-9);
}

TEST(ScaleDepth, RobustToNoiseAndWrongMatches)
{
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  const vpHomogeneousMatrix cMo = displacedPose(cdMo, 0.02, -0.02, -0.05, 12 * kDeg, -8 * kDeg, 30 * kDeg);
  const PlaneDepth truth = SyntheticScene::planeInCamera(cMo);
  std::mt19937 rng(3);
  KeypointNoise noise;
  noise.position = 1e-3;
  noise.relativeScale = 0.05;
  noise.angle = 0.05;
  noise.outlierFraction = 0.2;
  ScaleDepthEstimator estimator;
  for (int trial = 0; trial < 10; ++trial) {
    Correspondences c = scene(10 + static_cast<unsigned int>(trial)).correspondences(cMo, cdMo, noise, &rng);
    std::uniform_real_distribution<double> factor(0.3, 3.0);
    for (std::size_t i = 0; i < c.size(); i += 5) {
      c[i].current.scale *= factor(rng); // and wrong scales on a fifth of them
    }
    bool used = false;
    const PlaneDepth p = estimator.plane(c, kZstar, &used);
    EXPECT_TRUE(used);
    EXPECT_NEAR(p.C, truth.C, kNoisyCTolerance * truth.C) << trial;
    EXPECT_NEAR(p.A, truth.A, kNoisySlopeTolerance * truth.C) << trial;
    EXPECT_NEAR(p.B, truth.B, kNoisySlopeTolerance * truth.C) << trial;
    double mean = 0.0; // what a plain mean of the ratios would give: far off
    for (const Correspondence &k : c) {
      mean += k.current.scale / (k.desired.scale * kZstar);
    }
    mean /= static_cast<double>(c.size());
    EXPECT_GT(std::abs(mean - truth.C), std::abs(p.C - truth.C)) << trial;
  }
}

TEST(ScaleDepth, FallsBackToAConstantWhenThePlaneIsUndetermined)
{
  Correspondences line;
  for (int i = 0; i < 20; ++i) {
    Correspondence c;
    c.current = SiftPoint{0.01 * i, 0.0, 0.011, 0.0}; // all on y = 0: B is not determined
    c.desired = SiftPoint{0.01 * i, 0.0, 0.010, 0.0};
    line.push_back(c);
  }
  ScaleDepthEstimator estimator;
  bool used = true;
  const PlaneDepth p = estimator.plane(line, kZstar, &used);
  EXPECT_FALSE(used);
  EXPECT_EQ(p.A, 0.0);
  EXPECT_NEAR(p.C, 1.1 / kZstar, 1e-12);

  // nearly on a line: 0.2 px across it at f = 600 px, with scales that would tilt the plane
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> across(-3e-4, 3e-4), scaleNoise(0.98, 1.02);
  for (Correspondence &c : line) {
    c.current.y = c.desired.y = across(rng);
    c.current.scale *= scaleNoise(rng);
  }
  used = true;
  estimator.plane(line, kZstar, &used);
  EXPECT_FALSE(used) << "a plane's slope across a line of keypoints comes from their noise alone";

  // too few keypoints
  Correspondences few(line.begin(), line.begin() + 4);
  few[1].current.y = few[1].desired.y = 0.05;
  few[3].current.y = few[3].desired.y = -0.05;
  used = true;
  estimator.plane(few, kZstar, &used);
  EXPECT_FALSE(used);
}

TEST(ScaleDepth, MomentServoInteractionIsExactForThePlaneItUsed)
{
  const SyntheticScene s = scene();
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  const vpHomogeneousMatrix cMo = displacedPose(cdMo, 0.02, 0.01, 0.04, 10 * kDeg, -12 * kDeg, 50 * kDeg);
  for (Scheme scheme : {Scheme::Decoupled4Dof, Scheme::Decoupled6Dof}) {
    MomentServo servo(scheme);
    servo.setDesiredDepth(kZstar);
    servo.setDepthMode(DepthMode::ScalePlane);
    servo.computeControlLaw(s.correspondences(cMo, cdMo));
    const PlaneDepth used = servo.lastDepthPlane();
    EXPECT_NE(used.A, 0.0); // a tilted view: the plane is not a constant
    // the error with that plane held fixed, moved by finite differences
    const auto f = [&](const vpHomogeneousMatrix &M) {
      MomentServo frozen(scheme);
      frozen.setDesiredDepth(kZstar);
      frozen.setDepthMode(DepthMode::UserPlane);
      frozen.setDepthPlane(used);
      frozen.computeControlLaw(s.correspondences(M, cdMo));
      return test::toEigen(frozen.error());
    };
    const Eigen::MatrixXd numeric = test::finiteDifferenceInteraction(f, cMo);
    const Eigen::MatrixXd analytic = test::toEigen(servo.interaction());
    std::string where;
    EXPECT_LT(test::maxRelativeError(analytic, numeric, &where), kInteractionTolerance) << where;
  }
}

} // namespace
} // namespace siftvs
