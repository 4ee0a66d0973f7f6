// siftvs_benchmark: every method on the same random starts over the workspace, with success rates
// and their intervals, iterations, residuals, paths and stage times; shardable, resumable, and
// `siftvs_benchmark merge DIR... --out DIR` merges shards.
// Exit status: 0 done, 130 interrupted (what is done is written; run again to resume), 1 runtime
// error, 2 bad arguments.
#include <cmath>
#include <csignal>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include <siftvs/Exception.h>

#include "Benchmark.h"
#include "CommandLine.h"
#include "PlotScript.h"

namespace
{

using siftvs::benchmark::BenchmarkConfig;

std::atomic<bool> g_interrupt{false};

// Ctrl-C or SIGTERM: finish what can be finished, write what is done
extern "C" void onInterrupt(int) { g_interrupt = true; }


//! Options that need converting after parsing.
struct BenchmarkFlags
{
  std::string methods = "decoupled:full,decoupled:one-to-one,coupled:full,points,moments";
  std::string shard = "1/1";
  std::vector<double> boxM;
  std::string offAxisDeg; // "A:B"
  std::string distanceM;  // "D1:D2"
  bool noFigures = false;
  CLI::Option *rollDeg = nullptr;    // given: the look-at and hemisphere samplers' roll too
  CLI::Option *circles = nullptr;    // given: the hemisphere sampler's too
  CLI::Option *circleStep = nullptr; // given: the hemisphere sampler's too
};


// the starts: random within ranges or by the look-at protocol, or from a file
void addStartOptions(CLI::App &app, BenchmarkConfig &c, BenchmarkFlags &flags)
{
  app.add_option("--starts", c.starts, "number of random starts")->check(siftvs::apps::atLeast(1));
  app.add_option("--sampler", c.sampler,
                 "uniform (each displacement component within its range) | look-at (ViT-VS: a camera centre in a "
                 "box, its axis through a point on circles about the target's centre, then a roll) | hemisphere "
                 "(the camera centre off the target's normal by --off-axis-deg, at --distance-m, its axis and roll "
                 "as look-at's)")
      ->transform(siftvs::apps::choices<siftvs::benchmark::Sampler>());
  app.add_option("--box-m", flags.boxM,
                 "look-at: the box of camera centres, X Y Z (m, desired camera axes; default "
                 "1.2 1.2 0.3)")
      ->expected(3)
      ->check(siftvs::apps::atLeast(0.0));
  flags.circles =
      app.add_option("--circles", c.lookAt.circles, "look-at, hemisphere: circles the axis aims at (default 4)")
          ->check(siftvs::apps::between(1, 1000));
  flags.circleStep = app.add_option("--circle-step-m", c.lookAt.circleStepM,
                                    "look-at, hemisphere: radius step of the circles, m (default 0.08)")
                         ->check(siftvs::apps::atLeast(0.0));
  app.add_option(
      "--off-axis-deg", flags.offAxisDeg,
      "hemisphere: A:B, the camera centre's angle from the target's normal, uniform in [A, B] deg (default 50:80)");
  app.add_option("--distance-m", flags.distanceM,
                 "hemisphere: D1:D2, its distance from the target's centre, uniform in [D1, D2] m (default 0.5:0.8)");
  app.add_option("--seed", c.seed, "seed of the starts (and of RANSAC): the same starts on any machine");
  app.add_option("--translation-mm", c.ranges.translationMm, "dx, dy, dz uniform in +-T mm")
      ->check(siftvs::apps::atLeast(0.0));
  app.add_option("--tilt-deg", c.ranges.tiltDeg, "rotations about x and y uniform in +-A deg (0 with --dof 4)")
      ->check(siftvs::apps::atLeast(0.0));
  flags.rollDeg = app.add_option("--roll-deg", c.ranges.rollDeg,
                                 "rotation about the optical axis uniform in +-R deg (default 180; look-at 120)")
                      ->check(siftvs::apps::atLeast(0.0));
  app.add_option("--starts-file", c.startsFile, "CSV of starts, one \"dx dy dz rx ry rz\" (mm, deg) per line")
      ->check(CLI::ExistingFile);
  app.add_option("--max-redraws", c.maxRedraws, "draws of one start the robot may refuse before giving up");
  app.add_option("--key-views", c.keyViews,
                 "servo through a visual memory: rings:E1,E2,...:N[:D1,D2,...] teaches key views on rings (off-axis "
                 "angles in deg, N per ring or N1,N2,... one count per ring, at the goal's distance or each distance "
                 "D in m, plus the goal), DIR loads a saved one (OUT/memory of an earlier run)");
  app.add_option("--key-view-depth", c.keyViewDepth,
                 "Z* of the taught key views: teach (from the teach poses and the goal's Z*) | scale (from the SIFT "
                 "scales along the graph)")
      ->transform(siftvs::apps::choices<siftvs::experiments::KeyViewDepth>());
  app.add_option("--hand-over-blend", c.handOver.blendIterations,
                 "with --key-views: iterations over which a hand-over blends the twists (0: switch at once; default 5)")
      ->check(siftvs::apps::between(0, 1000));
}


// "A:B" -> A, B (finite numbers)
void parseRange(const std::string &text, const char *flag, double &lo, double &hi)
{
  std::istringstream in(text);
  char colon = 0;
  if (!(in >> lo >> colon >> hi) || colon != ':' || !in.eof() || !std::isfinite(lo) || !std::isfinite(hi)) {
    throw siftvs::Exception(siftvs::Exception::Code::InvalidArgument,
                            std::string(flag) + " must be A:B, two numbers, e.g. 50:80");
  }
}


// methods, observer, work split, output
void addBenchmarkOptions(CLI::App &app, BenchmarkConfig &c, BenchmarkFlags &flags)
{
  app.add_option("--methods", flags.methods,
                 "comma-separated: decoupled:full, decoupled:one-to-one, coupled:full, coupled:one-to-one, points, "
                 "moments, photometric");
  app.add_option("--observer", c.observer, "rendered (SIFT on MuJoCo images) | ideal (exact keypoints)")
      ->transform(siftvs::apps::choices<siftvs::benchmark::ObserverKind>());
  app.add_option("--ideal-keypoints", c.idealKeypoints, "keypoints of the ideal observer's scene")
      ->check(siftvs::apps::between(8, 100000));
  app.add_option("--jobs", c.jobs, "worker threads (the result does not depend on it)")
      ->check(siftvs::apps::between(1, 64));
  app.add_option("--shard", flags.shard, "i/N: run the i-th of N disjoint slices of the starts");
  app.add_option("--out", c.out, "output directory (an existing one with the same protocol is resumed)")->required();
  app.add_flag("--keep-logs", c.keepLogs, "keep each run's log.csv under OUT/logs/");
  app.add_flag("--no-figures", flags.noFigures, "do not draw the figures");
  app.add_option("--python", c.python, "Python with matplotlib for the figures");
}


// "2/5" -> 2, 5
void parseShard(const std::string &text, BenchmarkConfig &c)
{
  std::istringstream in(text);
  char slash = 0;
  if (!(in >> c.shardIndex >> slash >> c.shardCount) || slash != '/' || !in.eof()) {
    throw siftvs::Exception(siftvs::Exception::Code::InvalidArgument, "--shard must be i/N, e.g. 2/4");
  }
}


// the merge subcommand's settings
struct MergeFlags
{
  std::vector<std::string> directories;
  std::string out;
  std::string python = "/usr/bin/python3";
  bool noFigures = false;
};


// `merge DIR... --out DIR [--python P] [--no-figures]`
CLI::App *addMergeCommand(CLI::App &app, MergeFlags &flags)
{
  CLI::App *merge = app.add_subcommand("merge", "merge the outputs of shards into one");
  merge->add_option("directories", flags.directories, "output directories of the shards")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge->add_option("--out", flags.out, "output directory")->required();
  merge->add_option("--python", flags.python, "Python with matplotlib for the figures");
  merge->add_flag("--no-figures", flags.noFigures, "do not draw the figures");
  return merge;
}


// the merge subcommand
int runMerge(const MergeFlags &flags)
{
  const std::string script = flags.noFigures ? "" : siftvs::apps::scriptBesidePlotScript("benchmark_figures.py");
  siftvs::benchmark::mergeBenchmarks(flags.directories, flags.out, flags.python, script);
  std::ifstream md(flags.out + "/results.md");
  std::cout << md.rdbuf();
  return 0;
}


// what the parsed flags set beyond their own variables, then the checks of the whole
void finishConfig(BenchmarkConfig &config, const BenchmarkFlags &flags, const siftvs::apps::DeferredOptions &deferred)
{
  siftvs::apps::applyDeferred(deferred, config.servo, config.loop);
  config.methods = siftvs::control::Method::parseList(flags.methods);
  parseShard(flags.shard, config);
  if (flags.boxM.size() == 3) {
    config.lookAt.boxXM = flags.boxM[0];
    config.lookAt.boxYM = flags.boxM[1];
    config.lookAt.boxZM = flags.boxM[2];
  }
  if (flags.rollDeg->count() > 0) {
    config.lookAt.rollDeg = config.ranges.rollDeg;
    config.hemisphere.rollDeg = config.ranges.rollDeg;
  }
  if (flags.circles->count() > 0) {
    config.hemisphere.circles = config.lookAt.circles;
  }
  if (flags.circleStep->count() > 0) {
    config.hemisphere.circleStepM = config.lookAt.circleStepM;
  }
  if (!flags.offAxisDeg.empty()) {
    parseRange(flags.offAxisDeg, "--off-axis-deg", config.hemisphere.offAxisMinDeg, config.hemisphere.offAxisMaxDeg);
  }
  if (!flags.distanceM.empty()) {
    parseRange(flags.distanceM, "--distance-m", config.hemisphere.distanceMinM, config.hemisphere.distanceMaxM);
  }
  config.figureScript = flags.noFigures ? "" : siftvs::apps::scriptBesidePlotScript("benchmark_figures.py");
  siftvs::benchmark::validate(config);
}


// the benchmark and its verdict
int runMain(const BenchmarkConfig &config)
{
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt); // what batch schedulers send at the time limit
  const siftvs::benchmark::BenchmarkOutcome o = siftvs::benchmark::runBenchmark(config, g_interrupt);
  std::ifstream md(config.out + "/results.md");
  std::cout << md.rdbuf();
  std::cerr << "siftvs_benchmark: " << o.runs << " runs done, " << o.skipped << " found done in " << config.out
            << (o.interrupted ? "; interrupted: run the same command again to finish" : "") << std::endl;
  return o.interrupted ? 130 : 0;
}

} // namespace


