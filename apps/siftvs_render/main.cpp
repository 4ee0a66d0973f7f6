// siftvs_render: writes the image a scene's servo camera sees, optionally displaced from the
// scene's reference pose, without any display (MuJoCo + OSMesa).
#include <siftvs/Exception.h>
#include <siftvs/sim/Model.h>
#include <siftvs/sim/PoseDisplacement.h>
#include <siftvs/sim/Renderer.h>
#include <siftvs/sim/Scene.h>
#include <siftvs/sim/SceneSetup.h>

#include "DepthFile.h"
#include "Usage.h"

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

namespace
{

using namespace siftvs::sim;

constexpr int kExitRuntimeError = 1;
constexpr int kMaxSide = 8192;

// Command-line settings.
struct Arguments
{
  std::string scene;
  std::string texture;
  std::string pose;
  std::string out;
  std::string depth;
  std::string camera;
  std::string keyframe = names::kReferenceKey;
  int width = 640;
  int height = 480;
  bool quality = false;
};

// Puts the camera at (keyframe's, or the current state's) camera pose * cref_M_c through its robot (mocap body or the Katana's
// inverse kinematics); a pose the Katana cannot reach exactly is a warning, not an error.
void placeCamera(SceneSetup &setup, const std::string &keyframe, const vpHomogeneousMatrix &cref_M_c)
{
  const std::unique_ptr<siftvs::control::Robot> robot = setup.makeRobot();
  if (!keyframe.empty()) {
    setup.model().resetToKeyframe(keyframe); // the Katana's robot starts at "reference"
  }
  const vpHomogeneousMatrix wMc = setup.cameraPose() * cref_M_c;
  const siftvs::control::RobotStatus status = robot->moveTo(wMc);
  if (!status.ok()) {
    std::cerr << "siftvs_render: warning: " << status.message << '\n';
  }
}


// Loads, positions, renders and writes.
int run(const Arguments &args)
{
  SceneSpec spec;
  spec.scene = args.scene;
  spec.texture = args.texture;
  spec.camera = args.camera;
  spec.render = RenderOptions{args.width, args.height, args.quality, 2000};
  SceneSetup setup(spec);
  Model &model = setup.model();
  const bool hasKey = model.findId(mjOBJ_KEY, args.keyframe) >= 0;
  if (hasKey) {
    model.resetToKeyframe(args.keyframe);
  }
  else if (args.keyframe != names::kReferenceKey) {
    model.id(mjOBJ_KEY, args.keyframe); // throws: an explicitly named keyframe must exist
  }
  if (!args.pose.empty()) {
    placeCamera(setup, hasKey ? args.keyframe : std::string(), displacementFromString(args.pose));
  }
  cv::Mat bgr;
  cv::Mat depth;
  setup.renderer().renderBgr(model.data(), setup.cameraId(), bgr);
  if (!cv::imwrite(args.out, bgr)) {
    throw siftvs::Exception(siftvs::Exception::Code::IoError, "cannot write '" + args.out + "'");
  }
  if (!args.depth.empty()) {
    setup.renderer().renderDepth(model.data(), setup.cameraId(), depth);
    siftvs::render::writeDepth(args.depth, depth, setup.renderer());
  }
  return 0;
}

} // namespace

// Parses the command line; usage errors print the help and return 2.
int main(int argc, char **argv)
{
  CLI::App app{"siftvs_render: write the image (and depth) a scene's camera sees, headless (MuJoCo + OSMesa).\n"
               "--pose displaces the camera from the scene's reference pose (keyframe 'reference'): dx dy dz in mm\n"
               "and rx ry rz in deg, all in the reference camera frame (x right, y down, z forward), rotation\n"
               "R = Rx(rx) Ry(ry) Rz(rz); the camera is put at wMc_ref * [R t]."};
  Arguments args;
  app.add_option("--scene", args.scene, "katana, free, objects, poster, tabletop, tabletop_b, sparse, or an MJCF file")
      ->required();
  app.add_option("--texture", args.texture, "image (PNG, JPEG, ...) replacing the target texture");
  app.add_option("--width", args.width, "image width in pixels")->check(siftvs::apps::between(1, kMaxSide));
  app.add_option("--height", args.height, "image height in pixels")->check(siftvs::apps::between(1, kMaxSide));
  app.add_option("--pose", args.pose, "\"dx dy dz rx ry rz\": displacement, mm and deg");
  app.add_option("--out", args.out, "output colour image (.png, .jpg, ...)")->required();
  app.add_option("--depth", args.depth,
                 "output depth: .png (16-bit mm, 0 = none), .tif/.tiff or .npy (float32 m, NaN = none)");
  app.add_option("--camera", args.camera, "camera name (default: eye_in_hand, free_camera, or the first)");
  app.add_option("--keyframe", args.keyframe, "keyframe of the reference pose")->capture_default_str();
  app.add_flag("--quality", args.quality, "multisampling, shadows, reflections, skybox (slower)");
  try {
    app.parse(argc, argv);
    if (!args.pose.empty()) {
      siftvs::sim::parseDisplacement(args.pose);
    }
  }
  catch (const CLI::ParseError &e) {
    return siftvs::apps::exitOnParseError(app, e, "siftvs_render");
  }
  catch (const siftvs::Exception &e) {
    return siftvs::apps::refuseUsage("siftvs_render", std::string("--pose: ") + e.what());
  }
  try {
    return run(args);
  }
  catch (const siftvs::Exception &e) {
    std::cerr << "siftvs_render: " << e.what() << '\n';
    return e.code() == siftvs::Exception::Code::InvalidArgument ? siftvs::apps::kExitUsage : kExitRuntimeError;
  }
}
