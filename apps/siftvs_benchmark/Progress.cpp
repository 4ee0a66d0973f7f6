#include "Progress.h"

#include <unistd.h>

namespace siftvs::benchmark
{

// shown only on a terminal
Progress::Progress(std::size_t total, const std::vector<std::string> &methods, std::FILE *stream)
  : m_total(total), m_methods(methods), m_stream(stream), m_shown(::isatty(::fileno(stream)) != 0)
{}


// a compact duration
std::string Progress::duration(double seconds)
{
  const long s = static_cast<long>(seconds + 0.5);
  char buffer[32];
  if (s >= 3600) {
    std::snprintf(buffer, sizeof(buffer), "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  }
  else if (s >= 60) {
    std::snprintf(buffer, sizeof(buffer), "%ldm%02lds", s / 60, s % 60);
  }
  else {
    std::snprintf(buffer, sizeof(buffer), "%lds", s);
  }
  return buffer;
}


// counts, then the line
void Progress::add(const RunRow &row)
{
  ++m_done;
  m_iterations += row.iterations;
  auto &[successes, runs] = m_counts[row.method];
  successes += row.strictSuccess ? 1 : 0;
  ++runs;
  if (!m_shown) {
    return;
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  const double eta = m_done > 0 ? elapsed / static_cast<double>(m_done) * static_cast<double>(m_total - m_done) : 0.0;
  std::string line = std::to_string(m_done) + "/" + std::to_string(m_total) + " runs";
  for (const std::string &m : m_methods) {
    const auto it = m_counts.find(m);
    if (it != m_counts.end()) {
      char rate[48];
      std::snprintf(rate, sizeof(rate), " %zu/%zu (%.0f%%)", it->second.first, it->second.second,
                    100.0 * static_cast<double>(it->second.first) / static_cast<double>(it->second.second));
      line += " | " + m + rate;
    }
  }
  char rate[32];
  std::snprintf(rate, sizeof(rate), " | %.1f it/s", iterationsPerSecond());
  line += rate;
  line += " | ETA " + duration(eta);
  std::fprintf(m_stream, "\r%s\033[K", line.c_str());
  std::fflush(m_stream);
}


// iterations over the wall time so far (0 before a second has a run in it)
double Progress::iterationsPerSecond() const
{
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  return elapsed > 0.0 ? static_cast<double>(m_iterations) / elapsed : 0.0;
}


// a newline after the last redraw, then the totals
void Progress::finish()
{
  if (m_done == 0) {
    return;
  }
  if (m_shown) {
    std::fprintf(m_stream, "\n");
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  std::fprintf(m_stream, "%zu runs, %lld servo iterations in %s: %.1f iterations per second\n", m_done, m_iterations,
               duration(elapsed).c_str(), iterationsPerSecond());
  std::fflush(m_stream);
}

} // namespace siftvs::benchmark
