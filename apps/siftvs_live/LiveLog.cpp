#include "LiveLog.h"

#include <cmath>
#include <iomanip>

#include <siftvs/Exception.h>

namespace siftvs::live
{

// the file opened at once, so a bad path fails before the robot moves
LiveLog::LiveLog(const std::string &path, const perception::GrabberObserver &observer, const FrameRate &rate)
  : m_path(path), m_observer(observer), m_rate(rate), m_out(path)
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
  m_out << ",v_x,v_y,v_z,w_x,w_y,w_z,acquire_ms,extract_ms,match_ms,verify_ms,features_ms,control_ms,path,rate_hz\n";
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
        << t.control << ',' << r.observation.path << ',' << m_rate.rateHz() << '\n';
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
