#include "Aggregate.h"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>

#include <siftvs/experiments/RunSummary.h>

#include "Statistics.h"

namespace siftvs::benchmark
{
namespace
{

// what the strict and CNS criteria are, as text
const char *kStrict = "final translation < 0.5 mm and rotation < 0.5 deg (ground truth) within the iteration limit";
const char *kCns = "final translation < 10 % of the initial distance and rotation < 10 deg (CNS)";
const char *kVitvs =
    "final translation and rotation each < 10 % of their initial values, or < 1 cm and < 1 deg (ViT-VS)";
constexpr std::size_t kStopsListed = 10; // per method in results.md (results.json has them all)


// the rows of one method
std::vector<const RunRow *> rowsOf(const std::vector<RunRow> &rows, const std::string &method)
{
  std::vector<const RunRow *> out;
  for (const RunRow &r : rows) {
    if (r.method == method) {
      out.push_back(&r);
    }
  }
  return out;
}


// a field over the strict successes
template <typename F>
std::vector<double> overSuccesses(const std::vector<const RunRow *> &rows, F field)
{
  std::vector<double> values;
  for (const RunRow *r : rows) {
    if (r->strictSuccess) {
      values.push_back(field(*r));
    }
  }
  return values;
}


// largest value, 0 for none
double worst(const std::vector<double> &values)
{
  return values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
}


// the strictly solved starts
std::set<std::size_t> solved(const std::vector<const RunRow *> &rows)
{
  std::set<std::size_t> s;
  for (const RunRow *r : rows) {
    if (r->strictSuccess) {
      s.insert(r->startIndex);
    }
  }
  return s;
}


// starts both methods ran
std::set<std::size_t> ran(const std::vector<const RunRow *> &rows)
{
  std::set<std::size_t> s;
  for (const RunRow *r : rows) {
    s.insert(r->startIndex);
  }
  return s;
}


// the third of the initial rotations a run belongs to
std::size_t thirdOf(double rotationDeg, const std::array<double, 2> &edges)
{
  return rotationDeg < edges[0] ? 0 : rotationDeg < edges[1] ? 1 : 2;
}


// the summary of one method, without the pairing
MethodSummary summarizeOne(const std::vector<const RunRow *> &rows, const std::string &method,
                           const std::array<double, 2> &edges)
{
  MethodSummary s;
  s.method = method;
  s.n = rows.size();
  s.thirdEdgesDeg = edges;
  for (const RunRow *r : rows) {
    s.strictSuccesses += r->strictSuccess ? 1 : 0;
    s.cnsSuccesses += r->cnsSuccess ? 1 : 0;
    s.vitvsSuccesses += r->vitvsSuccess ? 1 : 0;
    ++s.stopReasons[r->stopReason];
    ThirdSummary &third = s.thirds[thirdOf(r->initialRotationDeg, edges)];
    ++third.n;
    third.strictSuccesses += r->strictSuccess ? 1 : 0;
    third.cnsSuccesses += r->cnsSuccess ? 1 : 0;
    third.vitvsSuccesses += r->vitvsSuccess ? 1 : 0;
    if (r->stopReason != control::toString(control::StopReason::Settled)) {
      s.unsettled.push_back({r->startIndex, r->stopReason, r->stopMessage});
    }
  }
  s.strictCi = wilsonInterval(s.strictSuccesses, s.n);
  s.cnsCi = wilsonInterval(s.cnsSuccesses, s.n);
  s.vitvsCi = wilsonInterval(s.vitvsSuccesses, s.n);
  auto iterations = overSuccesses(rows, [](const RunRow &r) { return static_cast<double>(r.iterationsToConverge); });
  s.medianIterations = quantile(iterations, 0.5);
  s.p90Iterations = quantile(iterations, 0.9);
  auto t = overSuccesses(rows, [](const RunRow &r) { return r.finalTranslationMm; });
  s.worstFinalTMm = worst(t);
  s.medianFinalTMm = quantile(t, 0.5);
  auto a = overSuccesses(rows, [](const RunRow &r) { return r.finalRotationDeg; });
  s.worstFinalRDeg = worst(a);
  s.medianFinalRDeg = quantile(a, 0.5);
  auto path = overSuccesses(rows, [](const RunRow &r) { return r.pathRatio; });
  s.medianPathRatio = quantile(path, 0.5);
  s.p90PathRatio = quantile(path, 0.9);
  auto deviation = overSuccesses(rows, [](const RunRow &r) { return r.maxDeviationMm; });
  s.worstDeviationMm = worst(deviation);
  s.medianDeviationMm = quantile(deviation, 0.5);
  std::vector<double> times;
  const auto median = [&](double control::StageTimes::*stage) {
    times.clear();
    for (const RunRow *r : rows) {
      if (r->iterations > 0) { // a run that never observed has no times, not zero times
        times.push_back(r->medianTimes.*stage);
      }
    }
    return quantile(times, 0.5);
  };
  s.medianTimes = {median(&control::StageTimes::render),   median(&control::StageTimes::extract),
                   median(&control::StageTimes::match),    median(&control::StageTimes::verify),
                   median(&control::StageTimes::features), median(&control::StageTimes::control)};
  return s;
}


// k / n, 0 for none
double rate(std::size_t k, std::size_t n) { return n ? static_cast<double>(k) / static_cast<double>(n) : 0.0; }


// "0.93 [0.88, 0.96]"
std::string rateText(std::size_t k, std::size_t n, const std::pair<double, double> &ci)
{
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "%zu/%zu = %.2f [%.2f, %.2f]", k, n,
                n ? static_cast<double>(k) / static_cast<double>(n) : 0.0, ci.first, ci.second);
  return buffer;
}


// a number with a fixed count of decimals
std::string fixed(double v, int decimals)
{
  char buffer[48];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, v);
  return buffer;
}


