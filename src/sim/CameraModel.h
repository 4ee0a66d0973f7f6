/*!
  \file CameraModel.h
  \brief Intrinsics and poses of MuJoCo cameras in the vision convention used by ViSP.

  Frames: a MuJoCo camera looks along its -z axis with +y up. The vision camera frame c has x right,
  y down, z forward (along the optical axis); it is the MuJoCo camera frame turned 180 deg about x:
  p_c = diag(1, -1, -1) p_mj. World frame w is MuJoCo's world. All translations in metres.

  Internal to siftvs::sim (src/sim/, not installed; tests reach it through siftvs_sim_internal).
*/
#ifndef SIFTVS_SIM_CAMERAMODEL_H
#define SIFTVS_SIM_CAMERAMODEL_H

#include <mujoco/mujoco.h>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>

namespace siftvs::sim
{

/*!
  \brief Pinhole intrinsics of a MuJoCo 2.2 camera rendered at width x height pixels.

  MuJoCo's fovy is the vertical field of view and its frustum is symmetric, so pixels are square
  and the principal point is centred: px = py = (height / 2) / tan(fovy / 2),
  u0 = (width - 1) / 2, v0 = (height - 1) / 2 (pixel-centre indices, v down). No distortion.
  \param fovyDeg vertical field of view in degrees, in (0, 180)
  \param width image width, pixels (> 0)
  \param height image height, pixels (> 0)
  \throws siftvs::Exception InvalidArgument for a non-positive size or a fovy out of range
*/
vpCameraParameters cameraParameters(double fovyDeg, int width, int height);

//! Intrinsics of camera camId of m at width x height pixels (see the overload above).
vpCameraParameters cameraParameters(const mjModel &m, int camId, int width, int height);

//! Rotation 180 deg about x: maps the vision camera frame to MuJoCo's camera frame (and back).
vpHomogeneousMatrix mujocoCameraToVision();

//! Pose from a MuJoCo position and unit quaternion (w, x, y, z).
vpHomogeneousMatrix poseFromPosQuat(const mjtNum pos[3], const mjtNum quat[4]);

//! Position and unit quaternion (w, x, y, z) of a pose, for mocap_pos / mocap_quat.
void poseToPosQuat(const vpHomogeneousMatrix &M, mjtNum pos[3], mjtNum quat[4]);

//! wMc: pose of camera camId in the world, vision convention; needs kinematics up to date.
vpHomogeneousMatrix cameraPose(const mjData &d, int camId);

//! bMc: pose of camera camId, vision convention, in the frame of the body it is attached to.
vpHomogeneousMatrix cameraInBody(const mjModel &m, int camId);

//! wMb: pose of body bodyId in the world (MuJoCo body frame); needs kinematics up to date.
vpHomogeneousMatrix bodyPose(const mjData &d, int bodyId);

//! wMg: pose of geom geomId in the world (MuJoCo geom frame); needs kinematics up to date.
vpHomogeneousMatrix geomPose(const mjData &d, int geomId);

} // namespace siftvs::sim

#endif
