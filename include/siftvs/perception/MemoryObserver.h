/*!
  \file MemoryObserver.h
  \brief A camera's images against a visual memory: localization among its key views through one
  descriptor index, then SIFT matching against the key views the route follower asks for.
*/
#ifndef SIFTVS_PERCEPTION_MEMORYOBSERVER_H
#define SIFTVS_PERCEPTION_MEMORYOBSERVER_H

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <visp3/core/vpImage.h>

#include <siftvs/control/ControllerFactory.h>
#include <siftvs/control/Observer.h>
#include <siftvs/control/RouteFollower.h>
#include <siftvs/perception/Options.h>
#include <siftvs/perception/VisualMemory.h>

namespace siftvs::perception
{

/*!
  \brief How the first image of a run is placed among the key views.

  Every descriptor of the image is searched once in one KD-tree over the descriptors of all key views;
  a descriptor whose two nearest neighbours belong to one view passes Lowe's ratio test there or votes for
  nothing, one whose two nearest belong to different views (the same point seen twice) votes for the
  nearest's view. The #candidates views with the most votes, and the goal view always (a start that sees
  the goal may servo to it directly), are then matched in full and verified, as the first frame of a
  single-reference servo is; the result lists those that verified.
*/
struct LocalizeOptions
{
  std::size_t candidates = 4; //!< views verified in full, >= 1
  int maxChecks = 128;        //!< distance evaluations per query descriptor in the KD-tree, >= 1
  double ratio = 0.8;         //!< ratio test between the two nearest of one view, in (0, 1]
};

/*!
  \brief control::ViewObserver over a VisualMemory: grabs an image per capture() (from a callback), finds
  the key views it shows (localize()), and matches it against any key view with a SiftMatcher per view
  (sharing the memory's references; each keeps its own tracking). The first image's SIFT features are extracted
  once and shared by localize() and the views matched on it; after that each view's matcher follows its view by
  alignment as a single reference is followed (FollowOptions), detecting only when that fails, so a route that
  goes straight to the goal is the goal view's own single-reference run.

  \code
  auto memory = siftvs::perception::VisualMemory::load("memory");
  siftvs::perception::MemoryObserver views(memory, [&](vpImage<unsigned char> &I) { grabber.acquire(I); });
  \endcode
*/
class MemoryObserver : public control::ViewObserver
{
public:
  //! Fills the current grey image (the memory's image size).
  using Grabber = std::function<void(vpImage<unsigned char> &)>;

  /*!
    \param memory the key views (shared, never null). \param grab the camera.
    \param match settings of every view's matcher. \param localize how localize() works.
    \throw siftvs::Exception (InvalidArgument) for a null memory or grabber, or bad options.
  */
  MemoryObserver(std::shared_ptr<const VisualMemory> memory, Grabber grab, const MatchOptions &match = MatchOptions(),
                 const LocalizeOptions &localize = LocalizeOptions());
  //! Releases the matchers and the index.
  ~MemoryObserver() override;
  MemoryObserver(const MemoryObserver &) = delete;
  MemoryObserver &operator=(const MemoryObserver &) = delete;

  std::size_t viewCount() const override;
  const control::ViewGraph &graph() const override;
  std::size_t goal() const override;
  //! Grabs the current image (its time is the render stage of the next observe()'s stats).
  void capture() override;
  std::vector<control::ViewCandidate> localize() override;
  void observe(std::size_t view, Correspondences &out) override;
  const control::ObservationStats &lastStats() const override;
  void reset() override;

  //! The last captured image.
  const vpImage<unsigned char> &image() const;
  //! The memory.
  const VisualMemory &memory() const;

private:
  class Impl;
  std::unique_ptr<Impl> m_impl; // never null
};

/*!
  \brief The controllers of a route through \p memory, as control::RouteFollower makes them: the goal view
  gets \p config's method with the goal's Z* (the precision of the last leg is the method's); an intermediate
  view with a plane (KeyView::plane, from the teach) gets a pose-based controller with \p config's gain and
  speed limits (servoing to a view far from fronto-parallel, which the paper's features cannot): for a planar
  target (\p legs Homography) a control::PlaneHomographyController on that plane, for a scene with relief
  (\p legs Fundamental, as the matcher's MatchOptions::geometry says it) a control::EssentialMatrixController,
  the plane giving its translation's scale. A view without a plane gets \p config's method with its own Z*.
  \throw siftvs::Exception (InvalidArgument) for a null memory; the factory throws as makeController().
*/
control::RouteFollower::ControllerFactory routeControllers(std::shared_ptr<const VisualMemory> memory,
                                                           const control::ControllerConfig &config,
                                                           Geometry legs = Geometry::Homography);

} // namespace siftvs::perception

#endif