// "settled 140, too few matches 10"
std::string reasonsText(const std::map<std::string, std::size_t> &reasons)
{
  std::string text;
  for (const auto &[reason, count] : reasons) {
    text += (text.empty() ? "" : ", ") + reason + " " + std::to_string(count);
  }
  return text;
}


// "3, 17, 42" (at most 12, then "... (N)")
std::string startsText(const std::vector<std::size_t> &starts)
{
  if (starts.empty()) {
    return "none";
  }
  std::string text;
  for (std::size_t k = 0; k < starts.size() && k < 12; ++k) {
    text += (k ? ", " : "") + std::to_string(starts[k]);
  }
  if (starts.size() > 12) {
    text += ", ... (" + std::to_string(starts.size()) + ")";
  }
  return text;
}

} // namespace


// tertiles of the distinct starts' initial rotations
std::array<double, 2> rotationThirds(const std::vector<RunRow> &rows)
{
  std::map<std::size_t, double> byStart;
  for (const RunRow &r : rows) {
    byStart.emplace(r.startIndex, r.initialRotationDeg);
  }
  std::vector<double> rotations;
  for (const auto &[start, rotation] : byStart) {
    rotations.push_back(rotation);
  }
  if (rotations.empty()) {
    return {0.0, 0.0};
  }
  std::vector<double> copy = rotations;
  const double first = quantile(copy, 1.0 / 3.0);
  copy = rotations;
  return {first, quantile(copy, 2.0 / 3.0)};
}


// every method, then the pairing against the reference where it ran
std::vector<MethodSummary> summarize(const std::vector<RunRow> &rows, const std::vector<std::string> &methods)
{
  std::vector<MethodSummary> summaries;
  const std::array<double, 2> edges = rotationThirds(rows);
  const std::vector<const RunRow *> reference = rowsOf(rows, kReferenceMethod);
  const std::set<std::size_t> referenceSolved = solved(reference), referenceRan = ran(reference);
  for (const std::string &method : methods) {
    const std::vector<const RunRow *> mine = rowsOf(rows, method);
    MethodSummary s = summarizeOne(mine, method, edges);
    if (!reference.empty() && method != kReferenceMethod) {
      s.paired = true;
      const std::set<std::size_t> mineSolved = solved(mine), mineRan = ran(mine);
      for (std::size_t k : mineSolved) {
        if (referenceRan.count(k) != 0 && referenceSolved.count(k) == 0) {
          s.onlyThis.push_back(k);
        }
      }
      for (std::size_t k : referenceSolved) {
        if (mineRan.count(k) != 0 && mineSolved.count(k) == 0) {
          s.onlyReference.push_back(k);
        }
      }
    }
    summaries.push_back(std::move(s));
  }
  return summaries;
}


