// The servo on a ViSP robot and a ViSP frame grabber, as a ViSP application wires it: any vpRobot behind
// siftvs::control::VispRobot, any vpFrameGrabber behind siftvs::perception::GrabberObserver.
//
// Here both are ViSP's simulators, so the example runs anywhere: the robot is vpSimulatorViper850 (a
// six-joint arm with joint limits; headless, in constant-sampling mode: one sampling time per twist),
// the grabber a siftvs::perception::PlaneImageGrabber, ViSP's vpImageSimulator showing a 0.8 x 0.6 m
// poster (a random texture made here) to a 640x480 camera from the arm's camera pose. On a real set-up
// the robot is e.g. vpRobotViper850 or vpRobotFranka, the grabber vpV4l2Grabber or vpVideoReader, and
// the reference image is taken at the pose to reach; nothing else changes.
//  1. The reference: the camera's view at the goal, the poster 0.6 m ahead, fronto-parallel.
//  2. The arm moved to a start 40 mm, 60 mm and 10 deg off (VispRobot::moveTo).
//  3. The loop: GrabberObserver -> the paper's decoupled features (decoupled:full) -> VispRobot.
// Exits 0 when the camera ends within 0.5 mm / 0.5 deg of the goal (the simulator's pose scores only).
#include <cstdlib>
#include <iostream>
#include <random>

#include <opencv2/imgproc.hpp>
#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/robot/vpSimulatorViper850.h>

#include <siftvs/control/ControllerFactory.h>
#include <siftvs/control/ServoLoop.h>
#include <siftvs/control/VispRobot.h>
#include <siftvs/perception/GrabberObserver.h>
#include <siftvs/perception/PlaneImageGrabber.h>
#include <siftvs/perception/SiftMatcher.h>

namespace
{

constexpr double kGoalDistance = 0.6; // m, camera to poster at the goal

// a texture SIFT finds plenty in: random blobs and bars of many sizes and grey levels
vpImage<unsigned char> randomTexture()
{
  cv::Mat t(600, 800, CV_8UC1, cv::Scalar(128));
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> x(0, 799), y(0, 599), r(3, 40), g(0, 255);
  for (int k = 0; k < 900; ++k) {
    if (k % 3 == 0) {
      cv::rectangle(t, cv::Rect(x(rng), y(rng), r(rng), r(rng)), cv::Scalar(g(rng)), cv::FILLED);
    }
    else {
      cv::circle(t, cv::Point(x(rng), y(rng)), r(rng), cv::Scalar(g(rng)), cv::FILLED);
    }
  }
  cv::GaussianBlur(t, t, cv::Size(3, 3), 0.8);
  vpImage<unsigned char> I;
  vpImageConvert::convert(t, I);
  return I;
}

} // namespace


int main()
{
  try {
    // the robot: ViSP's Viper 850 simulator, no window of its own
    vpSimulatorViper850 viper(false);
    viper.setVerbose(false);
    viper.setConstantSamplingTimeMode(true);
    siftvs::control::VispRobot robot(viper); // its joint limits are the Viper's own

    // the camera: the poster 0.6 m ahead of the arm's camera at its start pose, which is the goal
    const vpHomogeneousMatrix wMgoal = robot.pose();
    siftvs::perception::TexturedPlane poster;
    poster.texture = randomTexture();
    poster.wMo = wMgoal * vpHomogeneousMatrix(0, 0, kGoalDistance, 0, 0, 0);
    vpCameraParameters cam;
    cam.initPersProjWithoutDistortion(502.3, 502.3, 319.5, 239.5);
    siftvs::perception::PlaneImageGrabber grabber(poster, cam, 480, 640, [&robot] { return robot.pose(); });

    // 1. the reference, taken at the goal
    vpImage<unsigned char> reference;
    grabber.acquire(reference);
    siftvs::perception::SiftMatcher matcher(cam);
    matcher.setReference(reference);

    // 2. the start
    const vpHomogeneousMatrix goalMstart(
        vpTranslationVector(0.04, -0.03, 0.06),
        vpRotationMatrix(vpRxyzVector(vpMath::rad(6), vpMath::rad(-5), vpMath::rad(10))));
    const siftvs::control::RobotStatus placed = robot.moveTo(wMgoal * goalMstart);
    if (!placed.ok()) {
      std::cerr << "servo_on_visp_robot: " << placed.message << std::endl;
      return EXIT_FAILURE;
    }

    // 3. the loop
    siftvs::perception::GrabberObserver observer(grabber, matcher);
    siftvs::control::ControllerConfig config;
    config.method = siftvs::control::Method::parse("decoupled:full");
    config.dof = 6;
    config.desiredDepth = kGoalDistance;
    const auto controller = siftvs::control::makeController(config);
    siftvs::control::LoopOptions options;
    options.maxIterations = 300;
    siftvs::control::ServoLoop loop(observer, *controller, robot, options);
    const siftvs::control::LoopOutcome outcome = loop.run();

    const vpHomogeneousMatrix cdMc = wMgoal.inverse() * robot.pose(); // the simulator's truth, scoring only
    const double mm = 1e3 * cdMc.getTranslationVector().frobeniusNorm();
    const double deg = vpMath::deg(vpThetaUVector(cdMc.getRotationMatrix()).getTheta());
    std::cout << siftvs::control::toString(outcome.reason) << " after " << outcome.iterations << " iterations ("
              << outcome.message << "): " << mm << " mm, " << deg << " deg from the goal" << std::endl;
    return mm < 0.5 && deg < 0.5 ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  catch (const std::exception &e) {
    std::cerr << "servo_on_visp_robot: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
}
