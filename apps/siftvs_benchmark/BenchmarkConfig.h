// What one siftvs_benchmark run is: the scene and perception, the methods, the loop, the starts,
// how the work is split; and the protocol (everything that decides the results) as JSON.
#ifndef SIFTVS_APPS_BENCHMARK_BENCHMARKCONFIG_H
#define SIFTVS_APPS_BENCHMARK_BENCHMARKCONFIG_H

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <siftvs/control/ControllerFactory.h>
#include <siftvs/control/RouteFollower.h>
#include <siftvs/control/ServoLoop.h>
#include <siftvs/experiments/KeyViews.h>
#include <siftvs/experiments/SimulatedServo.h>

#include "StartGenerator.h"

namespace siftvs::benchmark
{

//! Where the correspondences come from.
enum class ObserverKind
{
  Rendered, //!< MuJoCo images matched with SIFT
  Ideal     //!< exact keypoints of a synthetic scene on the target plane (the features alone)
};

} // namespace siftvs::benchmark

//! The names of ObserverKind, as `--observer` takes them and protocol.json writes them.
template <>
struct siftvs::EnumNames<siftvs::benchmark::ObserverKind>
{
  using E = siftvs::benchmark::ObserverKind;      //!< the enum named
  static constexpr const char *what = "observer"; //!< for error messages
  static constexpr std::array<EnumName<E>, 2> table = {
      {{E::Rendered, "rendered"}, {E::Ideal, "ideal"}}}; //!< one name each
};

namespace siftvs::benchmark
{

//! Everything a benchmark run needs.
struct BenchmarkConfig
{
  experiments::SimulatedServoSpec servo; //!< scene, texture, image size, reference, SIFT and matching
  std::vector<control::Method> methods = control::Method::all(); //!< compared on the same starts
  control::ControllerConfig controller;                          //!< dof and gains; the method and Z* are set per run
  control::LoopOptions loop;                                     //!< iteration limit, period, settle thresholds
  ObserverKind observer = ObserverKind::Rendered;                //!< rendered images or ideal keypoints
  std::size_t idealKeypoints = 300;                              //!< keypoints of the synthetic scene (ideal observer)
  std::size_t starts = 150;                                      //!< number of starts (ignored with a starts file)
  std::uint64_t seed = 1;                                        //!< of the starts and of RANSAC
  Sampler sampler = Sampler::Uniform;                            //!< how random starts are drawn
  StartRanges ranges;                                            //!< where the uniform sampler draws
  LookAtRanges lookAt;                                           //!< where the look-at sampler draws
  HemisphereRanges hemisphere;                                   //!< where the hemisphere sampler draws
  /*!
    With a visual memory: "rings:E1,E2,...:N[:D1,...]" teaches one in the scene (experiments::RingViews), a directory
    loads one (perception::VisualMemory::load); every method then servoes through it
    (control::RouteFollower). Empty: the single reference.
  */
  std::string keyViews;
  experiments::KeyViewDepth keyViewDepth = experiments::KeyViewDepth::Teach; //!< Z* of the taught key views
  control::HandOverOptions handOver;       //!< when and how a route switches key views (with keyViews)
  std::string startsFile;                  //!< CSV of starts instead of random ones
  unsigned int maxRedraws = 200;           //!< draws of one start the robot may refuse before giving up
  int jobs = 1;                            //!< worker threads
  int shardIndex = 1;                      //!< this run does starts k with k mod shardCount == shardIndex - 1
  int shardCount = 1;                      //!< number of shards
  std::string out;                         //!< output directory
  bool keepLogs = false;                   //!< keep each run's log.csv under out/logs/
  std::string python = "/usr/bin/python3"; //!< for the figures
  std::string figureScript;                //!< scripts/benchmark_figures.py, or empty for none
};

//! The method names of a configuration, in order.
std::vector<std::string> methodNames(const BenchmarkConfig &config);

/*!
  \brief Everything that decides the results (not jobs, output or logs): scene, texture, size,
  reference, perception, methods, dof, gains, loop, observer, starts, seed, ranges, and the shard.
*/
nlohmann::json protocolJson(const BenchmarkConfig &config);

//! The protocol without its shard, for comparing shards of the same benchmark.
nlohmann::json withoutShard(nlohmann::json protocol);

//! Checks the combination. \throw siftvs::Exception InvalidArgument saying what is wrong.
void validate(const BenchmarkConfig &config);

} // namespace siftvs::benchmark

#endif
