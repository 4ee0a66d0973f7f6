#include "FrameRate.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace siftvs::live
{

// the storage of every frame's cost, once
FrameRate::FrameRate(const perception::GrabberObserver &observer) : m_observer(observer)
{
  m_costMs.reserve(kMaxFrames);
}


// a new run: nothing counted
void FrameRate::onStart(const control::LoopStart &)
{
  m_costMs.clear();
  m_frames = m_followed = m_guided = m_full = 0;
  m_lastCostMs = 0.0;
}


// the frame's wall time, its cost and its path; the loop's last attempt at an ended input is no frame
void FrameRate::onIteration(const control::IterationRecord &r)
{
  if (m_observer.ended()) {
    return;
  }
  const Clock::time_point now = Clock::now();
  if (m_frames == 0) {
    m_first = now;
  }
  m_last = now;
  ++m_frames;
  const control::StageTimes &t = r.times;
  m_lastCostMs = t.extract + t.match + t.verify + t.features + t.control;
  if (m_costMs.size() < kMaxFrames) {
    m_costMs.push_back(m_lastCostMs);
  }
  const char *path = r.observation.path;
  m_followed += std::strcmp(path, "followed") == 0 ? 1 : 0;
  m_guided += std::strcmp(path, "guided") == 0 ? 1 : 0;
  m_full += std::strcmp(path, "full") == 0 ? 1 : 0;
}


// frames after the first over the time since it
double FrameRate::framesPerSecond() const
{
  const double seconds = std::chrono::duration<double>(m_last - m_first).count();
  return m_frames >= 2 && seconds > 0.0 ? static_cast<double>(m_frames - 1) / seconds : 0.0;
}


// of a copy: the summary is printed once
double FrameRate::medianCostMs() const
{
  if (m_costMs.empty()) {
    return 0.0;
  }
  std::vector<double> v = m_costMs;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}


// one line for the end of the run
std::string FrameRate::summary() const
{
  char line[256];
  std::snprintf(line, sizeof(line),
                "%zu frames, %.1f frames per second; perception and control %.2f ms a frame (median); followed %zu, "
                "guided %zu, full %zu",
                m_frames, framesPerSecond(), medianCostMs(), m_followed, m_guided, m_full);
  return line;
}

} // namespace siftvs::live
