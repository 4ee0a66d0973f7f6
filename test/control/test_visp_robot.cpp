// VispRobot: ViSP's robots behind the Robot interface. On vpSimulatorCamera: twists in the camera frame
// by exactly exp(v T), the robot's imposed period, the stop state, bad twists and options refused. On
// vpSimulatorViper850 (headless, constant sampling): its joint limits found, a twist into a limit stopped
// with RobotStop::JointLimit and the arm at rest, unreachable poses refused. A robot that throws:
// positionOutOfRangeError is a limit, anything else a fault.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpVelocityTwistMatrix.h>
#include <visp3/robot/vpRobotException.h>
#include <visp3/robot/vpSimulatorCamera.h>
#include <visp3/robot/vpSimulatorViper850.h>

#include "../common/TwistVector.h"
#include <siftvs/Exception.h>
#include <siftvs/control/VispRobot.h>

namespace siftvs::control
{
namespace
{

constexpr double kExact = 1e-12;  // the camera simulator is a closed form
constexpr double kPeriod = 0.04;  // s
constexpr double kPoseTol = 1e-9; // m, rad: a pose read back

// |a - b| over the 3x4 part
double poseDistance(const vpHomogeneousMatrix &a, const vpHomogeneousMatrix &b)
{
  double d = 0.0;
  for (unsigned int i = 0; i < 3; ++i) {
    for (unsigned int j = 0; j < 4; ++j) {
      d = std::max(d, std::abs(a[i][j] - b[i][j]));
    }
  }
  return d;
}

using siftvs::test::twist;

// a vpRobot whose every command throws what it is given
class ThrowingRobot : public vpRobot
{
public:
  explicit ThrowingRobot(bool outOfRange) : m_outOfRange(outOfRange) {}
  void get_eJe(vpMatrix &) override {}
  void get_fJe(vpMatrix &) override {}
  void getDisplacement(const vpRobot::vpControlFrameType, vpColVector &) override {}
  void getPosition(const vpRobot::vpControlFrameType, vpColVector &q) override { q.resize(6, true); }
  void init() override {}
  void setPosition(const vpRobot::vpControlFrameType, const vpColVector &) override { fail(); }
  void setVelocity(const vpRobot::vpControlFrameType, const vpColVector &) override { fail(); }

private:
  void fail() const
  {
    if (m_outOfRange) {
      throw vpRobotException(vpRobotException::positionOutOfRangeError, "joint 2 out of range");
    }
    throw std::runtime_error("bus error");
  }
  bool m_outOfRange;
};

TEST(VispRobot, DrivesTheCameraSimulatorByTheExponentialOfTheTwist)
{
  vpSimulatorCamera camera;
  const vpHomogeneousMatrix wMc0(0.1, -0.2, 0.3, 0.2, -0.1, 0.4);
  camera.setPosition(wMc0);
  VispRobotOptions options;
  options.realTime = false;
  VispRobot robot(camera, options);
  EXPECT_FALSE(robot.imposedPeriod().has_value());
  EXPECT_LT(poseDistance(robot.pose(), wMc0), kPoseTol); // REFERENCE_FRAME read as (t, Rxyz)

  const vpColVector v = twist(0.1, -0.05, 0.2, 0.3, -0.2, 0.5);
  ASSERT_TRUE(robot.applyTwist(v, kPeriod).ok());
  EXPECT_EQ(camera.getRobotState(), vpRobot::STATE_VELOCITY_CONTROL);
  EXPECT_LT(poseDistance(robot.pose(), wMc0 * vpExponentialMap::direct(v, kPeriod)), kExact);
  robot.stop();
  EXPECT_EQ(camera.getRobotState(), vpRobot::STATE_STOP);
}

TEST(VispRobot, ItsImposedPeriodOverridesTheLoops)
{
  vpSimulatorCamera camera;
  VispRobotOptions options;
  options.realTime = false;
  options.period = 0.1;
  VispRobot robot(camera, options);
  ASSERT_TRUE(robot.imposedPeriod().has_value());
  EXPECT_EQ(*robot.imposedPeriod(), 0.1);
  const vpColVector v = twist(0.0, 0.0, 0.1, 0.0, 0.0, 0.2);
  ASSERT_TRUE(robot.applyTwist(v, kPeriod).ok());
  EXPECT_LT(poseDistance(robot.pose(), vpExponentialMap::direct(v, 0.1)), kExact);
}

TEST(VispRobot, RealTimeHoldsEachTwistOnePeriod)
{
  vpSimulatorCamera camera;
  VispRobot robot(camera); // realTime by default
  const vpColVector v(6, 0.0);
  const double t0 = vpTime::measureTimeMs();
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(robot.applyTwist(v, kPeriod).ok());
  }
  EXPECT_GE(vpTime::measureTimeMs() - t0, 3 * 1e3 * kPeriod - 1.0); // ms, at least three periods
}

TEST(VispRobot, MovesTheCameraSimulatorToAPose)
{
  vpSimulatorCamera camera;
  VispRobot robot(camera);
  const vpHomogeneousMatrix target(1.0, 2.0, -3.0, 2.5, 0.0, -1.0);
  ASSERT_TRUE(robot.moveTo(target).ok());
  EXPECT_LT(poseDistance(robot.pose(), target), kPoseTol);
}

TEST(VispRobot, RefusesABadTwistAndStops)
{
  vpSimulatorCamera camera;
  const vpHomogeneousMatrix wMc0(0.0, 0.0, 0.5, 0.0, 0.0, 0.0);
  camera.setPosition(wMc0);
  VispRobotOptions options;
  options.realTime = false;
  VispRobot robot(camera, options);
  vpColVector v = twist(0.1, 0.0, 0.0, 0.0, 0.0, 0.0);
  v[4] = std::nan("");
  const RobotStatus status = robot.applyTwist(v, kPeriod);
  EXPECT_EQ(status.stop, RobotStop::Fault);
  EXPECT_NE(status.message.find("NaN"), std::string::npos);
  EXPECT_EQ(robot.applyTwist(vpColVector(5, 0.0), kPeriod).stop, RobotStop::Fault);
  EXPECT_EQ(robot.applyTwist(vpColVector(6, 0.0), 0.0).stop, RobotStop::Fault);
  EXPECT_EQ(camera.getRobotState(), vpRobot::STATE_STOP);
  EXPECT_LT(poseDistance(robot.pose(), wMc0), kExact); // nothing moved
}

TEST(VispRobot, RejectsBadOptions)
{
  vpSimulatorCamera camera;
  const auto rejects = [&camera](const VispRobotOptions &options) {
    try {
      VispRobot robot(camera, options);
    }
    catch (const Exception &e) {
      return e.code() == Exception::Code::InvalidArgument;
    }
    return false;
  };
  VispRobotOptions o;
  o.period = -0.04;
  EXPECT_TRUE(rejects(o));
  o = {};
  o.period = std::nan("");
  EXPECT_TRUE(rejects(o));
  o = {};
  o.jointLimitMargin = -1e-3;
  EXPECT_TRUE(rejects(o));
  o = {};
  o.jointMin = std::vector<double>(6, -1.0);
  EXPECT_TRUE(rejects(o)); // no jointMax
  o.jointMax = std::vector<double>(6, 1.0);
  o.jointMax[3] = -1.0;
  EXPECT_TRUE(rejects(o)); // min >= max
  o.jointMax[3] = 1.0;
  EXPECT_FALSE(rejects(o));
}

TEST(VispRobot, ARobotExceptionIsALimitOrAFaultAndStops)
{
  ThrowingRobot outOfRange(true), broken(false);
  VispRobotOptions options;
  options.realTime = false;
  VispRobot limited(outOfRange, options), faulty(broken, options);
  const vpColVector v = twist(0.0, 0.0, 0.1, 0.0, 0.0, 0.0);
  const RobotStatus limit = limited.applyTwist(v, kPeriod);
  EXPECT_EQ(limit.stop, RobotStop::JointLimit);
  EXPECT_NE(limit.message.find("joint 2 out of range"), std::string::npos);
  EXPECT_EQ(outOfRange.getRobotState(), vpRobot::STATE_STOP);
  const RobotStatus fault = faulty.applyTwist(v, kPeriod);
  EXPECT_EQ(fault.stop, RobotStop::Fault);
  EXPECT_NE(fault.message.find("bus error"), std::string::npos);
  EXPECT_EQ(limited.moveTo(vpHomogeneousMatrix()).stop, RobotStop::Unreachable);
  EXPECT_EQ(faulty.moveTo(vpHomogeneousMatrix()).stop, RobotStop::Fault);
}

// the camera twist that turns joint `joint` alone at `rate` rad/s from the arm's current joints
vpColVector twistTurningJoint(vpSimulatorViper850 &viper, unsigned int joint, double rate)
{
  vpColVector q;
  viper.getPosition(vpRobot::ARTICULAR_FRAME, q);
  vpMatrix eJe;
  viper.vpViper::get_eJe(q, eJe); // hidden by the simulator's get_eJe(eJe)
  vpHomogeneousMatrix eMc;
  viper.get_eMc(eMc);
  vpColVector qdot(6, 0.0);
  qdot[joint] = rate;
  return vpVelocityTwistMatrix(eMc.inverse()) * (eJe * qdot); // c_v = cVe eJe qdot
}

TEST(VispRobot, StopsTheViperAtAJointLimit)
{
  vpSimulatorViper850 viper(false);
  viper.setVerbose(false);
  viper.setConstantSamplingTimeMode(true);
  VispRobot robot(viper);
  ASSERT_EQ(robot.jointMin().size(), 6u); // the Viper's own limits
  EXPECT_NEAR(robot.jointMax()[0], vpMath::rad(50), 1e-6);

  // joint 1 (the base) a few degrees below its upper limit, then turned towards it
  vpColVector q;
  viper.getPosition(vpRobot::ARTICULAR_FRAME, q);
  q[0] = robot.jointMax()[0] - vpMath::rad(2);
  ASSERT_TRUE(robot.moveTo(viper.get_fMc(q)).ok());
  RobotStatus status;
  int k = 0;
  for (; k < 100 && status.ok(); ++k) {
    status = robot.applyTwist(twistTurningJoint(viper, 0, 0.3), kPeriod); // 0.3 rad/s: 2 deg in ~3 periods
  }
  EXPECT_EQ(status.stop, RobotStop::JointLimit) << status.message;
  EXPECT_LE(k, 10);
  EXPECT_NE(status.message.find("joint 1"), std::string::npos) << status.message;
  EXPECT_EQ(viper.getRobotState(), vpRobot::STATE_STOP);
  const vpColVector rest = viper.getVelocity(vpRobot::ARTICULAR_FRAME);
  EXPECT_EQ(rest.frobeniusNorm(), 0.0);
  viper.getPosition(vpRobot::ARTICULAR_FRAME, q);
  EXPECT_LE(q[0], robot.jointMax()[0]);                     // stopped short of the limit,
  EXPECT_GE(q[0], robot.jointMax()[0] - 2 * 0.3 * kPeriod); // by less than two periods' motion
}

TEST(VispRobot, LeavingALimitIsNotStopped)
{
  vpSimulatorViper850 viper(false);
  viper.setVerbose(false);
  viper.setConstantSamplingTimeMode(true);
  VispRobot robot(viper);
  vpColVector q;
  viper.getPosition(vpRobot::ARTICULAR_FRAME, q);
  q[0] = robot.jointMax()[0] - 1e-4; // within the margin
  ASSERT_TRUE(robot.moveTo(viper.get_fMc(q)).ok());
  for (int k = 0; k < 3; ++k) {
    const RobotStatus status = robot.applyTwist(twistTurningJoint(viper, 0, -0.2), kPeriod);
    ASSERT_TRUE(status.ok()) << status.message;
  }
  viper.getPosition(vpRobot::ARTICULAR_FRAME, q);
  EXPECT_LT(q[0], robot.jointMax()[0] - 0.01); // it moved away
}

TEST(VispRobot, RefusesAViperPoseBeyondItsJointLimits)
{
  vpSimulatorViper850 viper(false);
  viper.setVerbose(false);
  VispRobotOptions options;
  vpColVector q;
  viper.getPosition(vpRobot::ARTICULAR_FRAME, q);
  options.jointMin = viper.getJointMin().toStdVector();
  options.jointMax = viper.getJointMax().toStdVector();
  options.jointMax[0] = q[0] + vpMath::rad(5); // joint 1 narrowed to 5 deg above where it is
  VispRobot robot(viper, options);
  vpColVector beyond = q;
  beyond[0] += vpMath::rad(10);
  const vpHomogeneousMatrix start = robot.pose();
  const RobotStatus status = robot.moveTo(viper.get_fMc(beyond));
  EXPECT_EQ(status.stop, RobotStop::Unreachable);
  EXPECT_NE(status.message.find("joint 1"), std::string::npos) << status.message;
  EXPECT_LT(poseDistance(robot.pose(), start), kPoseTol); // it did not move
  vpColVector within = q;
  within[0] += vpMath::rad(3);
  EXPECT_TRUE(robot.moveTo(viper.get_fMc(within)).ok());
}

} // namespace
} // namespace siftvs::control
