/*!
  \file CsvLog.h
  \brief log.csv: one row per iteration of a run, written as it goes.
*/
#ifndef SIFTVS_EXPERIMENTS_CSVLOG_H
#define SIFTVS_EXPERIMENTS_CSVLOG_H

#include <fstream>
#include <string>

#include <siftvs/control/IterationRecord.h>

namespace siftvs::experiments
{

/*!
  \brief A LoopListener writing DIR/log.csv, flushed every row so that a crash keeps what was done.

  Columns (docs/figures.md): iteration, time_s, keypoints, matches, inliers, tracked,
  feature_error_norm, e1..e6, vx, vy, vz, wx, wy, wz, tx_mm, ty_mm, tz_mm, rx_deg, ry_deg, rz_deg,
  t_render_ms, t_extract_ms, t_match_ms, t_verify_ms, t_features_ms, t_control_ms, path (how the
  observation's matches were found: followed, guided, full; empty where not applicable). e1..e6 are empty
  where the error has fewer rows, or more than six (point IBVS); the pose columns (ground truth:
  camera in the desired camera frame, translation and theta u) are empty without ground truth. The
  last row is the final state (pose only) when the last command moved the camera.
*/
class CsvLog : public control::LoopListener
{
public:
  //! Opens DIR/log.csv (the directory must exist). \throw siftvs::Exception IoError.
  explicit CsvLog(const std::string &directory);

  void onIteration(const control::IterationRecord &record) override;
  void onStop(const control::LoopOutcome &outcome, const control::IterationRecord &finalState) override;

private:
  //! One row.
  void write(const control::IterationRecord &record);

  std::ofstream m_csv;
  int m_lastIteration = -1;
};

} // namespace siftvs::experiments

#endif
