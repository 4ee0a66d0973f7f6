/*!
  \file Robot.h
  \brief The robot as the servo loop sees it: it takes camera twists, reports its camera pose and
  says why it stopped.
*/
#ifndef SIFTVS_CONTROL_ROBOT_H
#define SIFTVS_CONTROL_ROBOT_H

#include <optional>
#include <string>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <siftvs/EnumNames.h>

namespace siftvs::control
{

//! Why a robot refused or ended a motion.
enum class RobotStop
{
  None,           //!< the motion was carried out
  JointLimit,     //!< a joint reached its position limit
  Unreachable,    //!< the requested pose is out of reach (inverse kinematics residual too large)
  WorkspaceLimit, //!< the camera would leave the allowed workspace
  Fault           //!< any other failure of the robot or its simulation
};

} // namespace siftvs::control

//! The names of RobotStop in logs.
template <>
struct siftvs::EnumNames<siftvs::control::RobotStop>
{
  using E = siftvs::control::RobotStop;             //!< the enum named
  static constexpr const char *what = "robot stop"; //!< for error messages
  //! one name each
  static constexpr std::array<EnumName<E>, 5> table = {{{E::None, "none"},
                                                        {E::JointLimit, "joint limit"},
                                                        {E::Unreachable, "unreachable"},
                                                        {E::WorkspaceLimit, "workspace limit"},
                                                        {E::Fault, "fault"}}};
};

namespace siftvs::control
{

//! Name of a stop, for logs (EnumNames<RobotStop>: "joint limit", ...).
std::string toString(RobotStop stop);

//! Result of a robot command: ok(), or the reason and a message.
struct RobotStatus
{
  RobotStop stop = RobotStop::None; //!< RobotStop::None when the motion was carried out
  std::string message;              //!< what happened, for logs ("joint limit reached on J3")

  //! True when the motion was carried out.
  bool ok() const { return stop == RobotStop::None; }
};

/*!
  \brief A robot carrying the camera, driven by camera-frame twists.

  Frames (ViSP naming): w the robot's world (base) frame, c the camera frame (x right, y down, z
  forward). Implementations: SimulatorCameraRobot (ViSP's free-flying vpSimulatorCamera),
  siftvs::sim::KatanaRobot and siftvs::sim::FreeCameraRobot (MuJoCo), or a user's own robot.
*/
class Robot
{
public:
  virtual ~Robot() = default;

  /*!
    \brief Moves the camera with twist \p v_c for one control period.
    \param v_c (v_x, v_y, v_z, omega_x, omega_y, omega_z) in the current camera frame, m/s and rad/s (6).
    \param period control period, s (> 0).
    \return ok(), or why the robot stopped (it then holds still).
  */
  virtual RobotStatus applyTwist(const vpColVector &v_c, double period) = 0;

  //! Camera pose wMc as the robot reports it (forward kinematics of its joints), metres.
  virtual vpHomogeneousMatrix pose() const = 0;

  //! Puts the camera at wMc and holds it there; RobotStop::Unreachable when it cannot.
  virtual RobotStatus moveTo(const vpHomogeneousMatrix &wMc) = 0;

  //! Zero velocity: the robot holds its current pose.
  virtual void stop() = 0;

  /*!
    \brief The control period this robot imposes (its controller's cycle), s; none (the default): the
    loop's LoopOptions::period. ServoLoop passes it to every applyTwist() and times its records with it.
  */
  virtual std::optional<double> imposedPeriod() const { return std::nullopt; }
};

} // namespace siftvs::control

#endif
