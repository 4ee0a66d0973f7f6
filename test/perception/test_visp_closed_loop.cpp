// The loop on ViSP's own simulators, as a ViSP user runs it: vpSimulatorViper850 (headless, constant
// sampling time) and vpSimulatorCamera through VispRobot, images of a textured plane from vpImageSimulator through
// GrabberObserver, the library's SiftMatcher, makeController and ServoLoop with their defaults. From a
// start 40-60 mm and 5-10 deg off the goal it converges within the paper's 0.5 mm / 0.5 deg (the
// simulator's pose scores; the loop never sees it); with joint 1's upper limit narrowed across the way
// to the goal it stops there with RobotStop::JointLimit, the arm at rest.
#include <gtest/gtest.h>
#include <visp3/robot/vpSimulatorCamera.h>
#include <visp3/robot/vpSimulatorViper850.h>

#include <siftvs/control/ControllerFactory.h>
#include <siftvs/control/RunScore.h>
#include <siftvs/control/ServoLoop.h>
#include <siftvs/control/VispRobot.h>
#include <siftvs/perception/GrabberObserver.h>

#include "ViSPPoster.h"

namespace siftvs::perception
{
namespace
{

using namespace test;

constexpr double kConvergedTranslation = 0.5e-3; // m, the paper's claim
constexpr double kConvergedRotation = 0.5;       // deg
constexpr int kMaxIterations = 300;

// the reference taken at wMgoal, the robot moved to wMgoal * goalMstart, then the loop with the defaults
// (decoupled:full, 6 DOF); \p score from the simulator's truth
control::LoopOutcome servoWithDefaults(PlaneImageGrabber &camera, control::Robot &robot,
                                       const vpHomogeneousMatrix &wMgoal, const vpHomogeneousMatrix &goalMstart,
                                       control::RunScore &score)
{
  vpImage<unsigned char> reference;
  camera.render(wMgoal, reference);
  SiftMatcher matcher(posterCamera());
  matcher.setReference(reference);
  const control::RobotStatus placed = robot.moveTo(wMgoal * goalMstart);
  EXPECT_TRUE(placed.ok()) << placed.message;
  GrabberObserver observer(camera, matcher);
  control::ControllerConfig config;
  config.method = control::Method::parse("decoupled:full");
  config.dof = 6;
  config.desiredDepth = kGoalDistance;
  const auto controller = control::makeController(config);
  control::LoopOptions options;
  options.maxIterations = kMaxIterations;
  control::ServoLoop loop(observer, *controller, robot, options);
  control::RunScorer scorer;
  loop.addListener(scorer);
  loop.setGroundTruth([&] { return wMgoal.inverse() * robot.pose(); });
  const control::LoopOutcome outcome = loop.run();
  score = scorer.score();
  return outcome;
}


// the arm, its camera on the poster placed 0.6 m ahead of the camera's pose at the arm's start (a reachable goal)
struct ViperScene
{
  vpSimulatorViper850 viper{false};
  vpHomogeneousMatrix wMgoal;
  std::unique_ptr<control::VispRobot> robot;
  std::unique_ptr<PlaneImageGrabber> camera;

  // (one simulator per test: ViSP's wire-frame simulator crashes when two are destroyed in one scope)
  ViperScene()
  {
    viper.setVerbose(false);
    viper.setConstantSamplingTimeMode(true); // one sampling time per twist, however slow the frame
    robot = std::make_unique<control::VispRobot>(viper);
    wMgoal = robot->pose();
    camera = std::make_unique<PlaneImageGrabber>(posterFacing(wMgoal), posterCamera(), kPosterRows, kPosterCols,
                                                 [this] { return robot->pose(); });
  }

  //! The robot driven with these options from now on.
  void drive(const control::VispRobotOptions &options) { robot = std::make_unique<control::VispRobot>(viper, options); }

