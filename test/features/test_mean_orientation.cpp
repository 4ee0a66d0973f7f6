// FeatureMeanOrientation and the de-rotation stage (AlignedCorrespondences): interaction against
// finite differences, the sign of the rotation, the +-pi cut, buffer reuse and input errors.
#include <siftvs/FeatureMeanOrientation.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <siftvs/Exception.h>

#include "FeatureFixtures.h"
#include "KeypointKinematics.h"

namespace siftvs
{
using namespace siftvs::synthetic;
namespace
{

constexpr double kInteractionTolerance = 1e-6; // relative to max(1, |L|)
constexpr double kAngleTolerance = 1e-12;      // rad
constexpr int kRandomPoses = 24;

using test::checkAgainstFiniteDifferences;
using test::FeatureEvaluation;

// the de-rotated points as one vector (2n), to differentiate the whole stage at once
Eigen::VectorXd derotatedPoints(const SyntheticScene &scene, const vpHomogeneousMatrix &cdMo,
                                const vpHomogeneousMatrix &cMo)
{
  AlignedCorrespondences a;
  a.build(scene.correspondences(cMo, cdMo), SyntheticScene::planeInCamera(cMo));
  Eigen::VectorXd v(2 * a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    v.segment<2>(2 * static_cast<Eigen::Index>(i)) = a.derotated(i);
  }
  return v;
}

TEST(MeanOrientation, AnalyticMatchesFiniteDifferences)
{
  FeatureEvaluation<FeatureMeanOrientation> eval{[] { return FeatureMeanOrientation(); }};
  const double worst = checkAgainstFiniteDifferences(eval, kRandomPoses, kInteractionTolerance, 41, 170.0);
  std::cout << "[ mean orientation ] max relative error " << worst << std::endl;
}

TEST(AlignedCorrespondences, DerotatedPointRatesMatchFiniteDifferences)
{
  std::mt19937 rng(51);
  double worst = 0.0;
  for (int k = 0; k < kRandomPoses; ++k) {
    SceneOptions options;
    options.count = test::pointCountFor(k);
    options.seed = 500 + static_cast<unsigned int>(k);
    const SyntheticScene scene(options);
    const vpHomogeneousMatrix cdMo = test::randomPose(rng, 20.0, 10.0);
    const vpHomogeneousMatrix cMo = test::randomPose(rng, 20.0, 150.0);
    const auto f = [&](const vpHomogeneousMatrix &M) { return derotatedPoints(scene, cdMo, M); };
    const Eigen::MatrixXd numeric = test::finiteDifferenceInteraction(f, cMo);
    AlignedCorrespondences a;
    a.build(scene.correspondences(cMo, cdMo), SyntheticScene::planeInCamera(cMo));
    Eigen::MatrixXd analytic(2 * a.size(), 6);
    for (std::size_t i = 0; i < a.size(); ++i) {
      analytic.middleRows<2>(2 * static_cast<Eigen::Index>(i)) = a.derotatedInteraction(i);
    }
    std::string where;
    const double err = test::maxRelativeError(analytic, numeric, &where);
    worst = std::max(worst, err);
    EXPECT_LT(err, kInteractionTolerance) << "pose " << k << ": " << where;
  }
  std::cout << "[ de-rotated points ] max relative error " << worst << std::endl;
}

TEST(MeanOrientation, CameraRollTurnsKeypointsTheOtherWay)
{
  SceneOptions options;
  options.count = 30;
  const SyntheticScene scene(options);
  const vpHomogeneousMatrix cdMo = frontoParallelPose(0.3);
  for (double gamma : {0.4, -1.3, 2.9, -3.1}) {
    FeatureMeanOrientation s, sStar;
    s.buildFrom(scene.correspondences(displacedPose(cdMo, 0, 0, 0, 0, 0, gamma), cdMo), PlaneDepth::constant(0.3),
                sStar);
    EXPECT_NEAR(s.error(sStar)[0], -gamma, kAngleTolerance) << "gamma " << gamma;
    EXPECT_NEAR(s.interaction()[0][5], -1.0, 1e-12);
  }
}

TEST(AlignedCorrespondences, HalfTurnStaysConsistentAcrossThePiCut)
{
  // differences of +-pi +- noise must average to about pi in magnitude, not to 0
  Correspondences c;
  for (int i = 0; i < 20; ++i) {
    const double jitter = (i % 2 == 0 ? 1.0 : -1.0) * 0.01 * (1 + i % 3);
    const double phi = 0.1 * i;
    c.push_back(Correspondence{SiftPoint{0.01 * i, -0.01 * i, 0.01, wrapAngle(phi + M_PI + jitter)},
                               SiftPoint{-0.01 * i, 0.01 * i, 0.01, phi}});
  }
  AlignedCorrespondences a;
  a.build(c, PlaneDepth::constant(0.3));
  EXPECT_GT(std::abs(a.orientationError()), M_PI - 0.05);
}

TEST(AlignedCorrespondences, KeepsCapacityWhenTheSetShrinksAndGrows)
{
  SceneOptions options;
  options.count = 100;
  const SyntheticScene scene(options);
  const vpHomogeneousMatrix cdMo = frontoParallelPose(0.3);
  Correspondences c = scene.correspondences(cdMo, cdMo);
  AlignedCorrespondences a;
  a.build(c, PlaneDepth::constant(0.3));
  const Eigen::Vector2d *first = &a.derotated(0);
  c.resize(40);
  a.build(c, PlaneDepth::constant(0.3));
  EXPECT_EQ(a.size(), 40u);
  EXPECT_EQ(&a.derotated(0), first); // no reallocation
}

TEST(AlignedCorrespondences, RejectsBadInputAndKeepsItsState)
{
  SceneOptions options;
  options.count = 10;
  const SyntheticScene scene(options);
  const vpHomogeneousMatrix cdMo = frontoParallelPose(0.3);
  const Correspondences good = scene.correspondences(cdMo, cdMo);
  AlignedCorrespondences a;
  a.build(good, PlaneDepth::constant(0.3));
  const double before = a.derotated(3).x();

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::pair<Correspondences, Exception::Code>> cases;
  cases.push_back({{}, Exception::Code::TooFewCorrespondences});
  for (double bad : {nan, inf}) {
    Correspondences c = good;
    c[3].current.x = bad;
    cases.push_back({c, Exception::Code::InvalidValue});
    c = good;
    c[5].desired.angle = bad;
    cases.push_back({c, Exception::Code::InvalidValue});
  }
  for (double bad : {0.0, -0.01}) {
    Correspondences c = good;
    c[2].current.scale = bad;
    cases.push_back({c, Exception::Code::InvalidValue});
  }
  for (const auto &[c, code] : cases) {
    try {
      a.build(c, PlaneDepth::constant(0.3));
      ADD_FAILURE() << "expected an exception";
    }
    catch (const Exception &e) {
      EXPECT_EQ(e.code(), code) << e.what();
    }
  }
  EXPECT_THROW(a.build(good, PlaneDepth::constant(-0.3)), Exception); // non-positive depth
  EXPECT_THROW(a.build(good, PlaneDepth{nan, 0.0, 1.0}), Exception);
  EXPECT_EQ(a.size(), good.size());
  EXPECT_DOUBLE_EQ(a.derotated(3).x(), before);
}

} // namespace
} // namespace siftvs
