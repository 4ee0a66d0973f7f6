// CsvLog: the header, one row per iteration with the documented columns, empty cells where a value
// does not exist (e5, e6 of a 4-row error; the pose without ground truth), and the final state
// written only when it is a new pose.
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <siftvs/Exception.h>
#include <siftvs/experiments/CsvLog.h>

#include "../common/TemporaryDirectory.h"

namespace siftvs::experiments
{
namespace
{

constexpr int kColumns = 32;

// the cells of one CSV line
std::vector<std::string> cells(const std::string &line)
{
  std::vector<std::string> out;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) {
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') {
    out.emplace_back();
  }
  return out;
}

// the lines of a file
std::vector<std::string> lines(const std::string &path)
{
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    out.push_back(line);
  }
  return out;
}

TEST(CsvLog, RowsHaveTheDocumentedColumns)
{
  const test::TemporaryDirectory dir("csv_log");
  const vpColVector error(4, 0.5);
  {
    CsvLog log(dir.string());
    control::IterationRecord r;
    r.observed = r.commanded = true;
    r.error = &error;
    r.observation.inliers = 120;
    r.observation.tracked = true;
    r.observation.path = "followed";
    r.twist[0] = 0.01;
    r.hasGroundTruth = true;
    r.translation = {0.02, 0.0, -0.03};
    r.thetaU = {0.0, 0.0, 0.1};
    r.times.render = 3.0;
    r.times.verify = 0.5;
    log.onIteration(r);
    control::IterationRecord failed; // an observation that failed: no error, no twist, no ground truth
    failed.iteration = 1;
    log.onIteration(failed);
    log.onStop(control::LoopOutcome{}, failed); // the same pose: no new row
  }
  const std::vector<std::string> text = lines((dir / "log.csv").string());
  ASSERT_EQ(text.size(), 3u);
  const std::vector<std::string> header = cells(text[0]);
  ASSERT_EQ(header.size(), static_cast<std::size_t>(kColumns));
  EXPECT_EQ(header[0], "iteration");
  EXPECT_EQ(header[5], "tracked");
  EXPECT_EQ(header[19], "tx_mm");
  EXPECT_EQ(header[header.size() - 2], "t_control_ms");
  EXPECT_EQ(header.back(), "path");
  const std::vector<std::string> first = cells(text[1]);
  ASSERT_EQ(first.size(), static_cast<std::size_t>(kColumns));
  EXPECT_EQ(first[4], "120");
  EXPECT_EQ(first[5], "1");
  EXPECT_EQ(first.back(), "followed");
  EXPECT_EQ(std::stod(first[6]), 1.0); // |e| of four 0.5s
  EXPECT_EQ(first[10], "0.5");
  EXPECT_TRUE(first[11].empty() && first[12].empty()); // e5, e6
  EXPECT_EQ(std::stod(first[13]), 0.01);
  EXPECT_DOUBLE_EQ(std::stod(first[19]), 20.0); // mm
  EXPECT_NEAR(std::stod(first[24]), 0.1 * 180 / M_PI, 1e-6);
  EXPECT_EQ(std::stod(first[25]), 3.0);
  EXPECT_EQ(std::stod(first[28]), 0.5);
  const std::vector<std::string> second = cells(text[2]);
  ASSERT_EQ(second.size(), static_cast<std::size_t>(kColumns));
  EXPECT_TRUE(second[7].empty());
  EXPECT_TRUE(second[19].empty() && second[24].empty()); // no ground truth
}

TEST(CsvLog, TheFinalStateIsAddedWhenItIsANewPose)
{
  const test::TemporaryDirectory dir("csv_log_final");
  {
    CsvLog log(dir.string());
    control::IterationRecord r;
    log.onIteration(r);
    control::IterationRecord finalState;
    finalState.iteration = 1;
    finalState.hasGroundTruth = true;
    log.onStop(control::LoopOutcome{}, finalState);
  }
  EXPECT_EQ(lines((dir / "log.csv").string()).size(), 3u);
}

TEST(CsvLog, AnUnwritableDirectoryIsAnIoError)
{
  try {
    CsvLog log("/nonexistent/directory");
    FAIL() << "no exception";
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::IoError);
  }
}

} // namespace
} // namespace siftvs::experiments