  // the loop from wMgoal * goalMstart with the defaults; its truth at the end
  control::LoopOutcome servoFrom(const vpHomogeneousMatrix &goalMstart, control::RunScore &score)
  {
    return servoWithDefaults(*camera, *robot, wMgoal, goalMstart, score);
  }
};

TEST(ViSPClosedLoop, TheViperConvergesWithinHalfAMillimetre)
{
  ViperScene scene;
  control::RunScore score;
  const control::LoopOutcome outcome = scene.servoFrom(displacement(40, -30, 60, 10, -8, 50), score);
  EXPECT_EQ(outcome.reason, control::StopReason::Settled) << outcome.message;
  const vpHomogeneousMatrix cdMc = scene.wMgoal.inverse() * scene.robot->pose();
  EXPECT_LT(cdMc.getTranslationVector().frobeniusNorm(), kConvergedTranslation);
  EXPECT_LT(vpMath::deg(vpThetaUVector(cdMc.getRotationMatrix()).getTheta()), kConvergedRotation);
  EXPECT_TRUE(score.strictSuccess);
  EXPECT_EQ(scene.viper.getRobotState(), vpRobot::STATE_STOP); // the loop stopped it
}

TEST(ViSPClosedLoop, TheCameraSimulatorConvergesWithinHalfAMillimetre)
{
  vpSimulatorCamera camera;
  control::VispRobotOptions options;
  options.realTime = false; // it moves by exactly one period per twist
  control::VispRobot robot(camera, options);
  const vpHomogeneousMatrix wMgoal; // the goal at the origin, the poster 0.6 m ahead
  PlaneImageGrabber grabber(posterFacing(wMgoal), posterCamera(), kPosterRows, kPosterCols,
                            [&robot] { return robot.pose(); });
  control::RunScore score;
  const control::LoopOutcome outcome =
      servoWithDefaults(grabber, robot, wMgoal, displacement(-50, 40, 80, -8, 12, -70), score);
  EXPECT_EQ(outcome.reason, control::StopReason::Settled) << outcome.message;
  const vpHomogeneousMatrix cdMc = wMgoal.inverse() * robot.pose();
  EXPECT_LT(cdMc.getTranslationVector().frobeniusNorm(), kConvergedTranslation);
  EXPECT_LT(vpMath::deg(vpThetaUVector(cdMc.getRotationMatrix()).getTheta()), kConvergedRotation);
  EXPECT_EQ(camera.getRobotState(), vpRobot::STATE_STOP);
}

TEST(ViSPClosedLoop, AJointLimitOnTheWayStopsTheViper)
{
  // the start: joint 1 (the base) 4 deg below the goal's; the limit 1.5 deg above the start
  ViperScene scene;
  vpColVector qGoal;
  scene.viper.getPosition(vpRobot::ARTICULAR_FRAME, qGoal);
  vpColVector qStart = qGoal;
  qStart[0] -= vpMath::rad(4);
  control::VispRobotOptions options;
  options.jointMin = scene.viper.getJointMin().toStdVector();
  options.jointMax = scene.viper.getJointMax().toStdVector();
  options.jointMax[0] = qStart[0] + vpMath::rad(1.5);
  scene.drive(options);
  const vpHomogeneousMatrix goalMstart = scene.wMgoal.inverse() * scene.viper.get_fMc(qStart);

  control::RunScore score;
  const control::LoopOutcome outcome = scene.servoFrom(goalMstart, score);
  EXPECT_EQ(outcome.reason, control::StopReason::RobotLimit) << outcome.message;
  EXPECT_EQ(outcome.robotStop, control::RobotStop::JointLimit) << outcome.message;
  EXPECT_NE(outcome.message.find("joint 1"), std::string::npos) << outcome.message;
  EXPECT_EQ(scene.viper.getRobotState(), vpRobot::STATE_STOP);
  EXPECT_EQ(scene.viper.getVelocity(vpRobot::ARTICULAR_FRAME).frobeniusNorm(), 0.0); // at rest
  vpColVector q;
  scene.viper.getPosition(vpRobot::ARTICULAR_FRAME, q);
  EXPECT_LE(q[0], options.jointMax[0]);                  // short of the limit,
  EXPECT_GT(q[0], options.jointMax[0] - vpMath::rad(1)); // on its way there
  EXPECT_FALSE(score.strictSuccess);
}

} // namespace
} // namespace siftvs::perception
