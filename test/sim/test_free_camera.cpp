// The free camera integrates camera-frame twists exactly as vpSimulatorCamera.
#include <siftvs/Exception.h>
#include <siftvs/sim/FreeCamera.h>
#include <siftvs/sim/Model.h>
#include <siftvs/sim/PoseDisplacement.h>
#include <siftvs/sim/Scene.h>

#include "CameraModel.h"
#include "ModelPaths.h"

#include <gtest/gtest.h>

#include "PoseCompare.h"
#include <visp3/robot/vpSimulatorCamera.h>

#include <cmath>
#include <random>

namespace
{

constexpr double kPoseTolerance = 1e-12;      // identical arithmetic: only rounding may differ
constexpr double kMujocoPoseTolerance = 1e-9; // through mocap quaternion and MuJoCo kinematics
constexpr double kSamplingTime = 0.04;        // s
constexpr int kSteps = 200;
constexpr unsigned kSeed = 7;

using siftvs::sim::FreeCamera;
using siftvs::sim::Model;

using siftvs::sim::test::maxDiff;

TEST(FreeCamera, StartsAtTheReferencePose)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera));
  FreeCamera camera(model);
  EXPECT_LT(maxDiff(camera.pose(), siftvs::sim::referenceCameraPose(model, camera.cameraId())), kMujocoPoseTolerance);
}

TEST(FreeCamera, DefaultSaturationMatchesVpSimulatorCamera)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera));
  FreeCamera camera(model);
  vpSimulatorCamera robot;
  EXPECT_DOUBLE_EQ(camera.maxTranslationVelocity(), robot.getMaxTranslationVelocity());
  EXPECT_DOUBLE_EQ(camera.maxRotationVelocity(), robot.getMaxRotationVelocity());
}

TEST(FreeCamera, TwistIntegrationMatchesVpSimulatorCamera)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera));
  FreeCamera camera(model);
  vpSimulatorCamera robot;
  robot.setSamplingTime(kSamplingTime);
  robot.setPosition(camera.pose());
  std::mt19937 rng(kSeed);
  // Some twists exceed the 1 m/s and 90 deg/s limits, to exercise the saturation too.
  std::normal_distribution<double> lin(0.0, 0.4), ang(0.0, 0.8);
  vpColVector v(6);
  for (int k = 0; k < kSteps; ++k) {
    for (unsigned int i = 0; i < 6; ++i) {
      v[i] = i < 3 ? lin(rng) : ang(rng);
    }
    robot.setVelocity(vpRobot::CAMERA_FRAME, v);
    camera.applyTwist(v, kSamplingTime);
    ASSERT_LT(maxDiff(camera.pose(), robot.getPosition()), kPoseTolerance) << "step " << k;
  }
}

TEST(FreeCamera, MujocoCameraFollowsThePose)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera));
  FreeCamera camera(model);
  const vpHomogeneousMatrix wMc = camera.pose() * siftvs::sim::displacementToPose({30, -10, 25, 15, -20, 100});
  camera.setPose(wMc);
  EXPECT_LT(maxDiff(camera.pose(), wMc), kPoseTolerance);
  EXPECT_LT(maxDiff(siftvs::sim::cameraPose(*model.data(), camera.cameraId()), wMc), kMujocoPoseTolerance);
  vpColVector v(6);
  v[2] = 0.1;
  v[5] = 0.3;
  camera.applyTwist(v, kSamplingTime);
  EXPECT_LT(maxDiff(siftvs::sim::cameraPose(*model.data(), camera.cameraId()), camera.pose()), kMujocoPoseTolerance);
}

TEST(FreeCamera, RejectsBadInput)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera));
  FreeCamera camera(model);
  EXPECT_THROW(camera.applyTwist(vpColVector(5), kSamplingTime), siftvs::Exception);
  EXPECT_THROW(camera.applyTwist(vpColVector(6), 0.0), siftvs::Exception);
  vpColVector v(6);
  v[0] = std::nan("");
  EXPECT_THROW(camera.applyTwist(v, kSamplingTime), siftvs::Exception);
  Model katana(siftvs::sim::scenePath(siftvs::sim::SceneKind::Katana));
  EXPECT_THROW(FreeCamera(katana, "eye_in_hand"), siftvs::Exception); // not on a mocap body
  EXPECT_THROW(FreeCamera(model, "nope"), siftvs::Exception);
}

} // namespace
