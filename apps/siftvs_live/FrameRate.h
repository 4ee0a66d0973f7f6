// siftvs_live's frame rate: frames per second of wall time, the per-frame cost of perception and control, and
// which path (followed, guided, full) each frame's matches took.
#ifndef SIFTVS_APPS_LIVE_FRAMERATE_H
#define SIFTVS_APPS_LIVE_FRAMERATE_H

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include <siftvs/control/IterationRecord.h>
#include <siftvs/perception/GrabberObserver.h>

namespace siftvs::live
{

/*!
  \brief A LoopListener that measures the loop as a user sees it: frames per second of wall time (from the first
  frame to the last, acquisition and any wait for the camera included) and, per frame, the time spent in
  perception and control (extract, match, verify, features, control: what the loop itself costs, ms), and counts
  the frames by path. summary() is the line the program prints at the end; rateHz() is what the log writes per
  frame. Stores at most kMaxFrames frame times (the median is of those); no allocation per frame.
*/
class FrameRate : public control::LoopListener
{
public:
  //! Frames whose cost is kept for the median (about 9 minutes at 30 frames per second).
  static constexpr std::size_t kMaxFrames = 1 << 14;

  //! \p observer says whether the input has ended (its last attempt is no frame).
  explicit FrameRate(const perception::GrabberObserver &observer);
  void onStart(const control::LoopStart &start) override;
  void onIteration(const control::IterationRecord &record) override;

  //! Frames per second of wall time over the frames so far (0 before the second frame).
  double framesPerSecond() const;
  //! Median perception and control time per frame, ms (0 before the first frame).
  double medianCostMs() const;
  //! Frames per second the last frame's perception and control alone would allow (1000 / its cost in ms).
  double rateHz() const { return m_lastCostMs > 0.0 ? 1000.0 / m_lastCostMs : 0.0; }
  //! "N frames, F frames per second; perception and control M ms a frame (median); followed a, guided b, full c".
  std::string summary() const;

private:
  using Clock = std::chrono::steady_clock;
  const perception::GrabberObserver &m_observer;
  std::vector<double> m_costMs; //!< per frame, reserved to kMaxFrames
  std::size_t m_frames = 0;
  std::size_t m_followed = 0;
  std::size_t m_guided = 0;
  std::size_t m_full = 0;
  double m_lastCostMs = 0.0;
  Clock::time_point m_first;
  Clock::time_point m_last;
};

} // namespace siftvs::live

#endif
