// Intrinsics from fovy and resolution; poses in the vision convention.
#include <siftvs/Exception.h>
#include <siftvs/sim/Model.h>
#include <siftvs/sim/Scene.h>

#include "CameraModel.h"
#include "ModelPaths.h"

#include <gtest/gtest.h>

#include "PoseCompare.h"
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/core/vpTranslationVector.h>

#include <cmath>

namespace
{

constexpr double kExact = 1e-12;
constexpr double kPoseTolerance = 1e-9;

using siftvs::sim::Model;

using siftvs::sim::test::maxDiff;

TEST(CameraModel, IntrinsicsFollowMujocosSymmetricFrustum)
{
  const vpCameraParameters cam = siftvs::sim::cameraParameters(45.0, 640, 480);
  const double f = 240.0 / std::tan(22.5 * M_PI / 180.0);
  EXPECT_NEAR(cam.get_px(), f, kExact);
  EXPECT_NEAR(cam.get_py(), f, kExact);
  EXPECT_NEAR(cam.get_u0(), 319.5, kExact);
  EXPECT_NEAR(cam.get_v0(), 239.5, kExact);
  // fovy is vertical: the horizontal focal length does not depend on the width.
  EXPECT_NEAR(siftvs::sim::cameraParameters(45.0, 320, 480).get_px(), f, kExact);
}

TEST(CameraModel, BadIntrinsicsArgumentsThrow)
{
  EXPECT_THROW(siftvs::sim::cameraParameters(45.0, 0, 480), siftvs::Exception);
  EXPECT_THROW(siftvs::sim::cameraParameters(0.0, 640, 480), siftvs::Exception);
  EXPECT_THROW(siftvs::sim::cameraParameters(180.0, 640, 480), siftvs::Exception);
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera));
  EXPECT_THROW(siftvs::sim::cameraParameters(*model.model(), 5, 640, 480), siftvs::Exception);
}

TEST(CameraModel, PosQuatRoundTrip)
{
  const vpHomogeneousMatrix M(vpTranslationVector(0.1, -0.2, 0.3), vpRotationMatrix(vpRxyzVector(0.3, -1.2, 2.5)));
  mjtNum pos[3];
  mjtNum quat[4];
  siftvs::sim::poseToPosQuat(M, pos, quat);
  EXPECT_LT(maxDiff(siftvs::sim::poseFromPosQuat(pos, quat), M), kPoseTolerance);
}

TEST(CameraModel, VisionFrameIsMujocoFrameTurnedAboutX)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::Katana));
  model.resetToKeyframe("reference");
  const int cam = model.id(mjOBJ_CAMERA, "eye_in_hand");
  const vpHomogeneousMatrix wMc = siftvs::sim::cameraPose(*model.data(), cam);
  const mjtNum *xmat = model.data()->cam_xmat + 9 * cam;
  for (unsigned int r = 0; r < 3; ++r) {
    EXPECT_NEAR(wMc[r][0], xmat[3 * r + 0], kExact);  // x: right in both
    EXPECT_NEAR(wMc[r][1], -xmat[3 * r + 1], kExact); // y: down = -MuJoCo up
    EXPECT_NEAR(wMc[r][2], -xmat[3 * r + 2], kExact); // z: forward = -MuJoCo z
    EXPECT_NEAR(wMc[r][3], model.data()->cam_xpos[3 * cam + r], kExact);
  }
  // Body pose composed with the camera's pose in its body gives the same camera pose.
  const int body = model.model()->cam_bodyid[cam];
  EXPECT_LT(maxDiff(siftvs::sim::bodyPose(*model.data(), body) * siftvs::sim::cameraInBody(*model.model(), cam), wMc),
            kPoseTolerance);
}

TEST(CameraModel, ReferenceViewLooksStraightDownAtTheTargetCentre)
{
  for (auto kind : {siftvs::sim::SceneKind::Katana, siftvs::sim::SceneKind::FreeCamera}) {
    Model model(siftvs::sim::scenePath(kind));
    const int cam = siftvs::sim::servoCameraId(model);
    const vpHomogeneousMatrix wMc = siftvs::sim::referenceCameraPose(model, cam);
    const siftvs::sim::TargetGeometry target = siftvs::sim::targetGeometry(model);
    const vpHomogeneousMatrix cMo = wMc.inverse() * target.wMo;
    // Identity rotation, target centre 0.25 m ahead on the optical axis.
    EXPECT_LT(maxDiff(cMo, vpHomogeneousMatrix(0, 0, 0.25, 0, 0, 0)), 1e-6);
    EXPECT_NEAR(target.halfWidth, 0.15, kExact);
    EXPECT_NEAR(target.halfHeight, 0.15, kExact);
  }
}

TEST(CameraModel, PosterSceneIsTheLookAtProtocols)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::Poster));
  const int cam = siftvs::sim::servoCameraId(model);
  // 640x480, fx = fy = 502.3 px (to the 1e-3 px that fovy's four decimals give), the image centre
  const vpCameraParameters K = siftvs::sim::cameraParameters(*model.model(), cam, 640, 480);
  EXPECT_NEAR(K.get_px(), 502.3, 1e-3);
  EXPECT_NEAR(K.get_py(), 502.3, 1e-3);
  EXPECT_NEAR(K.get_u0(), 319.5, kExact);
  EXPECT_NEAR(K.get_v0(), 239.5, kExact);
  // 0.60 m above the poster's centre, fronto-parallel and upright; a 0.8 x 0.6 m poster
  const vpHomogeneousMatrix cMo =
      siftvs::sim::referenceCameraPose(model, cam).inverse() * siftvs::sim::targetGeometry(model).wMo;
  EXPECT_LT(maxDiff(cMo, vpHomogeneousMatrix(0, 0, 0.60, 0, 0, 0)), 1e-6);
  EXPECT_NEAR(siftvs::sim::targetGeometry(model).halfWidth, 0.40, kExact);
  EXPECT_NEAR(siftvs::sim::targetGeometry(model).halfHeight, 0.30, kExact);
}

} // namespace
