// The Katana behind the control::Robot interface: moveTo() reaches 4DOF poses and refuses others
// whatever ran before it, twists stop at a joint limit with the arm holding, and a hand-eye error
// moves the true camera with cVc' v instead of v.
#include <siftvs/Exception.h>
#include <siftvs/sim/KatanaRobot.h>
#include <siftvs/sim/Model.h>
#include <siftvs/sim/PoseDisplacement.h>

#include "ModelPaths.h"

#include <gtest/gtest.h>

#include <limits>

#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpVelocityTwistMatrix.h>

#include "../common/TwistVector.h"
#include "PoseCompare.h"

namespace
{

constexpr double kPeriod = 0.04;             // s
constexpr double kSameJoints = 1e-12;        // rad: two solves from the same seed agree to rounding
constexpr double kTrackingTolerance = 0.05;  // relative: the servos track a twist within 5 %
constexpr double kHandEyeDirectionGap = 0.1; // relative: a 10 deg mount error turns the translation by 17 %

using siftvs::sim::KatanaRobot;
using siftvs::sim::Model;
using siftvs::sim::test::maxDiff;

using siftvs::test::twist;

// The camera twist that took the camera from wMc0 to wMc1 in one period (camera frame of wMc0).
vpColVector achieved(const vpHomogeneousMatrix &wMc0, const vpHomogeneousMatrix &wMc1)
{
  return vpExponentialMap::inverse(wMc0.inverse() * wMc1, kPeriod);
}

// Relative distance between the translational parts of two twists.
double relativeGap(const vpColVector &a, const vpColVector &b)
{
  return (a.extract(0, 3) - b.extract(0, 3)).frobeniusNorm() / b.extract(0, 3).frobeniusNorm();
}

class KatanaRobotTest : public ::testing::Test
{
protected:
  KatanaRobotTest() : model(siftvs::sim::scenePath(siftvs::sim::SceneKind::Katana)), robot(model) {}
  Model model;
  KatanaRobot robot;
};

TEST_F(KatanaRobotTest, MoveToDoesNotDependOnWhereTheArmWas)
{
  // a pair found by search: solved from where the arm was after the second pose, the inverse
  // kinematics used to end 6.1 rad away in joint space, 436 mm off, and refuse the first pose
  const vpHomogeneousMatrix wMc_ref = robot.pose();
  const vpHomogeneousMatrix target = wMc_ref * siftvs::sim::displacementToPose({7.53, 29.78, 13.15, 0, 0, -106.79});
  const vpHomogeneousMatrix other = wMc_ref * siftvs::sim::displacementToPose({18.44, 19.52, 44.53, 0, 0, 112.04});
  ASSERT_TRUE(robot.moveTo(target).ok());
  EXPECT_LT(maxDiff(robot.pose(), target), 1e-5);
  const vpColVector q = robot.arm().q();
  ASSERT_TRUE(robot.moveTo(other).ok());
  for (int k = 0; k < 5; ++k) {
    ASSERT_TRUE(robot.applyTwist(twist(0.02, 0, 0, 0, 0, 0.3), kPeriod).ok());
  }
  ASSERT_TRUE(robot.moveTo(target).ok());
  const vpColVector again = robot.arm().q();
  for (unsigned int j = 0; j < q.size(); ++j) {
    EXPECT_NEAR(again[j], q[j], kSameJoints) << "joint " << j + 1;
  }
}

TEST_F(KatanaRobotTest, UnreachablePosesAreRefusedWithAReason)
{
  const vpHomogeneousMatrix wMc_ref = robot.pose();
  // a tilt about the arm's radial axis needs a sixth joint
  const siftvs::control::RobotStatus tilted =
      robot.moveTo(wMc_ref * siftvs::sim::displacementToPose({0, 0, 0, 0, 20, 0}));
  EXPECT_EQ(tilted.stop, siftvs::control::RobotStop::Unreachable);
  EXPECT_NE(tilted.message.find("cannot reach"), std::string::npos) << tilted.message;
  // far beyond the arm's reach
  const siftvs::control::RobotStatus far =
      robot.moveTo(wMc_ref * siftvs::sim::displacementToPose({0, 0, -2000, 0, 0, 0}));
  EXPECT_EQ(far.stop, siftvs::control::RobotStop::Unreachable);
}

TEST_F(KatanaRobotTest, AJointLimitStopsTheRobotAndItHolds)
{
  siftvs::control::RobotStatus status;
  int k = 0;
  for (; k < 400 && status.ok(); ++k) { // a roll keeps turning J5 (or J1) until its limit
    status = robot.applyTwist(twist(0, 0, 0, 0, 0, 1.0), kPeriod);
  }
  ASSERT_EQ(status.stop, siftvs::control::RobotStop::JointLimit) << "no limit after " << k << " periods";
  EXPECT_NE(status.message.find("joint limit reached on J"), std::string::npos) << status.message;
  // which limit, where the joint was, what the twist asked of it
  EXPECT_NE(status.message.find(" limit "), std::string::npos) << status.message;
  EXPECT_NE(status.message.find("rad/s"), std::string::npos) << status.message;
  EXPECT_NE(status.message.find(": at "), std::string::npos) << status.message;
  const vpHomogeneousMatrix held = robot.pose();
  robot.stop();
  for (int i = 0; i < 10; ++i) {
    robot.applyTwist(twist(0, 0, 0, 0, 0, 0), kPeriod);
  }
  EXPECT_LT(maxDiff(robot.pose(), held), 1e-4);
}

TEST_F(KatanaRobotTest, AHandEyeErrorMovesTheCameraWithTheBelievedMount)
{
  const vpColVector v = twist(0.03, -0.02, 0.02, 0, 0, 0.2); // 4DOF: what the Katana tracks
  const vpHomogeneousMatrix wMc_ref = robot.pose();

  vpHomogeneousMatrix wMc0 = robot.pose();
  ASSERT_TRUE(robot.applyTwist(v, kPeriod).ok());
  const vpColVector exact = achieved(wMc0, robot.pose());
  EXPECT_LT(relativeGap(exact, v), kTrackingTolerance);

  // the robot believes the camera sits 10 deg about z and 5 mm along x off: it moves that frame with v
  const vpHomogeneousMatrix cMcBelieved = siftvs::sim::displacementToPose({5, 0, 0, 0, 0, 10});
  robot.setHandEyeError(cMcBelieved);
  ASSERT_TRUE(robot.moveTo(wMc_ref).ok());
  wMc0 = robot.pose();
  ASSERT_TRUE(robot.applyTwist(v, kPeriod).ok());
  const vpColVector moved = achieved(wMc0, robot.pose());
  const vpColVector expected = vpVelocityTwistMatrix(cMcBelieved) * v;
  EXPECT_LT(relativeGap(moved, expected), kTrackingTolerance);
  EXPECT_GT(relativeGap(moved, v), kHandEyeDirectionGap);

  // identity: no error again
  robot.setHandEyeError(vpHomogeneousMatrix());
  ASSERT_TRUE(robot.moveTo(wMc_ref).ok());
  wMc0 = robot.pose();
  ASSERT_TRUE(robot.applyTwist(v, kPeriod).ok());
  EXPECT_LT(relativeGap(achieved(wMc0, robot.pose()), v), kTrackingTolerance);
}

TEST(KatanaRobot, AHandEyeErrorInTheOptionsIsTheSetters)
{
  const vpHomogeneousMatrix cMcBelieved = siftvs::sim::displacementToPose({5, 0, 0, 0, 0, 10});
  const vpColVector v = twist(0.03, -0.02, 0.02, 0, 0, 0.2);
  const auto movedBy = [&v](KatanaRobot &robot) {
    const vpHomogeneousMatrix wMc0 = robot.pose();
    EXPECT_TRUE(robot.applyTwist(v, kPeriod).ok());
    return achieved(wMc0, robot.pose());
  };
  Model byOptionsModel(siftvs::sim::scenePath(siftvs::sim::SceneKind::Katana));
  siftvs::sim::KatanaOptions options;
  options.cMcBelieved = cMcBelieved;
  KatanaRobot byOptions(byOptionsModel, options);
  Model bySetterModel(siftvs::sim::scenePath(siftvs::sim::SceneKind::Katana));
  KatanaRobot bySetter(bySetterModel);
  bySetter.setHandEyeError(cMcBelieved);
  const vpColVector a = movedBy(byOptions);
  const vpColVector b = movedBy(bySetter);
  for (unsigned int i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(a[i], b[i]) << i; // the same arithmetic from the same state
  }
  EXPECT_GT(relativeGap(a, v), kHandEyeDirectionGap);
}

TEST_F(KatanaRobotTest, BadTwistsThrow)
{
  EXPECT_THROW(robot.applyTwist(vpColVector(5), kPeriod), siftvs::Exception);
  robot.setHandEyeError(siftvs::sim::displacementToPose({1, 0, 0, 0, 0, 1}));
  EXPECT_THROW(robot.applyTwist(vpColVector(5), kPeriod), siftvs::Exception);
  vpColVector v(6);
  v[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(robot.applyTwist(v, kPeriod), siftvs::Exception);
}

} // namespace
