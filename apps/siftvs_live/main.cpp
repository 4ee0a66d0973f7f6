// siftvs_live: the servo on a ViSP camera or video and a ViSP robot, needing ViSP and OpenCV only.
// Images from a video or image sequence (--video), a V4L2 camera (--v4l2) or ViSP's image simulator
// following a simulated robot (--simulate); the reference from a file or captured from the input; the
// robot none (a dry run: the twist it would command, logged and shown), ViSP's vpSimulatorCamera or
// vpSimulatorViper850. A window shows the matches and features over each frame and plots the error and
// the twist; --headless runs without it. Ctrl-C, q, Escape, a click or a closed window stop the robot first.
// Exit status (ExitStatus.h): 0 settled, 1 a failure (too few matches, a robot limit, an error), 2 refused
// arguments or inputs, 3 the input ended (a video's last frame), 4 the iteration limit, 130 interrupted.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>

#include <CLI/CLI.hpp>
#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/io/vpImageIo.h>

#include <siftvs/Exception.h>
#include <siftvs/control/ControllerFactory.h>
#include <siftvs/control/ServoLoop.h>
#include <siftvs/perception/GrabberObserver.h>
#include <siftvs/perception/SiftMatcher.h>

#include "AnnotatedView.h"
#include "ExitStatus.h"
#include "FrameRate.h"
#include "LiveLog.h"
#include "LiveOptions.h"
#include "LiveRig.h"
#include "LiveView.h"
#include "Usage.h"
#include "WindowLoss.h"

