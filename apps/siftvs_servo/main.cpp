// siftvs_servo: one headless closed-loop run on the Katana (4DOF) or the free camera (4/6DOF),
// from real SIFT matches on rendered images, with the paper's features or a ViSP baseline.
// Exit status: 0 converged, 1 did not converge or stopped on a failure, 2 bad arguments.
#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include <siftvs/Exception.h>

#include "ServoRun.h"

#ifndef SIFTVS_PLOT_SCRIPT
#define SIFTVS_PLOT_SCRIPT ""
#endif

namespace
{

// the plot script: the source tree's when built in-tree, else the installed one beside the binary
std::string defaultPlotScript(const char *argv0)
{
  const std::filesystem::path built = SIFTVS_PLOT_SCRIPT;
  if (!built.empty() && std::filesystem::exists(built)) {
    return built.string();
  }
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::canonical("/proc/self/exe", ec);
  const std::filesystem::path installed =
      (ec ? std::filesystem::path(argv0) : exe).parent_path() / ".." / "share" / "siftvs" / "scripts" / "plot_run.py";
  return std::filesystem::exists(installed) ? installed.lexically_normal().string() : std::string();
}

} // namespace

int main(int argc, char **argv)
{
  using namespace siftvs::servo;
  CLI::App app{"siftvs_servo: visual servoing with weighted moments of SIFT features, in MuJoCo"};
  app.failure_message(CLI::FailureMessage::help); // wrong arguments: the message, then the usage
  RunConfig config;
  std::string scheme = "decoupled", controllerName = "full", initial, reference = "0 0 0 0 0 0";
  bool noPlots = false;
  config.plotScript = defaultPlotScript(argv[0]);

  app.add_option("--scene", config.scene, "katana | free | FILE.xml")->required();
  app.add_option("--dof", config.controller.dof, "4 (vx, vy, vz, wz) or 6")->required()->check(CLI::IsMember({4, 6}));
  app.add_option("--scheme", scheme, "decoupled | coupled | points | moments")
      ->required()
      ->check(CLI::IsMember({"decoupled", "coupled", "points", "moments"}));
  app.add_option("--controller", controllerName, "full (whole L) | one-to-one (diagonal of L)")
      ->check(CLI::IsMember({"full", "one-to-one"}));
  app.add_option("--initial", initial,
                 "start displacement from the reference pose: \"dx dy dz rx ry rz\", mm and deg, in the "
                 "reference camera frame, rotation Rx Ry Rz (as siftvs_render --pose)")
      ->required();
  app.add_option("--reference", reference,
                 "move the reference pose from the scene's: \"dx dy dz rx ry rz\" (mm, deg), e.g. to put the "
                 "target off-centre as in the paper's Figure 2");
  app.add_option("--feature-gains", config.controller.featureGains,
                 "relative gain of each feature row, e.g. \"1 1 0.33 1\" for a slower depth (the paper's K)")
      ->delimiter(' ');
  app.add_option("--texture", config.texture, "replacement target texture (PNG or JPEG)")->check(CLI::ExistingFile);
  app.add_option("--gain", config.controller.gain, "lambda in 1/s (default 7.5: 0.3 per 40 ms period)")
      ->check(CLI::PositiveNumber);
  app.add_option("--max-iterations", config.maxIterations, "iteration limit")->check(CLI::Range(1, 100000));
  app.add_option("--width", config.width, "image width, px")->check(CLI::Range(64, 4096));
  app.add_option("--height", config.height, "image height, px")->check(CLI::Range(48, 4096));
  app.add_option("--period", config.period, "control period, s")->check(CLI::Range(0.002, 1.0));
  app.add_option("--seed", config.seed, "seed of RANSAC's random generator");
  app.add_flag("--video", config.video, "write camera.mp4 (or PNG frames) with the matches drawn");
  app.add_option("--out", config.outDirectory, "output directory")->required();
  app.add_option("--octave-layers", config.sift.octaveLayers, "SIFT layers per octave")->check(CLI::Range(1, 10));
  app.add_option("--max-features", config.sift.maxFeatures, "keep the N strongest keypoints (0: all)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--downscale", config.sift.downscale, "detect on an image scaled by this factor, (0, 1]")
      ->check(CLI::Range(0.05, 1.0));
  app.add_option("--min-matches", config.match.minMatches, "fewest verified matches to go on")
      ->check(CLI::Range(5, 100000));
  app.add_flag("--no-plots", noPlots, "do not call the plot script");
  app.add_option("--plot-script", config.plotScript, "scripts/plot_run.py")->check(CLI::ExistingFile);
  app.add_option("--python", config.python, "Python with matplotlib for the plots");

  try {
    app.parse(argc, argv);
    config.initial = siftvs::sim::parseDisplacement(initial);
    config.reference = siftvs::sim::parseDisplacement(reference);
    config.controller.scheme = parseScheme(scheme);
    config.controller.oneToOne = controllerName == "one-to-one";
  }
  catch (const CLI::ParseError &e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  catch (const siftvs::Exception &e) {
    std::cerr << "siftvs_servo: " << e.what() << "\n\n" << app.help() << std::endl;
    return 2;
  }
  if (noPlots) {
    config.plotScript.clear();
  }

  try {
    const RunOutcome outcome = runServo(config);
    std::cout << "siftvs_servo: " << outcome.stopReason << " after " << outcome.iterations << " iterations; see "
              << config.outDirectory << "/summary.json" << std::endl;
    return outcome.converged ? 0 : 1;
  }
  catch (const siftvs::Exception &e) {
    std::cerr << "siftvs_servo: " << e.what() << std::endl;
    return e.code() == siftvs::Exception::Code::InvalidArgument ? 2 : 1;
  }
  catch (const std::exception &e) { // e.g. an output directory that cannot be created
    std::cerr << "siftvs_servo: " << e.what() << std::endl;
    return 1;
  }
}
