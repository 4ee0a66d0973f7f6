#include "LiveView.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <visp3/core/vpDisplay.h>
#include <visp3/core/vpImageConvert.h>

#include <siftvs/Exception.h>

namespace siftvs::live
{
namespace
{

constexpr double kVideoFps = 25.0;
constexpr unsigned int kPlotSize = 480; // px

// "frame k  m matches  |e| ...  v ..." for the status line
std::string statusOf(const control::IterationRecord &r)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << "frame " << r.iteration + 1 << "  " << r.observation.inliers << " matches";
  if (r.commanded) {
    s << "  |v| " << std::hypot(std::hypot(r.twist[0], r.twist[1]), r.twist[2]) << " m/s "
      << std::hypot(std::hypot(r.twist[3], r.twist[4]), r.twist[5]) << " rad/s";
  }
  else {
    s << "  no twist";
  }
  return s.str();
}

} // namespace


// the correspondences kept, the failure passed on
void KeepingObserver::observe(Correspondences &out)
{
  m_last.clear();
  m_observer.observe(out);
  m_last.assign(out.begin(), out.end());
}


// nothing opened yet: the window opens on the first frame, the video on the first iteration
LiveView::LiveView(const AnnotatedView &drawing, const ViewOptions &options, std::atomic<bool> &interrupt)
  : m_drawing(drawing), m_options(options), m_interrupt(interrupt)
{}


LiveView::~LiveView() = default;


// the window at the frame's size, the plot beside it
void LiveView::ensureWindow(unsigned int rows, unsigned int cols)
{
  m_view.resize(rows, cols);
  if (!m_options.window || m_display) {
    return;
  }
  m_display = std::make_unique<vpDisplayX>(m_view, 0, 0, "siftvs_live");
}


// opens the plot, its legends from the controller's error rows
void LiveView::onStart(const control::LoopStart &start)
{
  m_errorRows = static_cast<unsigned int>(start.featureNames.size());
  if (m_options.window && !m_plot) {
    m_plot = std::make_unique<vpPlot>(2, kPlotSize, kPlotSize, 700, 0, "siftvs_live: error and twist");
    m_plot->setTitle(0, "error");
    m_plot->setTitle(1, "twist (m/s, rad/s)");
    m_plot->initGraph(0, std::max(1u, m_errorRows));
    for (unsigned int i = 0; i < m_errorRows; ++i) {
      m_plot->setLegend(0, i, start.featureNames[i]);
    }
    m_plot->initGraph(1, 6);
    const char *twistNames[] = {"v_x", "v_y", "v_z", "w_x", "w_y", "w_z"};
    for (unsigned int i = 0; i < 6; ++i) {
      m_plot->setLegend(1, i, twistNames[i]);
    }
  }
}


// the frame drawn, shown, plotted, recorded
void LiveView::onIteration(const control::IterationRecord &record)
{
  if (m_observer == nullptr) {
    return;
  }
  const perception::GrabberObserver &observer = m_observer->grabberObserver();
  const vpImage<unsigned char> &frame = observer.lastImage();
  if (frame.getSize() == 0 || observer.ended()) {
    return;
  }
  ensureWindow(frame.getHeight(), frame.getWidth());
  const std::vector<perception::PixelMatch> matches =
      record.observed ? observer.matcher().lastPixelMatches() : std::vector<perception::PixelMatch>{};
  m_drawing.draw(frame, matches, m_observer->last(), statusOf(record), m_view);
  show();
  this->record();
  if (m_plot && record.commanded) {
    const double t = record.time;
    if (record.error != nullptr) {
      for (unsigned int i = 0; i < m_errorRows && i < record.error->size(); ++i) {
        m_plot->plot(0, i, t, (*record.error)[i]);
      }
    }
    for (unsigned int i = 0; i < 6; ++i) {
      m_plot->plot(1, i, t, record.twist[i]);
    }
  }
}


// the last view to the screenshot: the window's own pixels when there is one
void LiveView::onStop(const control::LoopOutcome &, const control::IterationRecord &)
{
  if (m_options.screenshot.empty() || m_view.getSize() == 0) {
    return;
  }
  vpImage<vpRGBa> pixels = m_view;
  if (m_display) {
    vpDisplay::flush(m_view);
    vpDisplay::getImage(m_view, pixels);
  }
  cv::Mat bgr;
  vpImageConvert::convert(pixels, bgr);
  if (!cv::imwrite(m_options.screenshot, bgr)) {
    throw Exception(Exception::Code::IoError, "cannot write --screenshot " + m_options.screenshot);
  }
}


// the view in the window; q, Escape or a click raise the interrupt
void LiveView::show()
{
  if (!m_display) {
    return;
  }
  vpDisplay::display(m_view);
  vpDisplay::flush(m_view);
  std::string key;
  if (vpDisplay::getKeyboardEvent(m_view, key, false) && (key == "q" || key == "\x1b" || key == "Escape")) {
    m_interrupt = true;
  }
  if (vpDisplay::getClick(m_view, false)) {
    m_interrupt = true;
  }
}


// the view appended to the video, opened on the first frame
void LiveView::record()
{
  if (m_options.record.empty()) {
    return;
  }
  cv::Mat bgr;
  vpImageConvert::convert(m_view, bgr);
  if (!m_video.isOpened()) {
    m_video.open(m_options.record, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), kVideoFps, bgr.size());
    if (!m_video.isOpened()) {
      throw Exception(Exception::Code::IoError, "cannot write --record " + m_options.record);
    }
  }
  m_video.write(bgr);
}


// one preview frame shown; the key pressed since the last one
PreviewKey LiveView::preview(const vpImage<unsigned char> &frame, const std::string &status)
{
  if (!m_options.window) {
    return PreviewKey::None;
  }
  ensureWindow(frame.getHeight(), frame.getWidth());
  m_drawing.draw(frame, {}, {}, status, m_view);
  vpDisplay::display(m_view);
  vpDisplay::flush(m_view);
  std::string key;
  if (vpDisplay::getKeyboardEvent(m_view, key, false)) {
    if (key == "r") {
      return PreviewKey::Reference;
    }
    if (key == "q" || key == "\x1b" || key == "Escape") {
      return PreviewKey::Quit;
    }
  }
  return vpDisplay::getClick(m_view, false) ? PreviewKey::Quit : PreviewKey::None;
}

} // namespace siftvs::live
