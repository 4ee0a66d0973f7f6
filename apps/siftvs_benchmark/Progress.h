// The benchmark's progress line on a terminal: runs done, successes per method, iterations per second, ETA.
#ifndef SIFTVS_APPS_BENCHMARK_PROGRESS_H
#define SIFTVS_APPS_BENCHMARK_PROGRESS_H

#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "RunRow.h"

namespace siftvs::benchmark
{

/*!
  \brief Redraws one status line on \p stream after every run when it is a terminal, and says
  nothing else until finish() (logs and CI stay clean), which writes one line of totals in any case: runs,
  servo iterations and iterations per second of wall time (every worker together). Not thread-safe: the
  caller serialises calls.
*/
class Progress
{
public:
  //! \p total runs to do in this session, \p methods in display order, written to \p stream (stderr).
  Progress(std::size_t total, const std::vector<std::string> &methods, std::FILE *stream = stderr);

  //! One run done.
  void add(const RunRow &row);
  //! Ends the line and writes the totals (once, at the end; nothing when no run was done).
  void finish();
  //! Servo iterations per second of wall time since construction, over the runs added so far.
  double iterationsPerSecond() const;
  //! True when the line is shown.
  bool shown() const { return m_shown; }

  //! "1h02m", "12m05s", "40s".
  static std::string duration(double seconds);

private:
  std::size_t m_total;
  std::size_t m_done = 0;
  long long m_iterations = 0; //!< servo iterations of the runs done
  std::vector<std::string> m_methods;
  std::map<std::string, std::pair<std::size_t, std::size_t>> m_counts; // successes, runs
  std::FILE *m_stream;
  bool m_shown;
  std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
};

} // namespace siftvs::benchmark

#endif
