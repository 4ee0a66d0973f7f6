#include <siftvs/control/SimulatorCameraRobot.h>

#include <cmath>

#include "Numeric.h"

namespace siftvs::control
{
namespace
{

// far above any controller's limits: vpSimulatorCamera must not clip (it would, with a warning)
constexpr double kUnlimitedLinear = 1e3;  // m/s
constexpr double kUnlimitedAngular = 1e3; // rad/s

} // namespace


// a camera at wMc without speed limits of its own
SimulatorCameraRobot::SimulatorCameraRobot(const vpHomogeneousMatrix &wMc)
{
  m_camera.setMaxTranslationVelocity(kUnlimitedLinear);
  m_camera.setMaxRotationVelocity(kUnlimitedAngular);
  m_camera.setPosition(wMc);
}


// wMc <- wMc exp(v period)
RobotStatus SimulatorCameraRobot::applyTwist(const vpColVector &v_c, double period)
{
  if (v_c.size() != 6 || !detail::isPositiveFinite(period)) {
    return {RobotStop::Fault, "SimulatorCameraRobot: needs a 6-vector twist and a positive period"};
  }
  for (unsigned int i = 0; i < 6; ++i) {
    if (!std::isfinite(v_c[i])) {
      return {RobotStop::Fault, "SimulatorCameraRobot: the twist has a NaN or infinite component"};
    }
  }
  m_camera.setSamplingTime(period);
  m_camera.setVelocity(vpRobot::CAMERA_FRAME, v_c);
  return {};
}


// the camera pose
vpHomogeneousMatrix SimulatorCameraRobot::pose() const { return m_camera.getPosition(); }


// every pose is reachable
RobotStatus SimulatorCameraRobot::moveTo(const vpHomogeneousMatrix &wMc)
{
  m_camera.setPosition(wMc);
  return {};
}

} // namespace siftvs::control
