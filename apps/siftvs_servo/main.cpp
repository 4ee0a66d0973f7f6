// siftvs_servo: one headless closed-loop run on the Katana (4DOF) or the free camera (4/6DOF),
// from real SIFT matches on rendered images, with the paper's features or a ViSP baseline.
// Exit status: 0 converged (0.5 mm, 0.5 deg, from the simulator's ground truth), 1 did not
// converge or stopped on a failure, 2 bad arguments.
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include <siftvs/Exception.h>

#include "CommandLine.h"
#include "PlotScript.h"
#include "ServoRun.h"

namespace
{

using siftvs::servo::RunConfig;

// the method, start, output and plot options of this program
void addRunOptions(CLI::App &app, RunConfig &config, std::string &method, std::string &initial, bool &noPlots)
{
  app.add_option("--method", method,
                 "decoupled:full | decoupled:one-to-one | coupled:full | coupled:one-to-one | points | moments | "
                 "photometric");
  app.add_option("--initial", initial,
                 "start displacement from the reference pose: \"dx dy dz rx ry rz\", mm and deg, in the "
                 "reference camera frame, rotation Rx Ry Rz (as siftvs_render --pose)")
      ->required();
  app.add_option("--seed", config.seed, "seed of RANSAC's random generator");
  app.add_flag("--video", config.video, "write camera.mp4 (or PNG frames) with the matches drawn");
  app.add_option("--out", config.outDirectory, "output directory")->required();
  app.add_flag("--no-plots", noPlots, "do not call the plot script");
  app.add_option("--plot-script", config.plotScript, "scripts/plot_run.py")->check(CLI::ExistingFile);
  app.add_option("--python", config.python, "Python with matplotlib for the plots");
}


// --scheme and --controller, kept for the paper's scripts: the same as --method scheme:controller
void addLegacyMethodOptions(CLI::App &app, std::string &scheme, std::string &controller)
{
  app.add_option("--scheme", scheme, "decoupled | coupled | points | moments | photometric (or use --method)")
      ->check(siftvs::apps::oneOfNames(siftvs::namesOf<siftvs::control::FeatureScheme>()));
  app.add_option("--controller", controller, "full (whole L) | one-to-one (diagonal of L)")
      ->check(siftvs::apps::oneOfNames({"full", "one-to-one"}));
}


// the method from --method, or from --scheme and --controller
siftvs::control::Method methodOf(const std::string &method, const std::string &scheme, const std::string &controller)
{
  if (!method.empty()) {
    if (!scheme.empty() || !controller.empty()) {
      throw siftvs::Exception(siftvs::Exception::Code::InvalidArgument,
                              "give either --method or --scheme/--controller");
    }
    return siftvs::control::Method::parse(method);
  }
  const std::string s = scheme.empty() ? "decoupled" : scheme;
  const bool baseline = s == "points" || s == "moments" || s == "photometric";
  if (baseline && controller == "one-to-one") {
    throw siftvs::Exception(siftvs::Exception::Code::InvalidArgument,
                            "--controller one-to-one applies to the SIFT-moment schemes (decoupled, coupled) only");
  }
  return siftvs::control::Method::parse(baseline ? s : s + ":" + (controller.empty() ? "full" : controller));
}


// the run, its one-line verdict and the exit status
int run(const RunConfig &config)
{
  try {
    const siftvs::control::RunScore score = siftvs::servo::runServo(config);
    std::cout << "siftvs_servo: " << siftvs::control::toString(score.stopReason) << " after " << score.iterations
              << " iterations, " << (score.strictSuccess ? "converged" : "not converged") << " (final "
              << 1e3 * score.finalTranslation << " mm, " << score.finalRotation * 180.0 / M_PI << " deg); see "
              << config.outDirectory << "/summary.json" << std::endl;
    return score.strictSuccess ? 0 : 1;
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

} // namespace


int main(int argc, char **argv)
{
  CLI::App app{"siftvs_servo: visual servoing with weighted moments of SIFT features, in MuJoCo"};
  RunConfig config;
  config.plotScript = siftvs::apps::defaultPlotScript();
  siftvs::apps::DeferredOptions deferred;
  std::string method, scheme, controller, initial;
  bool noPlots = false;
  siftvs::apps::addSceneOptions(app, config.servo, deferred);
  siftvs::apps::addControllerOptions(app, config.controller);
  siftvs::apps::addLoopOptions(app, config.loop, deferred);
  siftvs::apps::addPerceptionOptions(app, config.servo);
  siftvs::apps::addPerturbationOptions(app, config.servo.perturbations, deferred);
  addRunOptions(app, config, method, initial, noPlots);
  addLegacyMethodOptions(app, scheme, controller);
  try {
    app.parse(argc, argv);
    siftvs::apps::applyDeferred(deferred, config.servo, config.loop);
    config.initial = siftvs::sim::parseDisplacement(initial);
    config.controller.method = methodOf(method, scheme, controller);
  }
  catch (const CLI::ParseError &e) {
    return siftvs::apps::exitOnParseError(app, e, "siftvs_servo");
  }
  catch (const siftvs::Exception &e) {
    return siftvs::apps::refuseUsage("siftvs_servo", e.what());
  }
  if (noPlots) {
    config.plotScript.clear();
  }
  return run(config);
}
