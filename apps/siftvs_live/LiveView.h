// siftvs_live's output at every frame: the annotated view in a window (vpDisplayX) with the error and
// the twist plotted (vpPlot), recorded to a video, saved as a screenshot at the end; keys in the window.
#ifndef SIFTVS_APPS_LIVE_LIVEVIEW_H
#define SIFTVS_APPS_LIVE_LIVEVIEW_H

#include <atomic>
#include <memory>
#include <string>

#include <opencv2/videoio.hpp>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>
#include <visp3/gui/vpDisplayX.h>
#include <visp3/gui/vpPlot.h>

#include <siftvs/control/IterationRecord.h>
#include <siftvs/perception/GrabberObserver.h>

#include "AnnotatedView.h"

namespace siftvs::live
{

//! The observer the loop reads, keeping the last frame's correspondences for the drawing.
class KeepingObserver : public control::Observer
{
public:
  //! Forwards to \p observer.
  explicit KeepingObserver(perception::GrabberObserver &observer) : m_observer(observer) {}
  //! The grabber's next frame; its correspondences kept (cleared when it fails).
  void observe(Correspondences &out) override;
  const control::ObservationStats &lastStats() const override { return m_observer.lastStats(); }
  //! The last frame's correspondences (empty when it failed).
  const Correspondences &last() const { return m_last; }
  //! The observer forwarded to.
  const perception::GrabberObserver &grabberObserver() const { return m_observer; }

private:
  perception::GrabberObserver &m_observer;
  Correspondences m_last;
};

//! A key pressed in the preview window.
enum class PreviewKey
{
  None,      //!< none (or no window)
  Reference, //!< r: this frame is the reference
  Quit       //!< q, Escape or a click
};

//! What the view shows and writes.
struct ViewOptions
{
  bool window = true;     //!< a vpDisplayX window and a vpPlot (needs X)
  std::string record;     //!< video of the annotated view ("" none)
  std::string screenshot; //!< PNG of the last annotated view ("" none)
};

/*!
  Draws every iteration of the observer it follows (AnnotatedView) into the window, the video and, at the end, the screenshot; with a
  window, plots the error and the twist, and raises \p interrupt on key q, Escape or a click.
*/
class LiveView : public control::LoopListener
{
public:
  //! Draws with \p drawing; raises \p interrupt on a key or click in the window.
  LiveView(const AnnotatedView &drawing, const ViewOptions &options, std::atomic<bool> &interrupt);
  //! The observer whose frames the loop's iterations show (before the loop starts).
  void follow(const KeepingObserver &observer) { m_observer = &observer; }
  ~LiveView() override;

  void onStart(const control::LoopStart &start) override;
  void onIteration(const control::IterationRecord &record) override;
  void onStop(const control::LoopOutcome &outcome, const control::IterationRecord &finalState) override;

  //! Shows one frame of the preview before the reference is taken; with no window, shows nothing.
  PreviewKey preview(const vpImage<unsigned char> &frame, const std::string &status);

private:
  //! Opens the window on the first frame's size.
  void ensureWindow(unsigned int rows, unsigned int cols);
  //! Shows m_view; raises the interrupt on q, Escape or a click.
  void show();
  //! Writes m_view to the video.
  void record();

  const KeepingObserver *m_observer = nullptr;
  const AnnotatedView &m_drawing;
  ViewOptions m_options;
  std::atomic<bool> &m_interrupt;
  vpImage<vpRGBa> m_view;
  std::unique_ptr<vpDisplayX> m_display;
  std::unique_ptr<vpPlot> m_plot;
  cv::VideoWriter m_video;
  unsigned int m_errorRows = 0;
};

} // namespace siftvs::live

#endif
