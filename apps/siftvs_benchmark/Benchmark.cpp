#include "Benchmark.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <future>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include <opencv2/core.hpp>

#include <siftvs/Exception.h>
#include <siftvs/sim/SceneSetup.h>

#include "Outputs.h"
#include "Progress.h"
#include "Worker.h"

namespace siftvs::benchmark
{
namespace
{

using Key = std::pair<std::size_t, std::string>; // start, method


// what this run shares between its workers
struct Shared
{
  const BenchmarkConfig &config;
  const StartSource &source;
  const std::vector<std::size_t> &starts; // this shard's starts still to do
  const std::set<Key> &done;
  std::atomic<bool> &interrupt;
  std::atomic<std::size_t> next{0};
  std::mutex mutex; // the file, the rows and the progress
  std::ofstream &runs;
  std::vector<RunRow> &rows;
  Progress &progress;
  std::exception_ptr failure;
  // the reference view's keypoints, extracted by the first worker and shared by the others, and the
  // visual memory (with --key-views), taught or loaded by the first worker (the futures after both promises)
  std::promise<std::shared_ptr<const perception::Reference>> referencePromise;
  std::promise<std::shared_ptr<const perception::VisualMemory>> memoryPromise;
  std::shared_future<std::shared_ptr<const perception::Reference>> reference = referencePromise.get_future().share();
  std::shared_future<std::shared_ptr<const perception::VisualMemory>> memory = memoryPromise.get_future().share();
};


// out/logs/start_0007_decoupled_full, or "" without --keep-logs
std::string logDirectory(const BenchmarkConfig &config, std::size_t index, const std::string &method)
{
  if (!config.keepLogs) {
    return {};
  }
  std::string name = method;
  for (char &c : name) {
    c = c == ':' ? '_' : c;
  }
  char prefix[32];
  std::snprintf(prefix, sizeof(prefix), "start_%04zu_", index);
  return (std::filesystem::path(config.out) / "logs" / (prefix + name)).string();
}


// one worker thread: its own servo (the first one extracts the reference for all), starts taken one at a time
void work(Shared &shared, bool first)
{
  BenchmarkConfig config = shared.config;
  try {
    std::shared_ptr<const perception::VisualMemory> memory;
    if (!first) {
      config.servo.sharedReference = shared.reference.get(); // rethrows the first worker's failure
      memory = shared.memory.get();
    }
    std::optional<Worker> built;
    try {
      built.emplace(config, memory);
      if (first && built->memory() && config.keyViews.rfind("rings:", 0) == 0) {
        built->memory()->save((std::filesystem::path(config.out) / "memory").string()); // to look at, or reuse
      }
    }
    catch (...) {
      if (first) {
        shared.referencePromise.set_exception(std::current_exception());
        shared.memoryPromise.set_exception(std::current_exception());
      }
      throw;
    }
    Worker &worker = *built;
    if (first) {
      shared.referencePromise.set_value(worker.reference());
      shared.memoryPromise.set_value(worker.memory());
    }
    for (;;) {
      const std::size_t slot = shared.next.fetch_add(1);
      if (slot >= shared.starts.size() || shared.interrupt.load()) {
        return;
      }
      const std::size_t index = shared.starts[slot];
      const PreparedStart start = worker.prepare(shared.source, index);
      for (std::size_t m = 0; m < shared.config.methods.size(); ++m) {
        const std::string method = shared.config.methods[m].name();
        if (shared.done.count({index, method}) != 0) {
          continue;
        }
        const std::optional<RunRow> row =
            worker.run(start, m, shared.interrupt, logDirectory(shared.config, index, method));
        if (!row) {
          return; // interrupted: not recorded
        }
        const std::lock_guard<std::mutex> lock(shared.mutex);
        writeRow(shared.runs, *row);
        shared.runs.flush();
        shared.rows.push_back(*row);
        shared.progress.add(*row);
      }
    }
  }
  catch (...) {
    const std::lock_guard<std::mutex> lock(shared.mutex);
    if (!shared.failure) {
      shared.failure = std::current_exception();
    }
    shared.interrupt = true; // the others stop too
  }
}


// the protocol of --out must be this one (resume), or --out is new
void claimOutput(const BenchmarkConfig &config, const nlohmann::json &protocol)
{
  std::filesystem::create_directories(config.out);
  if (std::filesystem::exists(std::filesystem::path(config.out) / "protocol.json")) {
    if (readProtocol(config.out) != protocol) {
      throw Exception(Exception::Code::InvalidArgument,
                      config.out +
                          " holds a benchmark with another protocol (protocol.json differs); use another --out");
    }
    return;
  }
  writeProtocol(config.out, protocol);
}


// the starts of this shard
std::vector<std::size_t> shardStarts(const BenchmarkConfig &config, std::size_t total)
{
  std::vector<std::size_t> starts;
  for (std::size_t k = 0; k < total; ++k) {
    if (static_cast<int>(k % static_cast<std::size_t>(config.shardCount)) == config.shardIndex - 1) {
      starts.push_back(k);
    }
  }
  return starts;
}


// llvmpipe and OpenCV each start a thread per core: with several workers, none of llvmpipe's (each worker
// rasterises in its own thread: 18.5 s against 20.8 s with one rasteriser thread each for 40 runs on 2 cores, the
// images identical, test sim_render_threads_identical) and one of OpenCV's
void limitLibraryThreads(int jobs)
{
  if (jobs > 1) {
    ::setenv("LP_NUM_THREADS", "0", 0); // before any OSMesa context; a user's setting wins
    cv::setNumThreads(1);
  }
}

} // namespace


// the shard's starts x methods, resumable
BenchmarkOutcome runBenchmark(const BenchmarkConfig &config, std::atomic<bool> &interrupt)
{
  validate(config);
  sim::requireServoableDof(sim::robotKindOf(config.servo.scene), config.controller.dof); // before writing anything
  const nlohmann::json protocol = protocolJson(config);
  claimOutput(config, protocol);
  const StartSource source = !config.startsFile.empty()              ? StartSource(readStartsFile(config.startsFile))
                             : config.sampler == Sampler::LookAt     ? StartSource(config.lookAt, config.seed)
                             : config.sampler == Sampler::Hemisphere ? StartSource(config.hemisphere, config.seed)
                                                                     : StartSource(config.ranges, config.seed);
  const std::vector<std::size_t> mine = shardStarts(config, source.count(config.starts));
  const std::vector<std::string> methods = methodNames(config);

  std::vector<RunRow> rows = readRuns(config.out + "/runs.csv", true);
  std::set<Key> done;
  for (const RunRow &r : rows) {
    done.insert({r.startIndex, r.method});
  }
  std::vector<std::size_t> todo;
  std::size_t remaining = 0;
  for (std::size_t k : mine) {
    std::size_t missing = 0;
    for (const std::string &m : methods) {
      missing += done.count({k, m}) == 0 ? 1 : 0;
    }
    if (missing > 0) {
      todo.push_back(k);
      remaining += missing;
    }
  }
  BenchmarkOutcome outcome;
  outcome.skipped = mine.size() * methods.size() - remaining;

  // rewritten first: the header once, and no half row a killed run may have left to glue onto
  writeRuns(config.out, rows);
  std::ofstream runs(config.out + "/runs.csv", std::ios::app);
  if (!runs) {
    throw Exception(Exception::Code::IoError, "cannot write " + config.out + "/runs.csv");
  }
  limitLibraryThreads(config.jobs);
  Progress progress(remaining, methods);
  const std::size_t before = rows.size();
  Shared shared{config, source, todo, done, interrupt, {}, {}, runs, rows, progress, nullptr, {}, {}};
  std::vector<std::thread> threads;
  for (int j = 0; j < config.jobs && static_cast<std::size_t>(j) < std::max<std::size_t>(todo.size(), 1); ++j) {
    threads.emplace_back(work, std::ref(shared), j == 0);
  }
  for (std::thread &t : threads) {
    t.join();
  }
  progress.finish();
  runs.close();
  if (shared.failure) {
    std::rethrow_exception(shared.failure);
  }
  outcome.runs = rows.size() - before;
  outcome.interrupted = interrupt.load();
  sortRows(rows, methods);
  writeRuns(config.out, rows);
  writeResults(config.out, protocol, rows, methods, config.python, config.figureScript);
  return outcome;
}


namespace
{

// what a merge lacks is reported on stderr, not fatal: a shard may still be running, or was cut short
void reportMissing(const nlohmann::json &protocol, const std::map<Key, std::size_t> &seen)
{
  const std::vector<std::string> methods = protocol.at("methods").get<std::vector<std::string>>();
  const std::size_t starts = protocol.value("starts", std::size_t{0});
  std::size_t missing = 0;
  std::string example;
  for (std::size_t k = 0; k < starts; ++k) {
    for (const std::string &m : methods) {
      if (seen.count({k, m}) == 0 && missing++ == 0) {
        example = "start " + std::to_string(k) + " with " + m;
      }
    }
  }
  if (missing > 0) {
    std::fprintf(stderr,
                 "siftvs_benchmark merge: %zu of %zu runs missing (first: %s); the tables count what is there\n",
                 missing, starts * methods.size(), example.c_str());
  }
}

} // namespace


// shards of one protocol into one output
void mergeBenchmarks(const std::vector<std::string> &directories, const std::string &out, const std::string &python,
                     const std::string &figureScript)
{
  if (directories.empty()) {
    throw Exception(Exception::Code::InvalidArgument, "merge: no directory given");
  }
  const nlohmann::json protocol = withoutShard(readProtocol(directories.front()));
  std::vector<RunRow> rows;
  std::map<Key, std::size_t> seen;
  std::set<std::string> shards;
  std::string shardCount;
  for (const std::string &dir : directories) {
    const nlohmann::json p = readProtocol(dir);
    if (withoutShard(p) != protocol) {
      throw Exception(Exception::Code::InvalidArgument,
                      "merge: " + dir + " holds another protocol than " + directories.front());
    }
    // "i/N": the same N everywhere, each i once
    const std::string shard = p.value("shard", "");
    const std::string count = shard.substr(shard.find('/') + 1);
    if (shardCount.empty()) {
      shardCount = count;
    }
    if (shard.find('/') == std::string::npos || count != shardCount || !shards.insert(shard).second) {
      throw Exception(Exception::Code::InvalidArgument,
                      "merge: " + dir + " is shard \"" + shard + "\"; shards must be i/" + shardCount + ", each once");
    }
    for (RunRow &r : readRuns(dir + "/runs.csv")) {
      const Key key{r.startIndex, r.method};
      if (seen.count(key) != 0) {
        throw Exception(Exception::Code::InvalidArgument, "merge: start " + std::to_string(r.startIndex) + " with " +
                                                              r.method + " is in two of the directories");
      }
      seen[key] = rows.size();
      rows.push_back(std::move(r));
    }
  }
  reportMissing(protocol, seen);
  const std::vector<std::string> methods = protocol.at("methods").get<std::vector<std::string>>();
  nlohmann::json merged = protocol;
  merged["shard"] = "merged";
  merged["merged_from"] = directories.size();
  std::filesystem::create_directories(out);
  sortRows(rows, methods);
  writeProtocol(out, merged);
  writeRuns(out, rows);
  writeResults(out, merged, rows, methods, python, figureScript);
}

} // namespace siftvs::benchmark
