#include <siftvs/control/VispRobot.h>

#include <cmath>
#include <exception>
#include <sstream>
#include <string>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/core/vpTime.h>
#include <visp3/robot/vpRobotException.h>
#include <visp3/robot/vpRobotSimulator.h>
#include <visp3/robot/vpSimulatorCamera.h>
#include <visp3/robot/vpSimulatorViper850.h>
#include <visp3/robot/vpViper.h>

#include <siftvs/Exception.h>

#include "Numeric.h"

namespace siftvs::control
{
namespace
{

// moveTo() counts a pose this close as reached
constexpr double kReachedTranslation = 1e-4;           // m
constexpr double kReachedRotation = 0.01 * M_PI / 180; // rad

// the REFERENCE_FRAME position vector of wMc: (t, rotation) in the robot's convention
vpColVector positionOf(const vpHomogeneousMatrix &wMc, ReferenceRotation rotation)
{
  vpColVector p(6);
  const vpTranslationVector t = wMc.getTranslationVector();
  const vpRotationMatrix R = wMc.getRotationMatrix();
  const vpColVector r =
      rotation == ReferenceRotation::Rxyz ? vpColVector(vpRxyzVector(R)) : vpColVector(vpThetaUVector(R));
  for (unsigned int i = 0; i < 3; ++i) {
    p[i] = t[i];
    p[i + 3] = r[i];
  }
  return p;
}


// the stop a robot's exception means: a position out of range is a limit, anything else a fault
RobotStatus statusOf(const std::exception &e)
{
  const auto *robotError = dynamic_cast<const vpRobotException *>(&e);
  if (robotError != nullptr && robotError->getCode() == vpRobotException::positionOutOfRangeError) {
    return {RobotStop::JointLimit, std::string("VispRobot: ") + e.what()};
  }
  return {RobotStop::Fault, std::string("VispRobot: ") + e.what()};
}

} // namespace


// the options checked; the joint limits given, or the vpViper's own
VispRobot::VispRobot(vpRobot &robot, const VispRobotOptions &options) : m_robot(robot), m_options(options)
{
  if (!(options.period == 0.0 || detail::isPositiveFinite(options.period))) {
    throw Exception(Exception::Code::InvalidArgument, "VispRobot: the period must be 0 (the loop's) or > 0 s");
  }
  if (!(options.jointLimitMargin >= 0.0) || !std::isfinite(options.jointLimitMargin)) {
    throw Exception(Exception::Code::InvalidArgument, "VispRobot: the joint limit margin must be finite and >= 0");
  }
  if (options.jointMin.size() != options.jointMax.size()) {
    throw Exception(Exception::Code::InvalidArgument, "VispRobot: jointMin and jointMax must have the same size");
  }
  m_jointMin = options.jointMin;
  m_jointMax = options.jointMax;
  if (m_jointMin.empty()) {
    if (const auto *viper = dynamic_cast<const vpViper *>(&robot)) {
      m_jointMin = viper->getJointMin().toStdVector();
      m_jointMax = viper->getJointMax().toStdVector();
    }
  }
  for (std::size_t i = 0; i < m_jointMin.size(); ++i) {
    if (!(m_jointMin[i] < m_jointMax[i]) || !std::isfinite(m_jointMin[i]) || !std::isfinite(m_jointMax[i])) {
      throw Exception(Exception::Code::InvalidArgument,
                      "VispRobot: joint " + std::to_string(i + 1) + " needs finite limits with min < max");
    }
  }
}


// the joints, read only when limits are checked
void VispRobot::readJoints(vpColVector &q) const
{
  if (!m_jointMin.empty()) {
    m_robot.getPosition(vpRobot::ARTICULAR_FRAME, q);
  }
}


// a joint that one more period at its last rate would take to a limit, or that the robot froze at one
RobotStatus VispRobot::checkJointLimits()
{
  readJoints(m_q);
  const vpColVector &q = m_q, &before = m_qBefore;
  if (q.size() != m_jointMin.size() || before.size() != q.size()) {
    return q.size() == m_jointMin.size()
               ? RobotStatus{}
               : RobotStatus{RobotStop::Fault, "VispRobot: the robot reports " + std::to_string(q.size()) +
                                                   " joints, the limits " + std::to_string(m_jointMin.size())};
  }
  const double margin = m_options.jointLimitMargin;
  for (unsigned int i = 0; i < q.size(); ++i) {
    const double step = q[i] - before[i]; // this period's motion: the next one's prediction
    const bool atMin = step <= 0.0 && q[i] + step <= m_jointMin[i] + margin;
    const bool atMax = step >= 0.0 && q[i] + step >= m_jointMax[i] - margin;
    if (atMin || atMax) {
      std::ostringstream message;
      message << "VispRobot: joint " << i + 1 << " at " << (atMin ? "its lower" : "its upper") << " limit (q = " << q[i]
              << ", limit " << (atMin ? m_jointMin[i] : m_jointMax[i]) << ", rad or m)";
      return {RobotStop::JointLimit, message.str()};
    }
  }
  return {};
}


// velocity control in the camera frame, held one period; a limit or an error stops the robot
RobotStatus VispRobot::applyTwist(const vpColVector &v_c, double period)
{
  const double T = m_options.period > 0.0 ? m_options.period : period;
  if (v_c.size() != 6 || !detail::isPositiveFinite(T)) {
    stop();
    return {RobotStop::Fault, "VispRobot: needs a 6-vector twist and a positive period"};
  }
  for (unsigned int i = 0; i < 6; ++i) {
    if (!std::isfinite(v_c[i])) {
      stop();
      return {RobotStop::Fault, "VispRobot: the twist has a NaN or infinite component"};
    }
  }
  RobotStatus status;
  try {
    readJoints(m_qBefore);
    if (auto *simulator = dynamic_cast<vpRobotSimulator *>(&m_robot)) {
      simulator->setSamplingTime(T);
    }
    if (m_robot.getRobotState() != vpRobot::STATE_VELOCITY_CONTROL) {
      m_robot.setRobotState(vpRobot::STATE_VELOCITY_CONTROL);
    }
    m_robot.setVelocity(vpRobot::CAMERA_FRAME, v_c);
    if (m_options.realTime) {
      // hold the twist one period after the previous one was sent (the first: one period from now)
      const double start = m_lastCommandMs >= 0.0 ? m_lastCommandMs : vpTime::measureTimeMs();
      vpTime::wait(start, 1e3 * T);
    }
    m_lastCommandMs = vpTime::measureTimeMs();
    status = checkJointLimits();
  }
  catch (const std::exception &e) {
    status = statusOf(e);
  }
  if (!status.ok()) {
    stop();
  }
  return status;
}


// wMc as the robot reports it
vpHomogeneousMatrix VispRobot::pose() const
{
  vpColVector &p = m_position;
  m_robot.getPosition(vpRobot::REFERENCE_FRAME, p);
  if (p.size() != 6) {
    throw Exception(Exception::Code::InvalidValue, "VispRobot: the robot's REFERENCE_FRAME position is not a 6-vector");
  }
  const vpTranslationVector t(p[0], p[1], p[2]);
  if (m_options.rotation == ReferenceRotation::Rxyz) {
    return vpHomogeneousMatrix(t, vpRotationMatrix(vpRxyzVector(p[3], p[4], p[5])));
  }
  return vpHomogeneousMatrix(t, vpThetaUVector(p[3], p[4], p[5]));
}


// position control, then the pose read back; a Viper's inverse kinematics checked first
RobotStatus VispRobot::moveTo(const vpHomogeneousMatrix &wMc)
{
  try {
    m_lastCommandMs = -1.0;
    if (auto *camera = dynamic_cast<vpSimulatorCamera *>(&m_robot)) {
      camera->setPosition(wMc); // its setPosition(frame, q) does nothing
    }
    else if (auto *viper = dynamic_cast<vpViper *>(&m_robot)) {
      // ViSP's Viper simulator waits forever for joints beyond their limits: refuse such a pose here
      vpColVector q;
      m_robot.getPosition(vpRobot::ARTICULAR_FRAME, q);
      if (viper->getInverseKinematics(wMc, q) == 0) {
        return {RobotStop::Unreachable, "VispRobot: no inverse kinematics solution for the pose asked"};
      }
      for (unsigned int i = 0; i < q.size() && i < m_jointMin.size(); ++i) {
        if (q[i] < m_jointMin[i] || q[i] > m_jointMax[i]) {
          return {RobotStop::Unreachable,
                  "VispRobot: the pose asked needs joint " + std::to_string(i + 1) + " beyond its limits"};
        }
      }
      if (auto *simulator = dynamic_cast<vpSimulatorViper850 *>(&m_robot)) {
        // its position control races with its own thread and crawls; it can place the camera at once
        m_robot.setRobotState(vpRobot::STATE_STOP);
        const vpHomogeneousMatrix fMo = simulator->get_fMo();
        simulator->set_fMo(wMc);
        simulator->initialiseCameraRelativeToObject(vpHomogeneousMatrix());
        simulator->set_fMo(fMo);
      }
      else {
        m_robot.setRobotState(vpRobot::STATE_POSITION_CONTROL);
        m_robot.setPosition(vpRobot::ARTICULAR_FRAME, q);
      }
    }
    else {
      m_robot.setRobotState(vpRobot::STATE_POSITION_CONTROL);
      m_robot.setPosition(vpRobot::REFERENCE_FRAME, positionOf(wMc, m_options.rotation));
    }
    const vpHomogeneousMatrix error = wMc.inverse() * pose();
    const double dt = error.getTranslationVector().frobeniusNorm();
    const double dr = vpThetaUVector(error.getRotationMatrix()).getTheta();
    if (dt > kReachedTranslation || dr > kReachedRotation) {
      std::ostringstream message;
      message << "VispRobot: the robot ended " << 1e3 * dt << " mm and " << vpMath::deg(dr)
              << " deg from the pose asked";
      return {RobotStop::Unreachable, message.str()};
    }
    return {};
  }
  catch (const std::exception &e) {
    RobotStatus status = statusOf(e);
    if (status.stop == RobotStop::JointLimit) {
      status.stop = RobotStop::Unreachable;
    }
    return status;
  }
}


// zero velocity, then the stop state, each tried whatever the other did
void VispRobot::stop()
{
  try {
    if (m_robot.getRobotState() == vpRobot::STATE_VELOCITY_CONTROL) {
      m_robot.setVelocity(vpRobot::CAMERA_FRAME, vpColVector(6, 0.0));
    }
  }
  catch (...) {
    // the robot refused even a zero twist; the stop state below is what is left
  }
  try {
    m_robot.setRobotState(vpRobot::STATE_STOP);
  }
  catch (...) {
    // nothing more a stop can do; the robot reported its own error
  }
  m_lastCommandMs = -1.0;
}


// the robot's period when it imposes one
std::optional<double> VispRobot::imposedPeriod() const
{
  if (m_options.period > 0.0) {
    return m_options.period;
  }
  return std::nullopt;
}

} // namespace siftvs::control
