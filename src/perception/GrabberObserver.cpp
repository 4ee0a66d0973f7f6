#include <siftvs/perception/GrabberObserver.h>

#include <chrono>
#include <cstring>
#include <exception>
#include <string>
#include <utility>

#include <visp3/core/vpImageConvert.h>

#include <siftvs/Exception.h>

namespace siftvs::perception
{
namespace
{

using Clock = std::chrono::steady_clock;

// milliseconds since t
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

} // namespace


// opens the grabber if it is not open yet
GrabberObserver::GrabberObserver(vpFrameGrabber &grabber, SiftMatcher &matcher, GrabberObserverOptions options)
  : m_grabber(grabber), m_matcher(matcher), m_options(std::move(options))
{
  if (!matcher.hasReference()) {
    throw Exception(Exception::Code::NotInitialized, "GrabberObserver: the matcher has no reference image");
  }
  if (grabber.getWidth() == 0 || grabber.getHeight() == 0) {
    try {
      if (m_options.colour) {
        grabber.open(m_colour);
      }
      else {
        grabber.open(m_gray);
      }
    }
    catch (const std::exception &e) {
      throw Exception(Exception::Code::IoError, std::string("GrabberObserver: cannot open the grabber: ") + e.what());
    }
  }
}


// one frame, grey; the grabber's errors as IoError
void GrabberObserver::acquire()
{
  if (m_options.ended && m_options.ended()) {
    m_ended = true;
    throw Exception(Exception::Code::EndOfInput,
                    "GrabberObserver: the input ended after " + std::to_string(m_frames) + " frames");
  }
  try {
    if (m_options.colour) {
      m_grabber.acquire(m_colour);
      // one thread: ViSP's OpenMP team would spin after the conversion, on the cores the alignment's threads need
      vpImageConvert::convert(m_colour, m_gray, 1);
    }
    else {
      m_grabber.acquire(m_gray);
    }
  }
  catch (const std::exception &e) {
    throw Exception(Exception::Code::IoError,
                    "GrabberObserver: the grabber failed at frame " + std::to_string(m_frames + 1) + ": " + e.what());
  }
  if (m_gray.getSize() == 0) {
    throw Exception(Exception::Code::IoError,
                    "GrabberObserver: the grabber returned an empty image at frame " + std::to_string(m_frames + 1));
  }
  ++m_frames;
}


// acquire, then match; the stats kept also when either throws
void GrabberObserver::observe(Correspondences &out)
{
  m_stats = control::ObservationStats{};
  const auto t0 = Clock::now();
  acquire();
  const double acquireMs = msSince(t0);
  try {
    m_matcher.match(m_gray, out);
  }
  catch (...) {
    m_stats = observationStats(m_matcher.lastStats());
    m_stats.times.render = acquireMs;
    throw;
  }
  m_stats = observationStats(m_matcher.lastStats());
  m_stats.times.render = acquireMs;
}


// acquire only; the grey frame copied out (its storage reused when the size stays)
void GrabberObserver::observeImage(vpImage<unsigned char> &out)
{
  m_stats = control::ObservationStats{};
  const auto t0 = Clock::now();
  acquire();
  m_stats.times.render = msSince(t0);
  if (out.getRows() != m_gray.getRows() || out.getCols() != m_gray.getCols()) {
    out.resize(m_gray.getRows(), m_gray.getCols());
  }
  std::memcpy(out.bitmap, m_gray.bitmap, m_gray.getSize()); // vpImage's operator= allocates a copy each time
}


// the last observation's counts and times
const control::ObservationStats &GrabberObserver::lastStats() const { return m_stats; }

} // namespace siftvs::perception
