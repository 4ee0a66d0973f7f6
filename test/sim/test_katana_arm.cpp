// The Katana eye-in-hand camera: Jacobian, 4DOF twist tracking through the servos, joint limits.
#include <siftvs/Exception.h>
#include <siftvs/sim/KatanaArm.h>
#include <siftvs/sim/Model.h>
#include <siftvs/sim/PoseDisplacement.h>
#include <siftvs/sim/Scene.h>

#include "CameraModel.h"
#include "ModelPaths.h"

#include <gtest/gtest.h>

#include "PoseCompare.h"
#include <visp3/core/vpExponentialMap.h>

#include "../common/TwistVector.h"
#include <cmath>
#include <iostream>
#include <vector>

namespace
{

constexpr double kJacobianFdStep = 1e-6;     // rad
constexpr double kJacobianTolerance = 1e-6;  // central differences are O(h^2) accurate
constexpr double kControlPeriod = 0.04;      // s
constexpr double kTrackingTolerance = 0.05;  // commanded axes: within 5 %
constexpr double kCrossTalkTolerance = 0.01; // other axes: below 1 % of the commanded speed
constexpr double kSceneDepth = 0.25;         // m: converts rad/s to m/s at the target for cross-talk
constexpr int kTrackingPeriods = 10;
constexpr double kHoldDrift = 1e-5;   // m the camera may drift while holding for 1 s
constexpr double kIkTolerance = 1e-6; // m and rad

using siftvs::sim::KatanaArm;
using siftvs::sim::Model;

using siftvs::test::twist;

using siftvs::sim::test::maxDiff;

// Fixture: the Katana scene at its reference keyframe.
class KatanaArmTest : public ::testing::Test
{
protected:
  // Loads the scene and resets the arm to the reference keyframe.
  KatanaArmTest() : model(siftvs::sim::scenePath(siftvs::sim::SceneKind::Katana)), arm(model)
  {
    arm.reset("reference");
  }
  Model model;
  KatanaArm arm;
};

TEST_F(KatanaArmTest, ReferencePoseLooksStraightDownFrom25cm)
{
  const vpHomogeneousMatrix cMo = arm.wMc().inverse() * siftvs::sim::targetGeometry(model).wMo;
  EXPECT_LT(maxDiff(cMo, vpHomogeneousMatrix(0, 0, kSceneDepth, 0, 0, 0)), 1e-6);
  EXPECT_LT(maxDiff(arm.wMc(), siftvs::sim::referenceCameraPose(model, arm.cameraId())), 1e-12);
}

TEST_F(KatanaArmTest, ForwardKinematicsMatchesTheLiveState)
{
  EXPECT_LT(maxDiff(arm.forwardKinematics(arm.q()), arm.wMc()), 1e-12);
  vpColVector q = arm.q();
  q[0] += 0.3;
  q[4] -= 0.5;
  const vpHomogeneousMatrix expected = arm.forwardKinematics(q);
  arm.reset(q);
  EXPECT_LT(maxDiff(arm.wMc(), expected), 1e-12);
  for (unsigned int j = 0; j < 5; ++j) {
    EXPECT_DOUBLE_EQ(arm.q()[j], q[j]);
  }
}

TEST_F(KatanaArmTest, CameraJacobianMatchesFiniteDifferences)
{
  for (const vpColVector &q0 : {arm.q(), twist(0.4, 0.8, -1.0, 0.6, 1.1, 0.0).extract(0, 5)}) {
    const vpMatrix J = arm.cameraJacobian(q0);
    ASSERT_EQ(J.getRows(), 6u);
    ASSERT_EQ(J.getCols(), 5u);
    const vpHomogeneousMatrix wMc0 = arm.forwardKinematics(q0);
    double worst = 0.0;
    for (unsigned int j = 0; j < 5; ++j) {
      vpColVector qp = q0, qm = q0;
      qp[j] += kJacobianFdStep;
      qm[j] -= kJacobianFdStep;
      // Body twists of the displaced poses relative to wMc0, in the camera frame.
      const vpColVector dp = vpExponentialMap::inverse(wMc0.inverse() * arm.forwardKinematics(qp));
      const vpColVector dm = vpExponentialMap::inverse(wMc0.inverse() * arm.forwardKinematics(qm));
      for (unsigned int r = 0; r < 6; ++r) {
        worst = std::max(worst, std::fabs((dp[r] - dm[r]) / (2 * kJacobianFdStep) - J[r][j]));
      }
    }
    EXPECT_LT(worst, kJacobianTolerance);
    std::cout << "[ jacobian ] max |J - J_fd| = " << worst << '\n';
  }
  // The live-state Jacobian is the same as the one at the live q.
  const vpMatrix Jlive = arm.cameraJacobian();
  const vpMatrix Jq = arm.cameraJacobian(arm.q());
  for (unsigned int r = 0; r < 6; ++r) {
    for (unsigned int c = 0; c < 5; ++c) {
      EXPECT_NEAR(Jlive[r][c], Jq[r][c], 1e-12);
    }
  }
}

// One 4DOF tracking case: commanded twist, and the relative errors seen over the periods.
struct TrackingCase
{
  const char *name;
  vpColVector v;
};

TEST_F(KatanaArmTest, FourDofTwistsAreTrackedLookingDown)
{
  const std::vector<TrackingCase> cases = {
      {"vx", twist(0.02, 0, 0, 0, 0, 0)},      {"vy", twist(0, 0.02, 0, 0, 0, 0)},
      {"vz+", twist(0, 0, 0.02, 0, 0, 0)},     {"vz-", twist(0, 0, -0.02, 0, 0, 0)},
      {"wz", twist(0, 0, 0, 0, 0, 0.2)},       {"mixed", twist(0.01, -0.015, 0.01, 0, 0, 0.15)},
      {"fast vx", twist(0.08, 0, 0, 0, 0, 0)}, {"fast wz", twist(0, 0, 0, 0, 0, 0.6)}};
  for (const TrackingCase &c : cases) {
    arm.reset("reference");
    const double linear = std::sqrt(c.v[0] * c.v[0] + c.v[1] * c.v[1] + c.v[2] * c.v[2]);
    const double angular = std::fabs(c.v[5]);
    // Cross-talk budget in each unit: 1 % of the commanded speed, angular converted at the target depth.
    const double speedLinear = linear + angular * kSceneDepth;
    const double speedAngular = angular + linear / kSceneDepth;
    double worstTracking = 0.0, worstCross = 0.0;
    for (int k = 0; k < kTrackingPeriods; ++k) {
      const siftvs::sim::TwistResult r = arm.applyCameraTwist(c.v, kControlPeriod);
      ASSERT_FALSE(r.limited()) << c.name;
      ASSERT_NEAR(r.duration, kControlPeriod, 1e-12);
      for (unsigned int i = 0; i < 6; ++i) {
        const bool commanded = std::fabs(c.v[i]) > 0.0;
        const double budget = i < 3 ? speedLinear : speedAngular;
        if (commanded) {
          const double rel = std::fabs(r.achieved[i] - c.v[i]) / std::fabs(c.v[i]);
          worstTracking = std::max(worstTracking, rel);
          EXPECT_LT(rel, kTrackingTolerance) << c.name << " period " << k << " axis " << i;
        }
        else {
          const double rel = std::fabs(r.achieved[i]) / budget;
          worstCross = std::max(worstCross, rel);
          EXPECT_LT(rel, kCrossTalkTolerance) << c.name << " period " << k << " axis " << i;
        }
      }
    }
    std::cout << "[ tracking ] " << c.name << ": worst commanded-axis error " << 100 * worstTracking
              << " %, worst other-axis " << 100 * worstCross << " % of the commanded speed\n";
  }
}

TEST_F(KatanaArmTest, JointLimitsAreNeverExceeded)
{
  const vpColVector lo = arm.lowerLimits(), hi = arm.upperLimits();
  // Each twist drives some joint into its range limit within a few seconds.
  for (const vpColVector &v : {twist(0, 0, 0, 0, 0, 1.0), twist(0, 0, 0, 0, 0, -1.0), twist(0, 0, -0.08, 0, 0, 0),
                               twist(0.08, 0, 0, 0, 0, 0), twist(0, 0.1, 0.05, 0, 0, 0)}) {
    arm.reset("reference");
    bool clipped = false;
    for (int k = 0; k < 150; ++k) {
      const siftvs::sim::TwistResult r = arm.applyCameraTwist(v, kControlPeriod);
      clipped = clipped || r.limited();
      const vpColVector q = arm.q();
      for (unsigned int j = 0; j < 5; ++j) {
        ASSERT_GE(q[j], lo[j]) << "joint " << j + 1 << " period " << k;
        ASSERT_LE(q[j], hi[j]) << "joint " << j + 1 << " period " << k;
      }
    }
    EXPECT_TRUE(clipped) << "no limit reached for twist " << v.t();
  }
}

TEST_F(KatanaArmTest, JointSpeedLimitsScaleTheMotion)
{
  const siftvs::sim::TwistResult r = arm.applyCameraTwist(twist(2.0, 0, 0, 0, 0, 0), kControlPeriod);
  EXPECT_LT(r.velocityScale, 1.0);
  EXPECT_TRUE(r.limited());
  const vpColVector vmax = arm.velocityLimits();
  for (unsigned int j = 0; j < 5; ++j) {
    EXPECT_LE(std::fabs(r.jointVelocity[j]), vmax[j] + 1e-12);
  }
  EXPECT_NEAR(vmax[1], 1.190799, 1e-9);
}

TEST_F(KatanaArmTest, HoldsStillAgainstGravity)
{
  const vpHomogeneousMatrix wMc0 = arm.wMc();
  for (int k = 0; k < 25; ++k) {
    arm.applyCameraTwist(vpColVector(6), kControlPeriod);
  }
  EXPECT_LT((arm.wMc().getTranslationVector() - wMc0.getTranslationVector()).frobeniusNorm(), kHoldDrift);
  EXPECT_EQ(model.simulationWarnings(), 0);
}

TEST_F(KatanaArmTest, InverseKinematicsReachesFourDofDisplacements)
{
  const vpHomogeneousMatrix wMc_ref = arm.wMc();
  const vpHomogeneousMatrix target = wMc_ref * siftvs::sim::displacementToPose({25, -30, 40, 0, 0, 30});
  const siftvs::sim::IkResult ik = arm.moveCameraTo(target);
  EXPECT_LT(ik.translationError, kIkTolerance);
  EXPECT_LT(ik.rotationError, kIkTolerance);
  EXPECT_LT(maxDiff(arm.wMc(), target), 1e-5);
  // A tilt about the radial axis needs a 6th joint: a residual is reported.
  const siftvs::sim::IkResult tilted = arm.moveCameraTo(wMc_ref * siftvs::sim::displacementToPose({0, 0, 0, 0, 15, 0}));
  EXPECT_GT(tilted.rotationError + tilted.translationError, 1e-3);
}

TEST_F(KatanaArmTest, RejectsBadInput)
{
  EXPECT_THROW(arm.applyCameraTwist(vpColVector(5), kControlPeriod), siftvs::Exception);
  EXPECT_THROW(arm.applyCameraTwist(vpColVector(6), 0.0), siftvs::Exception);
  vpColVector q = arm.q();
  q[1] = 3.0; // beyond J2's upper limit
  EXPECT_THROW(arm.reset(q), siftvs::Exception);
  EXPECT_THROW(arm.reset("no_such_key"), siftvs::Exception);
  Model free(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera));
  EXPECT_THROW(KatanaArm{free}, siftvs::Exception);
}

} // namespace
