#include "LiveLog.h"

#include <cmath>
#include <iomanip>

#include <siftvs/Exception.h>

namespace siftvs::live
{

// the file opened at once, so a bad path fails before the robot moves
LiveLog::LiveLog(const std::string &path, const perception::GrabberObserver &observer, const FrameRate &rate,
                 bool withTruth)
  : m_path(path), m_observer(observer), m_rate(rate), m_out(path), m_withTruth(withTruth)
{
  if (!m_out) {
    throw Exception(Exception::Code::IoError, "cannot write --log " + path);
  }
  m_out << std::setprecision(9);
}


// the header, with the controller's error names
void LiveLog::onStart(const control::LoopStart &start)
{
  m_errorRows = start.featureNames.size();
  m_out << "frame,time,keypoints,matches,inliers,tracked,commanded,error_norm";
  for (const std::string &name : start.featureNames) {
    m_out << ",e_" << name;
  }
  m_out << ",v_x,v_y,v_z,w_x,w_y,w_z,acquire_ms,extract_ms,match_ms,verify_ms,features_ms,control_ms,path,rate_hz"
        << (m_withTruth ? ",truth_x_mm,truth_y_mm,truth_z_mm,truth_deg\n" : "\n");
}


// one row per frame
void LiveLog::onIteration(const control::IterationRecord &r)
{
  if (m_observer.ended()) {
    return;
  }
  m_out << r.iteration + 1 << ',' << r.time << ',' << r.observation.keypoints << ',' << r.observation.matches << ','
        << r.observation.inliers << ',' << r.observation.tracked << ',' << r.commanded << ',';
  const bool hasError = r.commanded && r.error != nullptr;
  if (hasError) {
    m_out << r.error->frobeniusNorm();
  }
  for (std::size_t i = 0; i < m_errorRows; ++i) {
    m_out << ',';
    if (hasError && i < r.error->size()) {
      m_out << (*r.error)[static_cast<unsigned int>(i)];
    }
  }
  for (int i = 0; i < 6; ++i) {
    m_out << ',' << r.twist[i];
  }
  const control::StageTimes &t = r.times;
  m_out << ',' << t.render << ',' << t.extract << ',' << t.match << ',' << t.verify << ',' << t.features << ','
        << t.control << ',' << r.observation.path << ',' << m_rate.rateHz();
  if (m_withTruth) {
    m_out << ',';
    if (r.hasGroundTruth) {
      const double deg =
          180.0 / M_PI * std::sqrt(r.thetaU[0] * r.thetaU[0] + r.thetaU[1] * r.thetaU[1] + r.thetaU[2] * r.thetaU[2]);
      m_out << 1e3 * r.translation[0] << ',' << 1e3 * r.translation[1] << ',' << 1e3 * r.translation[2] << ',' << deg;
    }
    else {
      m_out << ",,";
    }
  }
  m_out << '\n';
  m_out.flush(); // a closed window ends the program at once: every row so far is on disk
}


// flushed; a failed write is reported
void LiveLog::onStop(const control::LoopOutcome &, const control::IterationRecord &)
{
  m_out.flush();
  if (!m_out) {
    throw Exception(Exception::Code::IoError, "writing --log " + m_path + " failed");
  }
}

} // namespace siftvs::live
