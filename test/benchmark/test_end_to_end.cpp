// A tiny benchmark end to end (3 starts, 2 methods, ideal keypoints on the free camera): the result
// does not depend on the number of jobs, two shards merged equal one run start by start, a run
// started again with the same --out skips what is done, an interrupted run records nothing
// half-done and resumes, an --out holding another protocol is refused, and the SIFT-moment options
// leave the baselines alone.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <siftvs/Exception.h>

#include "../common/TemporaryDirectory.h"
#include "Benchmark.h"
#include "RunRow.h"

namespace siftvs::benchmark
{
namespace
{

// the tiny protocol writing into out
BenchmarkConfig tiny(const std::string &out)
{
  BenchmarkConfig c;
  c.servo.scene = sim::SceneSpec{"free", "", "", sim::RenderOptions{160, 120, false, 2000}};
  c.methods = control::Method::parseList("decoupled:full,points");
  c.controller.dof = 6;
  c.loop.maxIterations = 120;
  c.observer = ObserverKind::Ideal;
  c.idealKeypoints = 120;
  c.starts = 3;
  c.seed = 5;
  c.ranges = StartRanges{20.0, 5.0, 60.0};
  c.out = out;
  return c;
}

// the rows of a run, without the wall-clock columns (the only ones that may differ)
std::vector<std::string> outcomes(const std::string &out)
{
  std::vector<std::string> lines;
  for (RunRow r : readRuns(out + "/runs.csv")) {
    r.medianTimes = control::StageTimes{};
    std::ostringstream line;
    writeRow(line, r);
    lines.push_back(line.str());
  }
  return lines;
}

class TinyBenchmark : public ::testing::Test
{
protected:
  test::TemporaryDirectory dir{"benchmark"};
  std::atomic<bool> interrupt{false};

  // a run of the tiny protocol into dir/name, with changes
  BenchmarkOutcome run(const std::string &name, int jobs = 1, int shard = 1, int shards = 1,
                       const std::string &methods = "decoupled:full,points", double wrongMatches = 0.0)
  {
    BenchmarkConfig c = tiny((dir / name).string());
    c.methods = control::Method::parseList(methods);
    c.servo.perturbations.wrongMatches = wrongMatches;
    c.jobs = jobs;
    c.shardIndex = shard;
    c.shardCount = shards;
    return runBenchmark(c, interrupt);
  }
};

TEST_F(TinyBenchmark, JobsShardsMergeAndResume)
{
  const BenchmarkOutcome one = run("one");
  EXPECT_EQ(one.runs, 6u);
  EXPECT_FALSE(one.interrupted);
  const std::vector<std::string> reference = outcomes((dir / "one").string());
  ASSERT_EQ(reference.size(), 6u);

  std::ifstream in((dir / "one" / "results.json").string());
  const nlohmann::json results = nlohmann::json::parse(in);
  for (const char *method : {"decoupled:full", "points"}) {
    EXPECT_EQ(results["methods"][method]["n"].get<int>(), 3) << method;
    EXPECT_EQ(results["methods"][method]["strict_successes"].get<int>(), 3) << method; // small starts
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "one" / "results.md"));

  run("two_jobs", 2);
  EXPECT_EQ(outcomes((dir / "two_jobs").string()), reference);

  EXPECT_EQ(run("shard1", 1, 1, 2).runs, 4u); // starts 0 and 2
  EXPECT_EQ(run("shard2", 1, 2, 2).runs, 2u); // start 1
  mergeBenchmarks({(dir / "shard1").string(), (dir / "shard2").string()}, (dir / "merged").string(), "", "");
  EXPECT_EQ(outcomes((dir / "merged").string()), reference);

