#include "LiveOptions.h"

#include <siftvs/Exception.h>
#include <siftvs/control/ControllerFactory.h>

#include "PerceptionOptions.h"
#include "Usage.h"

namespace siftvs::live
{
namespace
{

// a bad combination of options
[[noreturn]] void reject(const std::string &what) { throw Exception(Exception::Code::InvalidArgument, what); }

} // namespace


// every option, with what it means
void addOptions(CLI::App &app, LiveSettings &s)
{
  app.add_option("--video", s.video, "images from a sequence (img%04d.png) or a video file (mp4, avi, ...)");
  app.add_option("--v4l2", s.v4l2, "images from a V4L2 camera (/dev/video0)");
  app.add_option("--simulate", s.simulate,
                 "images from ViSP's image simulator: this texture on a 0.8 x 0.6 m plane, the goal 0.6 m above "
                 "its centre (needs a simulated --robot)")
      ->check(CLI::ExistingFile);
  app.add_option("--intrinsics", s.intrinsics, "ViSP camera calibration XML (visp-calibrate-camera)")
      ->check(CLI::ExistingFile);
  app.add_option("--camera-name", s.cameraName, "the camera's name in --intrinsics");
  app.add_option("--fx", s.fx, "focal length along x, px")->check(siftvs::apps::above(0.0));
  app.add_option("--fy", s.fy, "focal length along y, px")->check(siftvs::apps::above(0.0));
  app.add_option("--u0", s.u0, "principal point column, px")->check(siftvs::apps::atLeast(0.0));
  app.add_option("--v0", s.v0, "principal point row, px")->check(siftvs::apps::atLeast(0.0));
  app.add_option("--reference", s.reference, "the reference image, taken at the pose to reach")
      ->check(CLI::ExistingFile);
  app.add_flag("--capture-reference", s.captureReference,
               "take the reference from the input: key r in the window, or after --after frames");
  app.add_option("--after", s.after, "with --capture-reference: take it after this many frames")
      ->check(siftvs::apps::atLeast(0.0));
  app.add_option("--method", s.method,
                 "decoupled:full | decoupled:one-to-one | coupled:full | coupled:one-to-one | points | moments");
  app.add_option("--dof", s.dof, "4 (v_x, v_y, v_z, omega_z) or 6")->check(siftvs::apps::oneOf({4, 6}));
  app.add_option("--gain", s.gain, "lambda, 1/s (default: the method's)")->check(siftvs::apps::above(0.0));
  app.add_option("--final-stage", s.finalStage,
                 "SIFT-moment schemes near the goal: none or points (point IBVS once the matches' median distance to "
                 "their reference positions is below 0.01 in normalized coordinates, 5 px at f = 500 px; for a "
                 "target with relief, docs/tabletop.md)")
      ->transform(siftvs::apps::choices<control::FinalStage>());
  app.add_option("--desired-depth", s.desiredDepth,
                 "Z*: the target's depth along the optical axis at the reference pose, m (0.6 with --simulate)")
      ->check(siftvs::apps::above(0.0));
  app.add_option("--robot", s.robot, "none (dry run: the twist logged, nothing moves) | camera-sim | viper850-sim")
      ->transform(apps::namedChoice(nameMap<RobotKind>()));
  app.add_option("--start", s.start,
                 "a simulated robot's start: \"dx dy dz rx ry rz\" from the goal, mm and deg, goal camera frame");
  app.add_option("--max-iterations", s.maxIterations, "frames at most (0: until the input ends; 1000 with --simulate)")
      ->check(siftvs::apps::atLeast(0.0));
  app.add_option("--period", s.period, "control period, s (a simulated robot holds each twist this long)")
      ->check(siftvs::apps::above(0.0));
  apps::addPerceptionOptions(app, s.sift, s.match);
  app.add_flag("--headless", s.headless, "no window (no X display needed)");
  app.add_option("--log", s.log, "CSV log: one row per frame (matches, error, twist, stage times)");
  app.add_option("--record", s.record, "video of the annotated view (mp4)");
  app.add_option("--screenshot", s.screenshot, "PNG of the annotated view at the end (the window's pixels when shown)");
}


// the combinations CLI11 does not check
void validate(LiveSettings &s)
{
  const int inputs = !s.video.empty() + !s.v4l2.empty() + !s.simulate.empty();
  if (inputs != 1) {
    reject("give exactly one of --video, --v4l2 and --simulate");
  }
  if (siftvs::control::Method::parse(s.method).servoesOnImage()) { // also an unknown name, with the list
    reject("--method photometric: siftvs_live servoes on and draws SIFT matches; the photometric baseline runs in "
           "siftvs_servo, siftvs_benchmark and the library (docs/photometric.md)");
  }
  const bool simulatedRobot = s.robot != RobotKind::None;
  if (!s.simulate.empty() && !simulatedRobot) {
    reject("--simulate needs a simulated robot (--robot camera-sim or viper850-sim): the view follows its camera");
  }
  if (s.start != "0 0 0 0 0 0" && !simulatedRobot) {
    reject("--start places a simulated robot; --robot none does not move");
  }
  if (!s.reference.empty() && s.captureReference) {
    reject("give either --reference or --capture-reference");
  }
  if (s.reference.empty() && !s.captureReference && s.simulate.empty()) {
    reject("give --reference IMAGE or --capture-reference (with --simulate the goal's view is the default)");
  }
  if (s.after >= 0 && !s.captureReference) {
    reject("--after goes with --capture-reference");
  }
  if (s.captureReference && s.after < 0 && s.headless) {
    reject("--capture-reference without a window needs --after N");
  }
  const bool anyIntrinsic = s.fx > 0.0 || s.fy > 0.0 || s.u0 >= 0.0 || s.v0 >= 0.0;
  const bool allIntrinsics = s.fx > 0.0 && s.fy > 0.0 && s.u0 >= 0.0 && s.v0 >= 0.0;
  if (!s.intrinsics.empty() && anyIntrinsic) {
    reject("give either --intrinsics or --fx --fy --u0 --v0");
  }
  if (anyIntrinsic && !allIntrinsics) {
    reject("--fx, --fy, --u0 and --v0 go together");
  }
  if (s.intrinsics.empty() && !allIntrinsics && s.simulate.empty()) {
    reject("give the camera: --intrinsics FILE.xml or --fx --fy --u0 --v0");
  }
  if (s.desiredDepth <= 0.0) {
    if (s.simulate.empty()) {
      reject("give --desired-depth: the target's depth at the reference pose, m");
    }
    s.desiredDepth = 0.6;
  }
  if (s.maxIterations == 0 && !s.simulate.empty()) {
    s.maxIterations = 1000;
  }
}

} // namespace siftvs::live
