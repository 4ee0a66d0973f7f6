// siftvs_live's command line: where the images come from, the camera, the reference, the method,
// the robot, and what is shown and written.
#ifndef SIFTVS_APPS_LIVE_LIVEOPTIONS_H
#define SIFTVS_APPS_LIVE_LIVEOPTIONS_H

#include <array>
#include <string>

#include <CLI/CLI.hpp>

#include <siftvs/EnumNames.h>
#include <siftvs/control/ControllerFactory.h>
#include <siftvs/perception/Options.h>

namespace siftvs::live
{

//! What moves the camera.
enum class RobotKind
{
  None,       //!< a dry run: the twist is computed, logged and shown, nothing moves
  CameraSim,  //!< ViSP's free-flying vpSimulatorCamera
  Viper850Sim //!< ViSP's vpSimulatorViper850 arm (joint limits), eye-in-hand, in constant-sampling mode
};

} // namespace siftvs::live

//! The names of RobotKind on the command line.
template <>
struct siftvs::EnumNames<siftvs::live::RobotKind>
{
  using E = siftvs::live::RobotKind;           //!< the enum named
  static constexpr const char *what = "robot"; //!< for error messages
  static constexpr std::array<EnumName<E>, 3> table = {
      {{E::None, "none"}, {E::CameraSim, "camera-sim"}, {E::Viper850Sim, "viper850-sim"}}}; //!< one name each
};

namespace siftvs::live
{

//! Everything the command line sets, checked by validate().
struct LiveSettings
{
  // the images: exactly one of these
  std::string video;    //!< --video: an image sequence pattern (img%04d.png) or a video file (vpVideoReader)
  std::string v4l2;     //!< --v4l2: a V4L2 device (/dev/video0)
  std::string simulate; //!< --simulate: a texture shown on a 0.8 x 0.6 m plane by ViSP's image simulator

  // the camera
  std::string intrinsics;            //!< --intrinsics: ViSP's camera calibration XML
  std::string cameraName = "Camera"; //!< --camera-name: the camera in that file
  double fx = 0.0, fy = 0.0;         //!< --fx, --fy, px (0: not given)
  double u0 = -1.0, v0 = -1.0;       //!< --u0, --v0, px (< 0: not given)

  // the reference
  std::string reference;         //!< --reference: the image taken at the pose to reach
  bool captureReference = false; //!< --capture-reference: take it from the input (key r, or --after)
  int after = -1;                //!< --after: capture after this many frames (< 0: on key r)

  // the servo
  std::string method = "decoupled:full";                      //!< --method
  int dof = 6;                                                //!< --dof
  double gain = 0.0;                                          //!< --gain, 1/s (0: the method's default)
  control::FinalStage finalStage = control::FinalStage::None; //!< --final-stage (SIFT-moment schemes)
  double desiredDepth = 0.0;         //!< --desired-depth: Z* of the target at the reference pose, m (0: not given)
  RobotKind robot = RobotKind::None; //!< --robot
  std::string start = "0 0 0 0 0 0"; //!< --start: a simulated robot's start from the goal, mm and deg
  int maxIterations = 0;             //!< --max-iterations (0: until the input ends; 1000 with --simulate)
  double period = 0.04;              //!< --period, s

  // the perception: --downscale, --max-features, --geometry, --no-refine, ... (the library's defaults)
  perception::SiftOptions sift;   //!< extraction settings
  perception::MatchOptions match; //!< matching settings

  // output
  bool headless = false;  //!< --headless: no window
  std::string log;        //!< --log FILE.csv
  std::string record;     //!< --record FILE.mp4
  std::string screenshot; //!< --screenshot FILE.png: the view at the end (the display's own pixels when shown)
};

//! Adds every option to \p app, writing into \p settings.
void addOptions(CLI::App &app, LiveSettings &settings);

//! Checks what CLI11 cannot: one input, one way to the reference, intrinsics given. \throw siftvs::Exception InvalidArgument.
void validate(LiveSettings &settings);

} // namespace siftvs::live

#endif
