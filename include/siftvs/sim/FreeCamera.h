/*!
  \file FreeCamera.h
  \brief A free-flying camera: a mocap body carrying a MuJoCo camera, moved by camera-frame twists
  exactly like ViSP's vpSimulatorCamera.
*/
#ifndef SIFTVS_SIM_FREECAMERA_H
#define SIFTVS_SIM_FREECAMERA_H

#include <siftvs/sim/Model.h>
#include <siftvs/sim/Scene.h>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <string>

namespace siftvs::sim
{

/*!
  \brief Drives the mocap body of a camera so that the camera has a given pose wMc.

  wMc is the camera pose in the world in the vision convention (x right, y down, z forward). The
  state kept here is wMc itself; the mocap position and quaternion are derived from it (through the
  camera's fixed pose in its body), so the rendered image matches pose() to rounding.
*/
class FreeCamera
{
public:
  /*!
    \param model      model holding the camera; must outlive this object
    \param cameraName a camera attached to a mocap body (a world child with mocap="true")
    \throws siftvs::Exception InvalidArgument if the camera does not exist or is not on a mocap body
  */
  explicit FreeCamera(Model &model, const std::string &cameraName = names::kFreeCamera);

  //! Id of the camera, for the Renderer.
  int cameraId() const noexcept { return m_cameraId; }

  //! Camera pose wMc (vision convention, metres).
  const vpHomogeneousMatrix &pose() const noexcept { return m_wMc; }

  //! Sets the camera pose wMc: updates mocap_pos / mocap_quat and the kinematics (mj_forward).
  void setPose(const vpHomogeneousMatrix &wMc);

  /*!
    \brief Moves the camera by a twist held for dt seconds, as vpSimulatorCamera::setVelocity(
    vpRobot::CAMERA_FRAME, v) with sampling time dt: v is first saturated like vpRobot::
    saturateVelocities (all components scaled by one factor so that |v_i| <= the max translation
    / rotation velocity), then wMc <- wMc * vpExponentialMap::direct(v, dt).
    \param v_c (vx, vy, vz, wx, wy, wz): camera velocity in the current camera frame, m/s and rad/s
    \param dt  duration in seconds, > 0
    \throws siftvs::Exception InvalidArgument unless v_c has 6 finite entries and dt > 0
  */
  void applyTwist(const vpColVector &v_c, double dt);

  //! Max translation speed in m/s used by the saturation (default 1, as vpSimulatorCamera).
  void setMaxTranslationVelocity(double v) { m_maxTranslation = v; }
  //! Max rotation speed in rad/s used by the saturation (default pi/2, as vpSimulatorCamera).
  void setMaxRotationVelocity(double w) { m_maxRotation = w; }
  //! Max translation speed in m/s.
  double maxTranslationVelocity() const noexcept { return m_maxTranslation; }
  //! Max rotation speed in rad/s.
  double maxRotationVelocity() const noexcept { return m_maxRotation; }

private:
  Model *m_model;
  int m_cameraId = -1;
  int m_mocapId = -1;
  vpHomogeneousMatrix m_cMb; // body frame in the (vision) camera frame
  vpHomogeneousMatrix m_wMc;
  double m_maxTranslation = 1.0;
  double m_maxRotation = 1.5707963267948966;
};

} // namespace siftvs::sim

#endif