// results.json
nlohmann::json resultsJson(const std::vector<MethodSummary> &summaries, const nlohmann::json &protocol)
{
  nlohmann::json methods = nlohmann::json::object();
  for (const MethodSummary &s : summaries) {
    nlohmann::json m = {{"n", s.n},
                        {"strict_successes", s.strictSuccesses},
                        {"strict_rate", rate(s.strictSuccesses, s.n)},
                        {"strict_ci95", {s.strictCi.first, s.strictCi.second}},
                        {"cns_successes", s.cnsSuccesses},
                        {"cns_rate", rate(s.cnsSuccesses, s.n)},
                        {"cns_ci95", {s.cnsCi.first, s.cnsCi.second}},
                        {"vitvs_successes", s.vitvsSuccesses},
                        {"vitvs_rate", rate(s.vitvsSuccesses, s.n)},
                        {"vitvs_ci95", {s.vitvsCi.first, s.vitvsCi.second}},
                        {"median_iterations", s.medianIterations},
                        {"p90_iterations", s.p90Iterations},
                        {"median_final_t_mm", s.medianFinalTMm},
                        {"worst_final_t_mm", s.worstFinalTMm},
                        {"median_final_r_deg", s.medianFinalRDeg},
                        {"worst_final_r_deg", s.worstFinalRDeg},
                        {"median_path_ratio", s.medianPathRatio},
                        {"p90_path_ratio", s.p90PathRatio},
                        {"median_max_deviation_mm", s.medianDeviationMm},
                        {"worst_max_deviation_mm", s.worstDeviationMm},
                        {"stop_reasons", s.stopReasons},
                        {"median_times_ms", experiments::stageTimesJson(s.medianTimes)}};
    nlohmann::json thirds = nlohmann::json::array();
    for (const ThirdSummary &third : s.thirds) {
      thirds.push_back({{"n", third.n},
                        {"strict_successes", third.strictSuccesses},
                        {"cns_successes", third.cnsSuccesses},
                        {"vitvs_successes", third.vitvsSuccesses}});
    }
    m["by_initial_rotation_third"] = {{"edges_deg", s.thirdEdgesDeg}, {"thirds", thirds}};
    nlohmann::json stops = nlohmann::json::array();
    for (const StopRecord &stop : s.unsettled) {
      stops.push_back({{"start", stop.start}, {"stop_reason", stop.reason}, {"stop_message", stop.message}});
    }
    m["unsettled"] = stops;
    if (s.paired) {
      m["paired_with"] = kReferenceMethod;
      m["solved_only_by_this"] = s.onlyThis;
      m["solved_only_by_reference"] = s.onlyReference;
    }
    methods[s.method] = m;
  }
  return {{"protocol", protocol},
          {"scoring",
           {{"strict", kStrict},
            {"cns", kCns},
            {"vitvs", kVitvs},
            {"over_successes", "iterations, residuals, path ratios and deviations are over strict successes"},
            {"interval", "Wilson score, 95 %"}}},
          {"methods", methods}};
}


namespace
{

// results.md's main table: one row per method
void writeMethodTable(std::ostringstream &md, const std::vector<MethodSummary> &summaries)
{
  md << "| method | strict success | CNS success | ViT-VS success | iterations median / p90 | final mm median / "
        "worst | final deg median / worst | path ratio median / p90 | deviation mm median / worst | stop reasons | "
        "ms per iteration (render, extract, match, verify, features, control) |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const MethodSummary &s : summaries) {
    const control::StageTimes &t = s.medianTimes;
    md << "| " << s.method << " | " << rateText(s.strictSuccesses, s.n, s.strictCi) << " | "
       << rateText(s.cnsSuccesses, s.n, s.cnsCi) << " | " << rateText(s.vitvsSuccesses, s.n, s.vitvsCi) << " | "
       << fixed(s.medianIterations, 0) << " / " << fixed(s.p90Iterations, 0) << " | " << fixed(s.medianFinalTMm, 2)
       << " / " << fixed(s.worstFinalTMm, 2) << " | " << fixed(s.medianFinalRDeg, 2) << " / "
       << fixed(s.worstFinalRDeg, 2) << " | " << fixed(s.medianPathRatio, 2) << " / " << fixed(s.p90PathRatio, 2)
       << " | " << fixed(s.medianDeviationMm, 1) << " / " << fixed(s.worstDeviationMm, 1) << " | "
       << reasonsText(s.stopReasons) << " | " << fixed(t.render, 1) << ", " << fixed(t.extract, 1) << ", "
       << fixed(t.match, 1) << ", " << fixed(t.verify, 1) << ", " << fixed(t.features, 1) << ", " << fixed(t.control, 1)
       << " |\n";
  }
}