int main(int argc, char **argv)
{
  CLI::App app{"siftvs_benchmark: every method on the same starts over the workspace, with confidence intervals"};
  BenchmarkConfig config;
  config.loop.maxIterations = 200;
  siftvs::apps::DeferredOptions deferred;
  BenchmarkFlags flags;
  siftvs::apps::addSceneOptions(app, config.servo, deferred);
  siftvs::apps::addControllerOptions(app, config.controller);
  siftvs::apps::addLoopOptions(app, config.loop, deferred);
  siftvs::apps::addPerceptionOptions(app, config.servo);
  siftvs::apps::addPerturbationOptions(app, config.servo.perturbations, deferred);
  addStartOptions(app, config, flags);
  addBenchmarkOptions(app, config, flags);
  MergeFlags mergeFlags;
  CLI::App *merge = addMergeCommand(app, mergeFlags);
  app.require_subcommand(0, 1);
  try {
    if (argc > 1 && std::string(argv[1]) == "merge") {
      try {
        merge->parse(argc - 1, argv + 1);
      }
      catch (const CLI::ParseError &e) {
        return siftvs::apps::exitOnParseError(*merge, e, "siftvs_benchmark merge");
      }
      return runMerge(mergeFlags);
    }
    app.parse(argc, argv);
    finishConfig(config, flags, deferred);
  }
  catch (const CLI::ParseError &e) {
    return siftvs::apps::exitOnParseError(app, e, "siftvs_benchmark");
  }
  catch (const siftvs::Exception &e) {
    if (e.code() == siftvs::Exception::Code::InvalidArgument) {
      return siftvs::apps::refuseUsage("siftvs_benchmark", e.what());
    }
    std::cerr << "siftvs_benchmark: " << e.what() << std::endl;
    return 1;
  }
  try {
    return runMain(config);
  }
  catch (const siftvs::Exception &e) {
    std::cerr << "siftvs_benchmark: " << e.what() << std::endl;
    return e.code() == siftvs::Exception::Code::InvalidArgument ? 2 : 1;
  }
  catch (const std::exception &e) {
    std::cerr << "siftvs_benchmark: " << e.what() << std::endl;
    return 1;
  }
}
