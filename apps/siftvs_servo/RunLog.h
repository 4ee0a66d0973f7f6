// What one siftvs_servo run writes: log.csv (one row per iteration) and summary.json.
#ifndef SIFTVS_APPS_SERVO_RUNLOG_H
#define SIFTVS_APPS_SERVO_RUNLOG_H

#include <array>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <visp3/core/vpColVector.h>

namespace siftvs::servo
{

//! Per-stage wall-clock times of one iteration, ms.
struct StageTimes
{
  double render = 0.0;   //!< rendering the camera image
  double sift = 0.0;     //!< SIFT extraction on the current image
  double match = 0.0;    //!< descriptor matching and geometric verification
  double features = 0.0; //!< visual features and interaction matrix
  double control = 0.0;  //!< control law and robot command
};

//! One row of log.csv.
struct IterationRecord
{
  int iteration = 0;
  double time = 0.0;                     //!< simulated time, s
  std::size_t matches = 0;               //!< correspondences after the ratio and mutual checks
  std::size_t inliers = 0;               //!< correspondences after geometric verification (used)
  vpColVector error;                     //!< feature error (any length)
  vpColVector twist = vpColVector(6, 0); //!< commanded camera twist (m/s, rad/s)
  std::array<double, 3> t_mm{};          //!< camera position in the reference camera frame, mm
  std::array<double, 3> thetau_deg{};    //!< camera rotation (theta u) in the reference camera frame, deg
  StageTimes times;
};

/*!
  Writes log.csv as the run goes (flushed every row, so a crash keeps what was done) and collects
  what summary.json needs. Columns (docs/figures.md): iteration,time_s,matches,inliers,
  feature_error_norm,e1..e6,vx,vy,vz,wx,wy,wz,tx_mm,ty_mm,tz_mm,rx_deg,ry_deg,rz_deg,
  t_render_ms,t_sift_ms,t_match_ms,t_features_ms,t_control_ms. e1..e6 are empty where the
  error has fewer rows, or more than six (point IBVS).
*/
class RunLog
{
public:
  //! Opens DIR/log.csv. \throw siftvs::Exception IoError.
  explicit RunLog(const std::string &directory);

  //! Appends one row.
  void add(const IterationRecord &record);

  /*!
    Writes DIR/summary.json with the outcome, the task-error statistics over the rows, the path
    length ratio, the mean number of matches and the median stage times.
    \param config echo of the run's settings; \param featureNames names of e1...
  */
  void writeSummary(bool converged, const std::string &stopReason, const nlohmann::json &config,
                    const std::vector<std::string> &featureNames) const;

private:
  //! What summary.json needs of a row (no vectors: nothing to copy but numbers).
  struct SummaryRow
  {
    int iteration = 0;
    std::size_t inliers = 0;
    std::array<double, 3> t_mm{};
    std::array<double, 3> thetau_deg{};
    StageTimes times;
  };

  std::string m_directory;
  std::ofstream m_csv;
  std::vector<SummaryRow> m_records;
};

} // namespace siftvs::servo

#endif
