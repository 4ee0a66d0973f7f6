#include "RunRow.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

#include <siftvs/Exception.h>

#include "Numeric.h"

namespace siftvs::benchmark
{
namespace
{

constexpr double kRadToDeg = detail::kDegPerRad;
constexpr std::size_t kColumns = 32;

// a double that reads back bit for bit
std::string exact(double v)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}


// "text" with its quotes doubled and line breaks as blanks
std::string quoted(const std::string &text)
{
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') {
      out += "\"\"";
    }
    else {
      out += (c == '\n' || c == '\r') ? ' ' : c;
    }
  }
  return out + '"';
}


// the inverse of quoted(); an unquoted cell as it is
std::string unquoted(const std::string &cell)
{
  if (cell.size() < 2 || cell.front() != '"' || cell.back() != '"') {
    if (!cell.empty() && cell.front() == '"') {
      throw Exception(Exception::Code::InvalidArgument, "runs.csv: column stop_message has an unclosed quote");
    }
    return cell;
  }
  std::string out;
  for (std::size_t k = 1; k + 1 < cell.size(); ++k) {
    out += cell[k];
    if (cell[k] == '"') {
      if (cell[k + 1] != '"' || k + 2 >= cell.size()) {
        throw Exception(Exception::Code::InvalidArgument, "runs.csv: column stop_message has a lone quote");
      }
      ++k;
    }
  }
  return out;
}


// the first kColumns - 1 comma-separated cells, then the rest of the line (the quoted message)
std::vector<std::string> cellsOf(const std::string &line)
{
  std::vector<std::string> cells;
  std::size_t from = 0;
  while (cells.size() + 1 < kColumns) {
    const std::size_t comma = line.find(',', from);
    if (comma == std::string::npos) {
      break;
    }
    cells.push_back(line.substr(from, comma - from));
    from = comma + 1;
  }
  cells.push_back(line.substr(std::min(from, line.size())));
  return cells;
}


// a number cell
double number(const std::string &cell, const char *column)
{
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(cell, &used);
  }
  catch (const std::exception &) {
    used = 0;
  }
  if (used != cell.size() || cell.empty()) {
    throw Exception(Exception::Code::InvalidArgument,
                    std::string("runs.csv: column ") + column + " is not a number: '" + cell + "'");
  }
  return v;
}


// a whole-number cell
long integer(const std::string &cell, const char *column)
{
  const double v = number(cell, column);
  if (v != std::floor(v)) {
    throw Exception(Exception::Code::InvalidArgument, std::string("runs.csv: column ") + column + " is not an integer");
  }
  return static_cast<long>(v);
}


// a route or hand-over cell: digits and its separators only (no comma, no quote)
const std::string &routeCell(const std::string &cell, const char *column)
{
  if (cell.find_first_not_of("0123456789>;-") != std::string::npos) {
    throw Exception(Exception::Code::InvalidArgument,
                    std::string("runs.csv: column ") + column + " is not a route: '" + cell + "'");
  }
  return cell;
}

} // namespace


// the row of a scored run, in the file's units
RunRow RunRow::fromScore(std::size_t index, const std::string &method, const sim::Displacement &start,
                         unsigned int redraws, const control::RunScore &s)
{
  RunRow r;
  r.startIndex = index;
  r.method = method;
  r.start = start;
  r.strictSuccess = s.strictSuccess;
  r.cnsSuccess = s.cnsSuccess;
  r.vitvsSuccess = s.vitvsSuccess;
  r.stopReason = control::toString(s.stopReason);
  r.stopMessage = s.stopMessage;
  r.iterations = s.iterations;
  r.finalTranslationMm = 1e3 * s.finalTranslation;
  r.finalRotationDeg = s.finalRotation * kRadToDeg;
  r.pathRatio = s.pathRatio;
  r.iterationsToConverge = s.iterationsToConverge;
  r.initialTranslationMm = 1e3 * s.initialTranslation;
  r.initialRotationDeg = s.initialRotation * kRadToDeg;
  r.maxDeviationMm = 1e3 * s.maxDeviation;
  r.maxDistanceMm = 1e3 * s.maxDistance;
  r.meanMatches = s.meanInliers;
  r.redraws = redraws;
  r.medianTimes = s.medianTimes;
  return r;
}


// the columns the issue names first, then the rest, times last
std::string runsHeader()
{
  return "start_index,method,dx_mm,dy_mm,dz_mm,rx_deg,ry_deg,rz_deg,strict_success,cns_success,vitvs_success,"
         "stop_reason,iterations,final_t_mm,final_r_deg,path_ratio,iterations_to_converge,initial_t_mm,initial_r_deg,"
         "max_deviation_mm,max_distance_mm,mean_matches,redraws,t_render_ms,t_extract_ms,t_match_ms,t_verify_ms,"
         "t_features_ms,t_control_ms,route,hand_overs,stop_message";
}


