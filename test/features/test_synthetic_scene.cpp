// SyntheticScene and displacedPose: projections agree with ViSP's vpPoint, scale ~ 1/Z,
// orientation = direction of a short projected segment, the camera-frame plane, visibility,
// noise statistics and the outlier fraction.
#include <siftvs/synthetic/SyntheticScene.h>

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <visp3/core/vpPoint.h>
#include <visp3/core/vpThetaUVector.h>

#include <siftvs/Exception.h>

#include "KeypointKinematics.h"

namespace siftvs
{
using namespace siftvs::synthetic;
namespace
{

constexpr double kProjectionTolerance = 1e-12;
constexpr double kSegmentAngleTolerance = 1e-5; // a 1e-6 m segment vs the exact tangent (rad)
constexpr double kDeg = M_PI / 180.0;

TEST(SyntheticScene, ProjectsLikeVpPointWithScaleInverseToDepth)
{
  SceneOptions options;
  options.relief = 0.01;
  const SyntheticScene scene(options);
  const vpHomogeneousMatrix cMo = displacedPose(frontoParallelPose(0.4), 0.03, -0.02, 0.05, 0.2, -0.1, 1.0);
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const vpColVector &P = scene.point(i);
    vpPoint point(P[0], P[1], P[2]);
    point.track(cMo);
    const SiftPoint k = scene.observe(i, cMo).value();
    EXPECT_NEAR(k.x, point.get_x(), kProjectionTolerance);
    EXPECT_NEAR(k.y, point.get_y(), kProjectionTolerance);
    const SiftPoint far = scene.observe(i, displacedPose(cMo, 0, 0, -0.1, 0, 0, 0)).value();
    EXPECT_GT(k.scale, far.scale); // farther: smaller
  }
  // the scale ratio equals the depth ratio
  const SyntheticScene planar(SceneOptions{});
  const vpHomogeneousMatrix a = frontoParallelPose(0.3), b = frontoParallelPose(0.45);
  EXPECT_NEAR(planar.observe(0, a)->scale / planar.observe(0, b)->scale, 1.5, 1e-12);
}

TEST(SyntheticScene, OrientationIsTheDirectionOfAShortProjectedSegment)
{
  std::vector<vpColVector> pts(1, vpColVector(3, 0.0));
  pts[0][0] = 0.02;
  pts[0][1] = -0.03;
  const double theta = 0.7;
  const SyntheticScene scene(pts, {0.01}, {theta});
  const vpHomogeneousMatrix cMo = displacedPose(frontoParallelPose(0.3), 0.01, 0.02, 0.0, 20 * kDeg, -15 * kDeg, 2.0);
  vpPoint p0(0.02, -0.03, 0.0), p1(0.02 + 1e-6 * std::cos(theta), -0.03 + 1e-6 * std::sin(theta), 0.0);
  p0.track(cMo);
  p1.track(cMo);
  const double segment = std::atan2(p1.get_y() - p0.get_y(), p1.get_x() - p0.get_x());
  EXPECT_NEAR(wrapAngle(scene.observe(0, cMo)->angle - segment), 0.0, kSegmentAngleTolerance);
}

TEST(SyntheticScene, PlaneInCameraGivesTheInverseDepthOfEveryPoint)
{
  const SyntheticScene scene(SceneOptions{});
  const vpHomogeneousMatrix cMo = displacedPose(frontoParallelPose(0.35), 0.02, 0.01, 0.0, 25 * kDeg, 10 * kDeg, 0.5);
  const PlaneDepth plane = SyntheticScene::planeInCamera(cMo);
  for (std::size_t i = 0; i < scene.size(); ++i) {
    vpPoint p(scene.point(i)[0], scene.point(i)[1], scene.point(i)[2]);
    p.track(cMo);
    EXPECT_NEAR(plane.inverseDepth(p.get_x(), p.get_y()), 1.0 / p.get_Z(), 1e-10);
  }
}

TEST(SyntheticScene, DisplacedPoseIsTheCameraMotionInTheDesiredFrame)
{
  const vpHomogeneousMatrix cdMo = frontoParallelPose(0.3);
  const vpHomogeneousMatrix cMo = displacedPose(cdMo, 0.02, 0.0, 0.04, 0.0, 0.0, 25 * kDeg);
  const vpHomogeneousMatrix cdMc = cdMo * cMo.inverse();
  EXPECT_NEAR(cdMc[0][3], 0.02, 1e-15);
  EXPECT_NEAR(cdMc[2][3], 0.04, 1e-15);
  EXPECT_NEAR(vpThetaUVector(cdMc.getRotationMatrix())[2], 25 * kDeg, 1e-12);
  // moving the camera forward by 0.04 m brings the plane to 0.26 m
  EXPECT_NEAR(cMo[2][3], 0.26, 1e-15);
}

TEST(SyntheticScene, VisibilityNoiseAndOutliers)
{
  SceneOptions options;
  options.count = 2000;
  SyntheticScene scene(options);
  const vpHomogeneousMatrix cdMo = frontoParallelPose(0.3);
  EXPECT_EQ(scene.correspondences(cdMo, cdMo).size(), 2000u);
  scene.setFieldOfView(0.1, 0.1); // a third of the target's half width at 0.3 m
  const std::size_t visible = scene.correspondences(cdMo, cdMo).size();
  EXPECT_GT(visible, 200u);
  EXPECT_LT(visible, 600u);
  EXPECT_FALSE(scene.observe(0, displacedPose(cdMo, 0, 0, 0.0, 0, M_PI, 0)).has_value()); // behind
  scene.setFieldOfView(0.0, 0.0);

  KeypointNoise noise;
  noise.position = 1e-3;
  noise.outlierFraction = 0.2;
  std::mt19937 rng(4);
  const Correspondences clean = scene.correspondences(cdMo, cdMo);
  const Correspondences noisy = scene.correspondences(cdMo, cdMo, noise, &rng);
  std::size_t wrong = 0;
  double sumSq = 0.0;
  std::size_t inliers = 0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    const double dx = noisy[i].current.x - clean[i].current.x;
    const double dy = noisy[i].current.y - clean[i].current.y;
    if (std::abs(dx) > 5e-3 || std::abs(dy) > 5e-3) { // 5 sigma
      ++wrong;
    }
    else {
      sumSq += dx * dx;
      ++inliers;
    }
  }
  EXPECT_NEAR(static_cast<double>(wrong) / static_cast<double>(clean.size()), 0.2, 0.03);
  EXPECT_NEAR(std::sqrt(sumSq / static_cast<double>(inliers)), 1e-3, 5e-5);
  EXPECT_THROW(scene.correspondences(cdMo, cdMo, noise, nullptr), Exception);
  SceneOptions bad;
  bad.count = 0;
  EXPECT_THROW(SyntheticScene{bad}, Exception);
}

} // namespace
} // namespace siftvs
