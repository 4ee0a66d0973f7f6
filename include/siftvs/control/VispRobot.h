/*!
  \file VispRobot.h
  \brief Any ViSP robot (vpRobot: Afma6, Viper, Franka, Kinova, pan-tilt units, ViSP's simulators)
  behind the Robot interface the servo loop drives.
*/
#ifndef SIFTVS_CONTROL_VISPROBOT_H
#define SIFTVS_CONTROL_VISPROBOT_H

#include <optional>
#include <vector>

#include <visp3/core/vpColVector.h>
#include <visp3/robot/vpRobot.h>

#include <siftvs/EnumNames.h>
#include <siftvs/control/Robot.h>

namespace siftvs::control
{

//! How a vpRobot writes the rotation of its REFERENCE_FRAME position (getPosition, setPosition).
enum class ReferenceRotation
{
  Rxyz,  //!< (rx, ry, rz) Euler angles, rad: ViSP's simulators, Viper 650/850, Afma 4/6
  ThetaU //!< θu, rad: e.g. vpRobotFranka
};

} // namespace siftvs::control

//! The names of ReferenceRotation, for options and logs.
template <>
struct siftvs::EnumNames<siftvs::control::ReferenceRotation>
{
  using E = siftvs::control::ReferenceRotation;             //!< the enum named
  static constexpr const char *what = "reference rotation"; //!< for error messages
  static constexpr std::array<EnumName<E>, 2> table = {{{E::Rxyz, "rxyz"}, {E::ThetaU, "thetau"}}}; //!< one name each
};

namespace siftvs::control
{

//! How VispRobot drives its vpRobot.
struct VispRobotOptions
{
  /*!
    The control period the robot imposes, s (its controller's cycle); 0: the loop's LoopOptions::period.
    Either way, a ViSP simulator (vpRobotSimulator) gets it as its sampling time.
  */
  double period = 0.0;
  /*!
    true: applyTwist() returns no sooner than one period after the previous applyTwist() returned (the
    first, one period after it sent its twist), so the loop runs at one twist per period of wall-clock
    time and each is held about that long (a real arm; vpSimulatorViper850, which runs in a thread).
    false: it returns at once (vpSimulatorCamera, which moves by exactly one period per command).
  */
  bool realTime = true;
  /*!
    Joint position limits, rad or m (vpRobot::ARTICULAR_FRAME), checked after every twist; both empty: the
    robot's own when it is a vpViper (getJointMin(), getJointMax()), else none, and only a
    vpRobotException::positionOutOfRangeError then reports a limit.
  */
  std::vector<double> jointMin;
  std::vector<double> jointMax; //!< see #jointMin
  /*!
    A joint that one more period at its last period's rate would bring within this of a limit (or that
    the robot froze there) counts as at the limit, rad or m (≥ 0); a joint moving away never does.
  */
  double jointLimitMargin = 1e-3;
  //! How the robot writes rotations in REFERENCE_FRAME positions.
  ReferenceRotation rotation = ReferenceRotation::Rxyz;
};

/*!
  \brief A ViSP robot driven by camera-frame twists: vpRobot::setVelocity(CAMERA_FRAME, v), the
  velocity-control state entered on the first twist.

  Frames: w is the robot's reference frame (vpRobot::REFERENCE_FRAME, its base), c the camera
  (vpRobot::CAMERA_FRAME: x right, y down, z forward), so the robot's eMc must be the hand-eye
  transform of the real camera. pose() is wMc from getPosition(REFERENCE_FRAME).

  Stops (applyTwist() then sends a zero twist and enters vpRobot::STATE_STOP):
  - RobotStop::JointLimit: after a twist, a joint that the next period would take to a limit of
    VispRobotOptions (or of the vpViper), so the arm stops short of it rather than past it; or a
    vpRobotException::positionOutOfRangeError. (vpSimulatorViper850 throws nothing at a limit in
    velocity control: it freezes the joint and prints a warning; this check is what sees it.)
  - RobotStop::Fault: any other vpException or std::exception from the robot, or a bad twist.

  The robot's own velocity saturation stays (vpRobot::setMaxTranslationVelocity; vpSimulatorViper850
  scales every twist above 0.2 m/s or 0.7 rad/s down, direction kept). The robot must outlive this
  object; VispRobot owns nothing.

  \code
  vpSimulatorViper850 viper(false);                 // no display of its own
  viper.setConstantSamplingTimeMode(true);          // one sampling time per command
  siftvs::control::VispRobot robot(viper);
  siftvs::control::ServoLoop loop(observer, *controller, robot, options);
  \endcode
*/
class VispRobot : public Robot
{
public:
  //! \p robot behind the interface. \throw siftvs::Exception InvalidArgument for bad options.
  explicit VispRobot(vpRobot &robot, const VispRobotOptions &options = {});

  /*!
    \brief Sends the twist through setVelocity(CAMERA_FRAME), then, when VispRobotOptions::realTime, waits
    until one period has passed since the previous call returned.
    \param v_c (v_x, v_y, v_z, ω_x, ω_y, ω_z) in the camera frame, m/s and rad/s (6).
    \param period s; ignored for the robot's own when VispRobotOptions::period is set.
  */
  RobotStatus applyTwist(const vpColVector &v_c, double period) override;
  //! wMc from getPosition(REFERENCE_FRAME), metres. \throw what the robot throws.
  vpHomogeneousMatrix pose() const override;
  /*!
    \brief Position control to wMc, checked by reading the pose back: RobotStop::Unreachable when the robot
    ends more than 0.1 mm or 0.01 deg from it, or throws positionOutOfRangeError. Through
    setPosition(REFERENCE_FRAME); a vpViper through its inverse kinematics, refused beyond the joint limits
    (ViSP's Viper simulator would wait forever there), then setPosition(ARTICULAR_FRAME); vpSimulatorViper850
    at once through initialiseCameraRelativeToObject() (its position control crawls); a vpSimulatorCamera
    through its own setPosition(wMc) (its setPosition(frame, q) does nothing).
  */
  RobotStatus moveTo(const vpHomogeneousMatrix &wMc) override;
  //! Zero twist, then vpRobot::STATE_STOP; never throws.
  void stop() override;
  //! VispRobotOptions::period when set, else none (the loop's).
  std::optional<double> imposedPeriod() const override;

  //! The robot driven.
  vpRobot &robot() const { return m_robot; }
  //! The joint limits checked, rad or m (empty when none).
  const std::vector<double> &jointMin() const { return m_jointMin; }
  //! See jointMin().
  const std::vector<double> &jointMax() const { return m_jointMax; }

private:
  //! RobotStop::JointLimit when a joint, moving as it did since m_qBefore, would reach a limit next period.
  RobotStatus checkJointLimits();
  //! Reads the joint positions into \p q (left empty when no limits are checked).
  void readJoints(vpColVector &q) const;

  vpRobot &m_robot;
  VispRobotOptions m_options;
  std::vector<double> m_jointMin; // (std::vector: ViSP 3.5 copies an empty vpColVector through memcpy(NULL))
  std::vector<double> m_jointMax;
  double m_lastCommandMs = -1.0;  // wall-clock time the previous applyTwist() returned (vpTime::measureTimeMs), ms
  vpColVector m_qBefore, m_q;     // joints before and after a twist (reused: no allocation per period)
  mutable vpColVector m_position; // pose()'s REFERENCE_FRAME position (reused)
};

} // namespace siftvs::control

#endif