namespace
{

using siftvs::Exception;
using namespace siftvs::live;

std::atomic<bool> g_interrupt{false}; // Ctrl-C, q, Escape, a click
// Ctrl-C: the loop stops the robot at its next iteration
extern "C" void onInterrupt(int) { g_interrupt = true; }


// the reference from --reference, the goal's view (--simulate), or captured from the input
vpImage<unsigned char> referenceImage(const LiveSettings &s, LiveRig &rig, LiveView &view)
{
  vpImage<unsigned char> reference;
  if (!s.reference.empty()) {
    try {
      vpImageIo::read(reference, s.reference);
    }
    catch (const vpException &e) {
      throw Exception(Exception::Code::IoError, "cannot read --reference " + s.reference + ": " + e.getStringMessage());
    }
    return reference;
  }
  if (!s.captureReference) {
    return rig.goalView();
  }
  vpImage<vpRGBa> colour;
  for (int frames = 0;; ++frames) {
    if (g_interrupt) {
      throw Exception(Exception::Code::InvalidArgument, "interrupted before the reference was taken");
    }
    if (rig.inputEnded()) {
      throw Exception(Exception::Code::IoError, "the input ended before the reference was taken");
    }
    rig.grabber().acquire(colour);
    vpImageConvert::convert(colour, reference);
    if (s.after >= 0 && frames >= s.after) {
      return reference;
    }
    const PreviewKey key = view.preview(reference, "press r to take the reference, q to quit");
    if (key == PreviewKey::Reference) {
      return reference;
    }
    if (key == PreviewKey::Quit) {
      throw Exception(Exception::Code::InvalidArgument, "quit before the reference was taken");
    }
  }
}


// a reference of another size than the camera's frames is refused before the loop starts
void requireSameSize(const vpImage<unsigned char> &reference, const vpImage<unsigned char> &frame)
{
  if (reference.getWidth() != frame.getWidth() || reference.getHeight() != frame.getHeight()) {
    throw Exception(Exception::Code::InvalidArgument,
                    "the reference is " + std::to_string(reference.getWidth()) + "x" +
                        std::to_string(reference.getHeight()) + " px and the input's frames are " +
                        std::to_string(frame.getWidth()) + "x" + std::to_string(frame.getHeight()) +
                        ": give a reference taken by this camera at this resolution");
  }
}


// the controller of --method, --dof, --gain, --final-stage, --desired-depth
std::unique_ptr<siftvs::control::TwistController> controllerOf(const LiveSettings &s)
{
  siftvs::control::ControllerConfig config;
  config.dof = s.dof;
  config.desiredDepth = s.desiredDepth;
  config.finalStage = s.finalStage;
  if (s.gain > 0.0) {
    config.gain = s.gain;
  }
  return siftvs::control::makeController(siftvs::control::configFor(siftvs::control::Method::parse(s.method), config));
}


// everything after the command line
int run(const LiveSettings &s)
{
  LiveRig rig(s);
  stopOnWindowLoss(rig.robot());
  std::cout << "siftvs_live: " << rig.description() << "\n";

  siftvs::perception::SiftMatcher matcher(rig.camera(), s.sift, s.match);
  const AnnotatedView drawing(rig.camera(), s.desiredDepth);
  ViewOptions viewOptions;
  viewOptions.window = !s.headless;
  viewOptions.record = s.record;
  viewOptions.screenshot = s.screenshot;
  LiveView view(drawing, viewOptions, g_interrupt);
  const vpImage<unsigned char> reference = referenceImage(s, rig, view);
  requireSameSize(reference, rig.firstFrame());
  matcher.setReference(reference);
  siftvs::perception::GrabberObserver observer(rig.grabber(), matcher, rig.observerOptions());
  KeepingObserver keeping(observer);
  view.follow(keeping);

  const std::unique_ptr<siftvs::control::TwistController> controller = controllerOf(s);
  siftvs::control::LoopOptions options;
  options.period = s.period;
  options.maxIterations = s.maxIterations > 0 ? s.maxIterations : std::numeric_limits<int>::max() - 1;
  options.interrupt = &g_interrupt;
  siftvs::control::ServoLoop loop(keeping, *controller, rig.robot(), options);
  loop.addListener(view);
  FrameRate rate(observer);
  loop.addListener(rate);
  std::unique_ptr<LiveLog> log;
  if (!s.log.empty()) {
    log = std::make_unique<LiveLog>(s.log, observer, rate, s.robot != RobotKind::None && !s.simulate.empty());
    loop.addListener(*log);
  }
  if (s.robot != RobotKind::None && !s.simulate.empty()) {
    loop.setGroundTruth([&rig] { return rig.goalMc(); }); // logged and scored only
  }
  const siftvs::control::LoopOutcome outcome = loop.run();
  std::cout << "siftvs_live: " << endOfRun(outcome) << "\n";
  std::cout << "siftvs_live: " << rate.summary() << "\n";
  if (s.robot != RobotKind::None && !s.simulate.empty()) {
    const vpHomogeneousMatrix cdMc = rig.goalMc();
    std::cout << "siftvs_live: the simulator's truth: " << 1e3 * cdMc.getTranslationVector().frobeniusNorm()
              << " mm and " << vpMath::deg(vpThetaUVector(cdMc.getRotationMatrix()).getTheta())
              << " deg from the goal\n";
  }
  return static_cast<int>(exitStatusOf(outcome));
}

} // namespace


int main(int argc, char **argv)
{
  CLI::App app{"siftvs_live: decoupled visual servoing with weighted moments of SIFT features on a ViSP camera "
               "and robot"};
  LiveSettings settings;
  addOptions(app, settings);
  try {
    app.parse(argc, argv);
    validate(settings);
  }
  catch (const CLI::ParseError &e) {
    return siftvs::apps::exitOnParseError(app, e, "siftvs_live");
  }
  catch (const Exception &e) {
    return siftvs::apps::refuseUsage("siftvs_live", e.getStringMessage());
  }
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  try {
    return run(settings);
  }
  catch (const Exception &e) {
    std::cerr << "siftvs_live: " << e.getStringMessage() << "\n";
    return e.code() == Exception::Code::InvalidArgument ? 2 : 1;
  }
  catch (const std::exception &e) {
    std::cerr << "siftvs_live: " << e.what() << "\n";
    return 1;
  }
}