// successes by thirds of the initial rotation, as CNS reports them
void writeThirdsTable(std::ostringstream &md, const std::vector<MethodSummary> &summaries)
{
  if (summaries.empty()) {
    return;
  }
  const std::array<double, 2> &e = summaries.front().thirdEdgesDeg;
  md << "\nBy initial rotation, in thirds of the starts (below " << fixed(e[0], 1) << " deg, up to " << fixed(e[1], 1)
     << " deg, above), successes strict / CNS / ViT-VS of the runs in each:\n\n";
  md << "| method | first third | second third | last third |\n|---|---|---|---|\n";
  for (const MethodSummary &s : summaries) {
    md << "| " << s.method;
    for (const ThirdSummary &third : s.thirds) {
      md << " | " << third.strictSuccesses << " / " << third.cnsSuccesses << " / " << third.vitvsSuccesses << " of "
         << third.n;
    }
    md << " |\n";
  }
}


// the first runs of each method that did not settle, with the loop's message
void writeStopsTable(std::ostringstream &md, const std::vector<MethodSummary> &summaries)
{
  const bool anyStops =
      std::any_of(summaries.begin(), summaries.end(), [](const MethodSummary &s) { return !s.unsettled.empty(); });
  if (!anyStops) {
    return;
  }
  md << "\nRuns that did not settle, and why (at most " << kStopsListed << " per method here; results.json lists "
     << "them all):\n\n| method | start | stop reason | message |\n|---|---|---|---|\n";
  for (const MethodSummary &s : summaries) {
    for (std::size_t k = 0; k < s.unsettled.size() && k < kStopsListed; ++k) {
      const StopRecord &stop = s.unsettled[k];
      std::string message = stop.message;
      std::replace(message.begin(), message.end(), '|', '/'); // a table cell
      md << "| " << s.method << " | " << stop.start << " | " << stop.reason << " | " << message << " |\n";
    }
  }
}


// the starts each method solves and the reference method does not, and the reverse
void writePairedTable(std::ostringstream &md, const std::vector<MethodSummary> &summaries)
{
  const bool anyPaired =
      std::any_of(summaries.begin(), summaries.end(), [](const MethodSummary &s) { return s.paired; });
  if (!anyPaired) {
    return;
  }
  md << "\nPaired with `" << kReferenceMethod << "` on the same starts (strict):\n\n";
  md << "| method | solved only by it | solved only by " << kReferenceMethod << " |\n|---|---|---|\n";
  for (const MethodSummary &s : summaries) {
    if (s.paired) {
      md << "| " << s.method << " | " << startsText(s.onlyThis) << " | " << startsText(s.onlyReference) << " |\n";
    }
  }
}

} // namespace


// results.md
std::string resultsMarkdown(const std::vector<MethodSummary> &summaries, const nlohmann::json &protocol)
{
  std::ostringstream md;
  md << "# siftvs_benchmark results\n\n";
  md << "Protocol: `" << protocol.dump() << "`\n\n";
  md << "Scoring: **strict**: " << kStrict << "; **CNS**: " << kCns << "; **ViT-VS**: " << kVitvs
     << ". Rates with their Wilson 95 % interval; iterations (to converge), residuals, path ratios and "
        "deviations from the straight line are over strict successes.\n\n";
  writeMethodTable(md, summaries);
  writeThirdsTable(md, summaries);
  writeStopsTable(md, summaries);
  writePairedTable(md, summaries);
  return md.str();
}

} // namespace siftvs::benchmark