// one line
void writeRow(std::ostream &out, const RunRow &r)
{
  const sim::Displacement &d = r.start;
  const control::StageTimes &t = r.medianTimes;
  out << r.startIndex << ',' << r.method << ',' << exact(d.dx_mm) << ',' << exact(d.dy_mm) << ',' << exact(d.dz_mm)
      << ',' << exact(d.rx_deg) << ',' << exact(d.ry_deg) << ',' << exact(d.rz_deg) << ',' << (r.strictSuccess ? 1 : 0)
      << ',' << (r.cnsSuccess ? 1 : 0) << ',' << (r.vitvsSuccess ? 1 : 0) << ',' << r.stopReason << ',' << r.iterations
      << ',' << exact(r.finalTranslationMm) << ',' << exact(r.finalRotationDeg) << ',' << exact(r.pathRatio) << ','
      << r.iterationsToConverge << ',' << exact(r.initialTranslationMm) << ',' << exact(r.initialRotationDeg) << ','
      << exact(r.maxDeviationMm) << ',' << exact(r.maxDistanceMm) << ',' << exact(r.meanMatches) << ',' << r.redraws
      << ',' << exact(t.render) << ',' << exact(t.extract) << ',' << exact(t.match) << ',' << exact(t.verify) << ','
      << exact(t.features) << ',' << exact(t.control) << ',' << r.route << ',' << r.handOvers << ','
      << quoted(r.stopMessage) << '\n';
}


// the inverse of writeRow
RunRow parseRow(const std::string &line)
{
  const std::vector<std::string> c = cellsOf(line);
  if (c.size() != kColumns) {
    throw Exception(Exception::Code::InvalidArgument,
                    "runs.csv: " + std::to_string(c.size()) + " columns, " + std::to_string(kColumns) + " expected");
  }
  RunRow r;
  r.startIndex = static_cast<std::size_t>(integer(c[0], "start_index"));
  r.method = c[1];
  r.start = sim::Displacement{number(c[2], "dx_mm"),  number(c[3], "dy_mm"),  number(c[4], "dz_mm"),
                              number(c[5], "rx_deg"), number(c[6], "ry_deg"), number(c[7], "rz_deg")};
  r.strictSuccess = integer(c[8], "strict_success") != 0;
  r.cnsSuccess = integer(c[9], "cns_success") != 0;
  r.vitvsSuccess = integer(c[10], "vitvs_success") != 0;
  r.stopReason = c[11];
  r.iterations = static_cast<int>(integer(c[12], "iterations"));
  r.finalTranslationMm = number(c[13], "final_t_mm");
  r.finalRotationDeg = number(c[14], "final_r_deg");
  r.pathRatio = number(c[15], "path_ratio");
  r.iterationsToConverge = static_cast<int>(integer(c[16], "iterations_to_converge"));
  r.initialTranslationMm = number(c[17], "initial_t_mm");
  r.initialRotationDeg = number(c[18], "initial_r_deg");
  r.maxDeviationMm = number(c[19], "max_deviation_mm");
  r.maxDistanceMm = number(c[20], "max_distance_mm");
  r.meanMatches = number(c[21], "mean_matches");
  r.redraws = static_cast<unsigned int>(integer(c[22], "redraws"));
  r.medianTimes = {number(c[23], "t_render_ms"), number(c[24], "t_extract_ms"),  number(c[25], "t_match_ms"),
                   number(c[26], "t_verify_ms"), number(c[27], "t_features_ms"), number(c[28], "t_control_ms")};
  r.route = routeCell(c[29], "route");
  r.handOvers = routeCell(c[30], "hand_overs");
  r.stopMessage = unquoted(c[31]);
  return r;
}


// every row of an existing file
std::vector<RunRow> readRuns(const std::string &path, bool dropCutLastRow)
{
  std::vector<RunRow> rows;
  std::ifstream in(path);
  if (!in) {
    return rows;
  }
  std::string line;
  if (!std::getline(in, line)) {
    return rows; // created, nothing written yet
  }
  if (line != runsHeader()) {
    throw Exception(Exception::Code::InvalidArgument, path + ": not a siftvs_benchmark runs.csv (header differs)");
  }
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) {
      continue;
    }
    if (dropCutLastRow && in.eof()) { // getline hit the end before a newline: the row was cut short
      break;
    }
    try {
      rows.push_back(parseRow(line));
    }
    catch (const Exception &e) {
      throw Exception(Exception::Code::InvalidArgument, path + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  return rows;
}


// by start, then method order
void sortRows(std::vector<RunRow> &rows, const std::vector<std::string> &methods)
{
  const auto rank = [&](const std::string &m) {
    return static_cast<std::size_t>(std::find(methods.begin(), methods.end(), m) - methods.begin());
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const RunRow &a, const RunRow &b) {
    return a.startIndex != b.startIndex ? a.startIndex < b.startIndex : rank(a.method) < rank(b.method);
  });
}

} // namespace siftvs::benchmark
