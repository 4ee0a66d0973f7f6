// runs.csv rows: written and read back bit for bit (merge and resume depend on it), the header as
// documented, bad rows refused with their reason, sorting by start then method order.
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <siftvs/Exception.h>

#include "../common/TemporaryDirectory.h"
#include "RunRow.h"

namespace siftvs::benchmark
{
namespace
{

// a row with awkward numbers
RunRow sample(std::size_t index, const std::string &method)
{
  RunRow r;
  r.startIndex = index;
  r.method = method;
  r.start = sim::Displacement{1.0 / 3.0, -59.999999, 1e-12, 0.1, -19.5, 179.99};
  r.strictSuccess = true;
  r.cnsSuccess = true;
  r.vitvsSuccess = true;
  r.stopReason = "settled";
  r.stopMessage = "joint limit reached on J3: at 1.2, \"upper\" limit 2.05\nnext line";
  r.iterations = 42;
  r.finalTranslationMm = 0.123456789012345;
  r.finalRotationDeg = 2e-5;
  r.pathRatio = 1.0000001;
  r.iterationsToConverge = 30;
  r.initialTranslationMm = 75.0;
  r.initialRotationDeg = 12.5;
  r.maxDeviationMm = 3.25;
  r.maxDistanceMm = 76.0;
  r.meanMatches = 812.3333333333334;
  r.redraws = 2;
  r.medianTimes = {1.5, 12.25, 3.0, 0.5, 0.2, 0.05};
  r.route = "12>4>0";
  r.handOvers = "14-18;30-34";
  return r;
}

TEST(RunRow, RoundTripsExactly)
{
  const RunRow r = sample(7, "decoupled:full");
  std::ostringstream out;
  writeRow(out, r);
  std::string line = out.str();
  ASSERT_EQ(line.back(), '\n');
  line.pop_back();
  const RunRow back = parseRow(line);
  std::ostringstream again;
  writeRow(again, back);
  EXPECT_EQ(again.str(), out.str());
  EXPECT_EQ(back.start.dx_mm, r.start.dx_mm);
  EXPECT_EQ(back.meanMatches, r.meanMatches);
  EXPECT_EQ(back.redraws, 2u);
  EXPECT_TRUE(back.vitvsSuccess);
  EXPECT_EQ(back.route, "12>4>0");
  EXPECT_EQ(back.handOvers, "14-18;30-34");
  EXPECT_EQ(back.stopMessage, "joint limit reached on J3: at 1.2, \"upper\" limit 2.05 next line");
  EXPECT_NE(line.find("\"joint limit reached on J3: at 1.2, \"\"upper\"\" limit"), std::string::npos) << line;
  RunRow empty = r;
  empty.stopMessage.clear();
  std::ostringstream third;
  writeRow(third, empty);
  std::string emptyLine = third.str();
  emptyLine.pop_back();
  EXPECT_EQ(parseRow(emptyLine).stopMessage, "");
}

TEST(RunRow, HeaderStartsWithTheDocumentedColumns)
{
  EXPECT_EQ(runsHeader().rfind("start_index,method,dx_mm,dy_mm,dz_mm,rx_deg,ry_deg,rz_deg,strict_success,cns_success,"
                               "vitvs_success,stop_reason,iterations,final_t_mm,final_r_deg,path_ratio",
                               0),
            0u);
  const std::string last = ",stop_message";
  EXPECT_EQ(runsHeader().substr(runsHeader().size() - last.size()), last) << "the free text comes last";
}

TEST(RunRow, BadRowsAreRefused)
{
  EXPECT_THROW(parseRow("1,points,1,2,3"), Exception);
  std::ostringstream out;
  writeRow(out, sample(1, "points"));
  std::string bad = out.str();
  bad.pop_back();
  bad.replace(bad.find(",42,"), 4, ",4x,");
  EXPECT_THROW(parseRow(bad), Exception);
  std::string unclosed = out.str();
  unclosed.pop_back();
  unclosed.pop_back(); // the message's closing quote
  EXPECT_THROW(parseRow(unclosed), Exception);
  std::string badRoute = out.str();
  badRoute.pop_back();
  badRoute.replace(badRoute.find("12>4>0"), 6, "12>x>0");
  EXPECT_THROW(parseRow(badRoute), Exception);
  const test::TemporaryDirectory dir("run_rows");
  std::ofstream((dir / "runs.csv").string()) << "not,the,header\n";
  EXPECT_THROW(readRuns((dir / "runs.csv").string()), Exception);
  EXPECT_TRUE(readRuns((dir / "missing.csv").string()).empty());
}

TEST(RunRow, SortsByStartThenMethodOrder)
{
  std::vector<RunRow> rows = {sample(2, "points"), sample(1, "points"), sample(1, "decoupled:full"),
                              sample(0, "moments")};
  sortRows(rows, {"decoupled:full", "points", "moments"});
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].startIndex, 0u);
  EXPECT_EQ(rows[1].method, "decoupled:full");
  EXPECT_EQ(rows[2].method, "points");
  EXPECT_EQ(rows[3].startIndex, 2u);
}

TEST(RunRow, FromAScore)
{
  control::RunScore s;
  s.stopReason = control::StopReason::TooFewMatches;
  s.stopMessage = "only 3 verified matches";
  s.vitvsSuccess = true;
  s.initialTranslation = 0.05;
  s.finalRotation = M_PI / 180.0;
  s.maxDeviation = 0.002;
  const RunRow r = RunRow::fromScore(3, "points", sim::Displacement{}, 1, s);
  EXPECT_EQ(r.stopReason, "too few matches");
  EXPECT_EQ(r.stopMessage, "only 3 verified matches");
  EXPECT_TRUE(r.vitvsSuccess);
  EXPECT_DOUBLE_EQ(r.initialTranslationMm, 50.0);
  EXPECT_DOUBLE_EQ(r.finalRotationDeg, 1.0);
  EXPECT_DOUBLE_EQ(r.maxDeviationMm, 2.0);
}

} // namespace
} // namespace siftvs::benchmark
