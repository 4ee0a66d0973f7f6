#include <siftvs/sim/KatanaRobot.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "Numeric.h"

namespace siftvs::sim
{

// the arm at its reference keyframe
KatanaRobot::KatanaRobot(Model &model, const KatanaOptions &options) : m_arm(model, options)
{
  m_arm.reset();
  m_ikSeed = m_arm.q();
  setHandEyeError(options.cMcBelieved);
}


// one period through the physics; a joint at its limit stops the robot
control::RobotStatus KatanaRobot::applyTwist(const vpColVector &v_c, double period)
{
  const bool believed = m_handEyeError && v_c.size() == 6; // applyCameraTwist refuses other sizes
  if (believed) {
    // the believed frame moves with v_c; the camera with cVc' v_c (written in place: no allocation)
    for (unsigned int i = 0; i < 6; ++i) {
      double sum = 0.0;
      for (unsigned int j = 0; j < 6; ++j) {
        sum += m_cVcBelieved[i][j] * v_c[j];
      }
      m_trueTwist[i] = sum;
    }
  }
  m_arm.applyCameraTwist(believed ? m_trueTwist : v_c, period, m_result);
  for (int j = 0; j < KatanaArm::kJoints; ++j) {
    const auto js = static_cast<std::size_t>(j);
    if (m_result.positionClipped[js]) {
      m_arm.hold();
      // which joint, where it was, the limit it would have crossed and what was asked of it
      const double asked = m_result.askedVelocity[js];
      const vpColVector limits = asked < 0.0 ? m_arm.lowerLimits() : m_arm.upperLimits();
      char text[200];
      std::snprintf(text, sizeof(text),
                    "joint limit reached on J%d: at %.4f rad, %s limit %.4f rad, asked %.4f rad/s for %.3f s", j + 1,
                    m_result.startPosition[js], asked < 0.0 ? "lower" : "upper", limits[static_cast<unsigned int>(j)],
                    asked, m_result.duration);
      return {control::RobotStop::JointLimit, text};
    }
  }
  return {};
}


// the believed mount c' in the true camera frame
void KatanaRobot::setHandEyeError(const vpHomogeneousMatrix &cMcBelieved)
{
  m_cVcBelieved.buildFrom(cMcBelieved);
  double offIdentity = 0.0;
  for (unsigned int i = 0; i < 3; ++i) {
    for (unsigned int j = 0; j < 4; ++j) {
      offIdentity += std::abs(cMcBelieved[i][j] - (i == j ? 1.0 : 0.0));
    }
  }
  m_handEyeError = offIdentity > 0.0;
}


// inverse kinematics, then at rest there; refused beyond the reach tolerances
control::RobotStatus KatanaRobot::moveTo(const vpHomogeneousMatrix &wMc)
{
  m_arm.reset(m_ikSeed); // the same seed every time: the result does not depend on the last run
  const IkResult ik = m_arm.moveCameraTo(wMc);
  if (ik.translationError > kReachTranslation || ik.rotationError > kReachRotation) {
    return {control::RobotStop::Unreachable, "the Katana cannot reach this camera pose (residual " +
                                                 std::to_string(1e3 * ik.translationError) + " mm, " +
                                                 std::to_string(detail::degrees(ik.rotationError)) + " deg)"};
  }
  return {};
}

} // namespace siftvs::sim
