#include <siftvs/experiments/CsvLog.h>

#include <cmath>
#include <iomanip>

#include <siftvs/Exception.h>

#include "Numeric.h"

namespace siftvs::experiments
{
namespace
{

constexpr double kRadToDeg = detail::kDegPerRad;

} // namespace


// opens the file and writes the header
CsvLog::CsvLog(const std::string &directory) : m_csv(directory + "/log.csv")
{
  if (!m_csv) {
    throw Exception(Exception::Code::IoError, "cannot write " + directory + "/log.csv");
  }
  m_csv << "iteration,time_s,keypoints,matches,inliers,tracked,feature_error_norm,e1,e2,e3,e4,e5,e6,"
           "vx,vy,vz,wx,wy,wz,tx_mm,ty_mm,tz_mm,rx_deg,ry_deg,rz_deg,"
           "t_render_ms,t_extract_ms,t_match_ms,t_verify_ms,t_features_ms,t_control_ms,path\n";
  m_csv << std::setprecision(9);
}


// every iteration
void CsvLog::onIteration(const control::IterationRecord &record) { write(record); }


// the final pose, when the last command moved the camera
void CsvLog::onStop(const control::LoopOutcome &, const control::IterationRecord &finalState)
{
  if (finalState.iteration > m_lastIteration) {
    write(finalState);
  }
}


// one row, flushed
void CsvLog::write(const control::IterationRecord &r)
{
  const control::ObservationStats &o = r.observation;
  m_csv << r.iteration << ',' << r.time << ',' << o.keypoints << ',' << o.matches << ',' << o.inliers << ','
        << (o.tracked ? 1 : 0) << ',';
  const vpColVector *e = r.error;
  m_csv << (e != nullptr && e->size() > 0 ? e->frobeniusNorm() : 0.0);
  for (unsigned int i = 0; i < 6; ++i) {
    m_csv << ',';
    if (e != nullptr && e->size() <= 6 && i < e->size()) {
      m_csv << (*e)[i];
    }
  }
  for (unsigned int i = 0; i < 6; ++i) {
    m_csv << ',' << r.twist[i];
  }
  for (double t : r.translation) {
    m_csv << ',';
    if (r.hasGroundTruth) {
      m_csv << 1e3 * t;
    }
  }
  for (double a : r.thetaU) {
    m_csv << ',';
    if (r.hasGroundTruth) {
      m_csv << a * kRadToDeg;
    }
  }
  const control::StageTimes &t = r.times;
  m_csv << ',' << t.render << ',' << t.extract << ',' << t.match << ',' << t.verify << ',' << t.features << ','
        << t.control << ',' << o.path << '\n';
  m_csv.flush();
  m_lastIteration = r.iteration;
}

} // namespace siftvs::experiments
