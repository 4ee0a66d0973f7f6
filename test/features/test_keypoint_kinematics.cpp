// Single-keypoint interaction rows (position, orientation, scale) against central finite
// differences of SyntheticScene's ideal attributes, on fronto-parallel and tilted planes.
#include "KeypointKinematics.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <siftvs/synthetic/SyntheticScene.h>

#include "FiniteDifference.h"

namespace siftvs
{
using namespace siftvs::synthetic;
namespace
{

constexpr double kInteractionTolerance = 1e-7; // relative to max(1, |L|)
constexpr int kRandomPoses = 25;

using test::finiteDifferenceInteraction;
using test::maxRelativeError;
using test::randomPose;

// one keypoint's attributes (x, y, scale, angle) as an Eigen vector
Eigen::VectorXd attributes(const SyntheticScene &scene, std::size_t i, const vpHomogeneousMatrix &cMo)
{
  const SiftPoint p = scene.observe(i, cMo).value();
  Eigen::VectorXd a(4);
  a << p.x, p.y, p.scale, p.angle;
  return a;
}

// analytic rows in the same order
Eigen::MatrixXd analyticRows(const SiftPoint &p, const PlaneDepth &plane)
{
  Eigen::MatrixXd L(4, 6);
  const double rho = plane.inverseDepth(p.x, p.y);
  L.topRows<2>() = pointInteraction(p.x, p.y, rho);
  L.row(2) = scaleInteraction(p.x, p.y, p.scale, rho);
  L.row(3) = orientationInteraction(p.x, p.y, p.angle, plane);
  return L;
}

TEST(KeypointKinematics, RowsMatchFiniteDifferencesOnTiltedPlanes)
{
  std::mt19937 rng(7);
  SceneOptions options;
  options.count = 10;
  double worstSeen = 0.0;
  for (int k = 0; k < kRandomPoses; ++k) {
    options.seed = 100 + k;
    const SyntheticScene scene(options);
    const vpHomogeneousMatrix cMo = randomPose(rng, 30.0, 180.0);
    const PlaneDepth plane = SyntheticScene::planeInCamera(cMo);
    for (std::size_t i = 0; i < scene.size(); ++i) {
      const auto f = [&](const vpHomogeneousMatrix &M) { return attributes(scene, i, M); };
      const Eigen::MatrixXd numeric = finiteDifferenceInteraction(f, cMo);
      const Eigen::MatrixXd analytic = analyticRows(scene.observe(i, cMo).value(), plane);
      std::string where;
      const double err = maxRelativeError(analytic, numeric, &where);
      worstSeen = std::max(worstSeen, err);
      ASSERT_LT(err, kInteractionTolerance) << "pose " << k << " point " << i << ": " << where;
      ASSERT_FALSE(analytic.isApprox(numeric, 1e-15)) << "suspiciously identical: is FD testing itself?";
    }
  }
  std::cout << "[ keypoint rows ] max relative error " << worstSeen << std::endl;
}

TEST(KeypointKinematics, FrontoParallelOrientationFeelsOnlyRotations)
{
  const PlaneDepth plane = PlaneDepth::constant(0.3);
  const Row6 L = orientationInteraction(0.2, -0.1, 0.7, plane);
  EXPECT_DOUBLE_EQ(L[0], 0.0);
  EXPECT_DOUBLE_EQ(L[1], 0.0);
  EXPECT_NEAR(L[2], 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(L[5], -1.0); // camera rotation +wz turns keypoints by -wz
}

TEST(KeypointKinematics, WrapAngleMapsIntoHalfOpenInterval)
{
  EXPECT_DOUBLE_EQ(wrapAngle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrapAngle(-M_PI), M_PI);
  EXPECT_NEAR(wrapAngle(3.0 * M_PI + 0.1), -M_PI + 0.1, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.3), -0.3, 1e-15);
  EXPECT_NEAR(wrapAngle(2.0 * M_PI - 0.2), -0.2, 1e-12);
}

} // namespace
} // namespace siftvs