  const BenchmarkOutcome again = run("one");
  EXPECT_EQ(again.runs, 0u);
  EXPECT_EQ(again.skipped, 6u);
  EXPECT_EQ(outcomes((dir / "one").string()), reference);
}

TEST_F(TinyBenchmark, InterruptedRunsAreNotRecordedAndResume)
{
  interrupt = true;
  const BenchmarkOutcome stopped = run("interrupted");
  EXPECT_TRUE(stopped.interrupted);
  EXPECT_EQ(stopped.runs, 0u);
  EXPECT_TRUE(outcomes((dir / "interrupted").string()).empty());
  interrupt = false;
  EXPECT_EQ(run("interrupted").runs, 6u);
  run("fresh");
  EXPECT_EQ(outcomes((dir / "interrupted").string()), outcomes((dir / "fresh").string()));
}

TEST_F(TinyBenchmark, PerturbedRunsDependOnTheirStartOnlyNotOnWhatRanBefore)
{
  // wrong matches draw from a random stream: every run restarts it from its start's seed
  run("perturbed", 1, 1, 1, "decoupled:full,points", 0.1);
  const std::vector<std::string> reference = outcomes((dir / "perturbed").string());
  run("perturbed_jobs", 2, 1, 1, "decoupled:full,points", 0.1);
  EXPECT_EQ(outcomes((dir / "perturbed_jobs").string()), reference);
  run("perturbed_order", 1, 1, 1, "points,decoupled:full", 0.1);
  std::vector<std::string> reordered = outcomes((dir / "perturbed_order").string());
  ASSERT_EQ(reordered.size(), reference.size());
  for (std::size_t k = 0; k + 1 < reordered.size(); k += 2) { // each start: points first there
    std::swap(reordered[k], reordered[k + 1]);
  }
  EXPECT_EQ(reordered, reference);
  run("clean");
  EXPECT_NE(outcomes((dir / "clean").string()), reference); // the perturbation did something
}

TEST_F(TinyBenchmark, ARowCutShortByAKilledRunIsDoneAgain)
{
  run("complete");
  const std::vector<std::string> reference = outcomes((dir / "complete").string());
  run("killed");
  // keep the header, the first row and half of the second, as a SIGKILL while appending leaves it
  std::ifstream in((dir / "killed" / "runs.csv").string());
  std::string header, first, second;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  in.close();
  std::ofstream((dir / "killed" / "runs.csv").string(), std::ios::trunc) << header << '\n'
                                                                         << first << '\n'
                                                                         << second.substr(0, second.size() / 2);
  const BenchmarkOutcome resumed = run("killed");
  EXPECT_EQ(resumed.runs, 5u);
  EXPECT_EQ(outcomes((dir / "killed").string()), reference);
  // a runs.csv holding only its header (killed before the first row) resumes too
  std::ofstream((dir / "killed" / "runs.csv").string(), std::ios::trunc) << header << '\n';
  EXPECT_EQ(run("killed").runs, 6u);
  EXPECT_EQ(outcomes((dir / "killed").string()), reference);
}

TEST_F(TinyBenchmark, ShardsOfDifferentSplitsAreNotMerged)
{
  run("half", 1, 1, 2);
  run("third", 1, 2, 3);
  EXPECT_THROW(mergeBenchmarks({(dir / "half").string(), (dir / "third").string()}, (dir / "bad").string(), "", ""),
               Exception);
  EXPECT_THROW(mergeBenchmarks({(dir / "half").string(), (dir / "half").string()}, (dir / "bad").string(), "", ""),
               Exception);
}

TEST_F(TinyBenchmark, SiftMomentOptionsLeaveTheBaselinesAsVispUsersWriteThem)
{
  // robust means, depth from scale and the spread depth feature are refused by a baseline controller
  // (ControllerFactory) and so must be dropped for it, not fail the whole benchmark
  BenchmarkConfig c = tiny((dir / "options").string());
  c.starts = 1;
  c.controller.robust = true;
  c.controller.depth = DepthMode::ScaleRatio;
  c.controller.depthFeature = ScaleMode::Spread;
  const BenchmarkOutcome outcome = runBenchmark(c, interrupt);
  EXPECT_EQ(outcome.runs, 2u);
  EXPECT_EQ(readRuns((dir / "options" / "runs.csv").string()).size(), 2u);
}

TEST_F(TinyBenchmark, AnotherProtocolInTheSameOutIsRefused)
{
  run("taken");
  BenchmarkConfig c = tiny((dir / "taken").string());
  c.seed = 6;
  EXPECT_THROW(runBenchmark(c, interrupt), Exception);
  EXPECT_THROW(mergeBenchmarks({(dir / "taken").string(), dir.string()}, (dir / "bad").string(), "", ""), Exception);
}

} // namespace
} // namespace siftvs::benchmark
