/*!
  \file GrabberObserver.h
  \brief Any ViSP frame grabber (vpFrameGrabber: V4L2, FlyCapture, vpVideoReader for files and videos, a
  user's own) and a SiftMatcher behind the Observer interface the servo loop reads.
*/
#ifndef SIFTVS_PERCEPTION_GRABBEROBSERVER_H
#define SIFTVS_PERCEPTION_GRABBEROBSERVER_H

#include <cstddef>
#include <functional>

#include <visp3/core/vpFrameGrabber.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include <siftvs/control/Observer.h>
#include <siftvs/perception/SiftMatcher.h>

namespace siftvs::perception
{

//! How GrabberObserver reads its grabber.
struct GrabberObserverOptions
{
  /*!
    true: acquire colour (vpImage<vpRGBa>) and convert to grey, for grabbers that deliver colour (and
    vpVideoReader on a video file, whose grey acquire never reports the end of a video of unknown length).
  */
  bool colour = false;
  /*!
    Checked before each frame: when set and true, observe() throws EndOfInput ("the input ended"; the
    loop stops with StopReason::InputEnded), e.g.
    `[&] { return reader.end(); }` for a vpVideoReader.
  */
  std::function<bool()> ended;
};

/*!
  \brief One image from the grabber per observe(), matched against the matcher's reference.

  The grabber is opened here if it is not yet (vpFrameGrabber::getWidth() == 0). The matcher's reference
  and intrinsics must be those of this camera at this image size. Each observe() acquires one frame,
  converts it to grey when GrabberObserverOptions::colour, and matches it (tracked from
  the last frame, as SiftMatcher does); its times fill ObservationStats (render = the acquisition).

  Errors: the grabber's own exceptions (a missing file, a camera unplugged) and an empty frame become
  siftvs::Exception IoError naming the frame, so the loop stops with StopReason::PerceptionError and that
  message; too few matches stay TooFewCorrespondences (StopReason::TooFewMatches). The grabber and the
  matcher must outlive this object; it owns neither.

  \code
  vpV4l2Grabber grabber;                                  // or vpVideoReader, vpFlyCaptureGrabber, ...
  siftvs::perception::SiftMatcher matcher(cam);
  matcher.setReference(reference);
  siftvs::perception::GrabberObserver observer(grabber, matcher);
  siftvs::control::ServoLoop loop(observer, *controller, robot);
  \endcode
*/
class GrabberObserver : public control::Observer
{
public:
  /*!
    \brief Reads \p grabber (opened here if needed) and matches with \p matcher.
    \throw siftvs::Exception IoError when the grabber cannot be opened; NotInitialized when the matcher has no
      reference.
  */
  GrabberObserver(vpFrameGrabber &grabber, SiftMatcher &matcher, GrabberObserverOptions options = {});

  //! Acquires the next frame and writes its correspondences. \throw siftvs::Exception as the class says.
  void observe(Correspondences &out) override;
  //! Acquires the next frame into \p out, grey, without matching (the photometric method). \throw as observe().
  void observeImage(vpImage<unsigned char> &out) override;
  const control::ObservationStats &lastStats() const override;

  //! The last frame acquired, grey (empty before the first observe()).
  const vpImage<unsigned char> &lastImage() const { return m_gray; }
  //! Frames acquired so far.
  std::size_t frames() const { return m_frames; }
  //! True once an observe() found the input ended (GrabberObserverOptions::ended): that call took no frame.
  bool ended() const { return m_ended; }
  //! The matcher (its lastPixelMatches() are the last frame's, for drawing).
  const SiftMatcher &matcher() const { return m_matcher; }

private:
  //! Acquires into m_gray, turning the grabber's errors into IoError.
  void acquire();

  vpFrameGrabber &m_grabber;
  SiftMatcher &m_matcher;
  GrabberObserverOptions m_options;
  vpImage<unsigned char> m_gray;
  vpImage<vpRGBa> m_colour;
  control::ObservationStats m_stats;
  std::size_t m_frames = 0;
  bool m_ended = false;
};

} // namespace siftvs::perception

#endif
