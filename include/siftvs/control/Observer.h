/*!
  \file Observer.h
  \brief What the camera sees, as correspondences: the interface between perception and the loop
  (Observer; ViewObserver against the key views of a visual memory), with what an observation cost
  (StageTimes).
*/
#ifndef SIFTVS_CONTROL_OBSERVER_H
#define SIFTVS_CONTROL_OBSERVER_H

#include <cstddef>
#include <vector>

#include <visp3/core/vpImage.h>

#include <siftvs/Exception.h>
#include <siftvs/SiftPoint.h>
#include <siftvs/control/ViewGraph.h>

namespace siftvs::control
{

/*!
  \brief Milliseconds spent in each stage of one iteration. The observer fills render, extract,
  match and verify; the loop fills features (features and interaction matrix) and control (control
  law and robot command). A stage that did not run is 0.
*/
struct StageTimes
{
  double render = 0.0;   //!< producing the camera image (simulator), ms
  double extract = 0.0;  //!< image conversion and keypoint extraction, ms
  double match = 0.0;    //!< descriptor matching, ms
  double verify = 0.0;   //!< geometric verification, then the correspondences' refinement when it runs, ms
  double features = 0.0; //!< visual features and interaction matrix, ms
  double control = 0.0;  //!< control law and robot command, ms
};

//! What one observation did: counts, whether it was tracked, and its stage times.
struct ObservationStats
{
  std::size_t keypoints = 0; //!< keypoints found in the current image (0 where not applicable)
  std::size_t matches = 0;   //!< candidate matches before geometric verification
  std::size_t inliers = 0;   //!< correspondences returned (after verification)
  bool tracked = false;      //!< true when the matches were predicted from the last frame (followed or guided)
  const char *note = "";     //!< why a frame was not tracked ("" when it was, or when tracking is off); static text
  //! how the matches were found: "followed" (aligned, no detection), "guided", "full", or "" (not applicable); static
  const char *path = "";
  StageTimes times; //!< render, extract, match and verify filled; features and control left 0
};

/*!
  \brief Produces this iteration's correspondences between the current view and the reference (observe()),
  or the current image itself (observeImage(), for the photometric method).

  Implementations: rendered images matched with SIFT (siftvs::experiments::RenderedObserver), ideal
  keypoints of a synthetic scene (siftvs::synthetic::SyntheticObserver), or a user's own camera.
  observe() must throw siftvs::Exception with code TooFewCorrespondences when the view does not
  give enough verified matches (the target left the view, a blank image): the loop then stops the
  robot with StopReason::TooFewMatches. Any other siftvs::Exception stops it with
  StopReason::PerceptionError. An observer sees only what a camera would: it never stops the loop
  on ground truth.
*/
class Observer
{
public:
  virtual ~Observer() = default;

  /*!
    \brief Takes the current view and writes its correspondences into \p out (reusing its storage).
    \throw siftvs::Exception TooFewCorrespondences when the view gives too few; \p out is then unspecified.
  */
  virtual void observe(Correspondences &out) = 0;

  /*!
    \brief Takes the current view as a grey image into \p out (resized as needed), without matching: the
    observation of a controller that servoes on the image itself (TwistController::servoesOnImage()). The
    stats then have render (taking the image) and extract (its conversion) only, and no counts.
    \throw siftvs::Exception InvalidArgument from this default: an observer of correspondences only (ideal
    keypoints) has no image to give; IoError when the camera gives no image.
  */
  virtual void observeImage(vpImage<unsigned char> &out)
  {
    (void)out;
    throw Exception(Exception::Code::InvalidArgument,
                    "this observer gives correspondences only, no image: a method that servoes on the image "
                    "(photometric) needs a camera image");
  }

  //! Counts and times of the last observe() or observeImage() call, also after it threw.
  virtual const ObservationStats &lastStats() const = 0;
};


/*!
  \brief Takes one camera image per iteration and matches it against the key views asked for.

  Implementations: perception::MemoryObserver (a user's images against a perception::VisualMemory),
  and the simulator's rendered one (experiments). Each iteration the follower calls capture() once,
  then observe() for one or two key views (two while it hands over); localize() once, on the first
  image of a run. Like Observer, it sees only what a camera would.
*/
class ViewObserver
{
public:
  virtual ~ViewObserver() = default;

  //! Number of key views (valid view indices are 0 .. viewCount()-1).
  virtual std::size_t viewCount() const = 0;
  //! The memory's links (planRoute() reads them).
  virtual const ViewGraph &graph() const = 0;
  //! The key view the servo must end at.
  virtual std::size_t goal() const = 0;

  //! Takes the current camera image; the calls below until the next capture() are about it.
  virtual void capture() = 0;
  /*!
    \brief The key views the captured image matches, best first, each verified (geometric check):
    the route starts at one of them. Empty when none matches.
  */
  virtual std::vector<ViewCandidate> localize() = 0;
  /*!
    \brief The captured image's correspondences with key view \p view (current = the image, desired = the
    key view), into \p out (reusing its storage); tracked from the last call on the same view.
    \throw siftvs::Exception TooFewCorrespondences when they are too few; InvalidArgument for a bad view.
  */
  virtual void observe(std::size_t view, Correspondences &out) = 0;
  //! Counts and times of the last observe() (or of the capture and localize() before the first).
  virtual const ObservationStats &lastStats() const = 0;
  /*!
    \brief Forgets what was tracked: the next observe() of every view is matched in full (a new run, or
    the servo switched views).
  */
  virtual void reset() = 0;
};

} // namespace siftvs::control

#endif
