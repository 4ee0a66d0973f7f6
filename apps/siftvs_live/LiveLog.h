// siftvs_live's --log: one CSV row per frame.
#ifndef SIFTVS_APPS_LIVE_LIVELOG_H
#define SIFTVS_APPS_LIVE_LIVELOG_H

#include <fstream>
#include <string>
#include <vector>

#include <siftvs/control/IterationRecord.h>
#include <siftvs/perception/GrabberObserver.h>

#include "FrameRate.h"

namespace siftvs::live
{

/*!
  Columns: frame (1-based), time (s), keypoints, matches (before verification), inliers (returned),
  tracked (0/1), commanded (0/1), error_norm, one column per error row (the controller's names), v_x v_y v_z
  (m/s), w_x w_y w_z (rad/s, camera frame), the stage times in ms (acquire, extract, match, verify,
  features, control), path (followed, guided or full: how the frame's matches were found) and rate_hz (the frames
  per second this frame's perception and control alone allow, FrameRate::rateHz()); with a simulated robot also
  truth_x_mm truth_y_mm truth_z_mm truth_deg, the camera in the goal's camera frame by the simulator (logged
  only: nothing the loop decides reads it). A frame that gave no twist has empty error cells and a zero twist; the loop's last
  attempt, when it found the input ended, has no frame and no row.
*/
class LiveLog : public control::LoopListener
{
public:
  //! \throw siftvs::Exception IoError when \p path cannot be written.
  LiveLog(const std::string &path, const perception::GrabberObserver &observer, const FrameRate &rate,
          bool withTruth = false);
  void onStart(const control::LoopStart &start) override;
  void onIteration(const control::IterationRecord &record) override;
  void onStop(const control::LoopOutcome &outcome, const control::IterationRecord &finalState) override;

private:
  std::string m_path;
  const perception::GrabberObserver &m_observer;
  const FrameRate &m_rate; //!< added before this log to the loop, so it has seen the frame first
  std::ofstream m_out;
  std::size_t m_errorRows = 0;
  bool m_withTruth = false; //!< the truth columns (a simulated robot)
};

} // namespace siftvs::live

#endif
