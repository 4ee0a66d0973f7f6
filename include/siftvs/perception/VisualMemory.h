/*!
  \file VisualMemory.h
  \brief Key views of a target taken beforehand, their SIFT references and the graph of which ones
  match: what servoing across large views needs (control::RouteFollower), built once, saved, loaded.
*/
#ifndef SIFTVS_PERCEPTION_VISUALMEMORY_H
#define SIFTVS_PERCEPTION_VISUALMEMORY_H

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>

#include <siftvs/PlaneDepth.h>
#include <siftvs/control/ViewGraph.h>
#include <siftvs/perception/Options.h>

namespace siftvs::perception
{

class Reference;

/*!
  \brief One key view: an image of the target from a taught pose, and the depth its controller needs.

  desiredDepth is Z* of the view: the target's depth along its optical axis, m (for the goal view the
  same Z* as a single-reference servo; for the others, from the teach poses, see desiredPlaneFromPoses(), or
  from the SIFT scales, see VisualMemory::scaleDepths()). plane, when the teach poses are known, is the
  target's plane in the view's camera frame, what routeControllers() servoes the intermediate views with.
*/
struct KeyView
{
  vpImage<unsigned char> image;           //!< grey levels, the size of every current image
  double desiredDepth = 0.0;              //!< Z*, m, > 0
  std::optional<vpHomogeneousMatrix> wMc; //!< the camera pose the arm reported at the teach (world frame, m), if known
  std::optional<PlaneDepth> plane;        //!< the target's plane in this view's camera frame (1/m), if known
  //! A name a program selects this view by as its goal (VisualMemory::viewLabelled()), e.g. "mug"; empty: none.
  //! Unique within a memory.
  std::string label;
};

/*!
  \brief The key views, their SIFT references (extracted once, shared by every matcher) and the
  control::ViewGraph of their verified matches.

  build() matches every pair of views in full (ratio test, mutual check, geometric verification, as
  SiftMatcher does for a first frame) and links the pairs that give at least MatchOptions::minMatches
  correspondences; the link's inlier ratio is verified / mutual matches. save() writes a directory: one
  PNG per view (view_000.png, ...) and memory.json (intrinsics, image size, goal, each view's Z*, pose and label,
  the links); load() reads it back and extracts the references again (the graph is read, not rebuilt).

  Immutable once made; shareable between threads (as a `std::shared_ptr<const VisualMemory>`).
*/
class VisualMemory
{
public:
  /*!
    \brief Extracts every view's reference and links the views that match.
    \param views the key views (at least one; all of one size, each with Z* > 0).
    \param goal index of the view the servo must end at.
    \param cam intrinsics of the views and of the current images (distortion ignored).
    \param sift extraction settings (every current image is extracted with them).
    \param match matching settings of the links (tracking does not apply: each pair is matched once).
    \throw siftvs::Exception (InvalidArgument) for no view, a goal out of range, views of different
      sizes, a Z* that is not positive and finite, bad options; (TooFewCorrespondences) for a view with fewer
      keypoints than MatchOptions::minMatches.
  */
  static std::shared_ptr<const VisualMemory> build(std::vector<KeyView> views, std::size_t goal,
                                                   const vpCameraParameters &cam,
                                                   const SiftOptions &sift = SiftOptions(),
                                                   const MatchOptions &match = MatchOptions());

  /*!
    \brief Reads a memory written by save() and extracts its references with \p sift.
    \throw siftvs::Exception (IoError) for a missing directory, memory.json or image, an unreadable image or
      malformed JSON, naming the file; (InvalidArgument) for contents build() would refuse (a link between
      views out of range, images of another size than the JSON says).
  */
  static std::shared_ptr<const VisualMemory> load(const std::string &directory,
                                                  const SiftOptions &sift = SiftOptions());

  /*!
    \brief Writes the memory into \p directory (created if needed): view_NNN.png and memory.json.
    \throw siftvs::Exception (IoError) when a file cannot be written.
  */
  void save(const std::string &directory) const;

  //! Number of key views.
  std::size_t size() const { return m_views.size(); }
  //! Key view \p i (\throw siftvs::Exception InvalidArgument out of range).
  const KeyView &view(std::size_t i) const;
  //! The view the servo ends at.
  std::size_t goal() const { return m_goal; }
  /*!
    \brief The view labelled \p label (KeyView::label), to servo to it: `memory->withGoal(memory->viewLabelled("mug"))`.
    \throw siftvs::Exception (InvalidArgument) for an empty label or one no view has, naming the labels there are.
  */
  std::size_t viewLabelled(const std::string &label) const;
  //! The labels of the views that have one, in view order.
  std::vector<std::string> labels() const;
  /*!
    \brief The same memory with view \p goal as the goal (the SIFT references shared, not extracted again; the
    views and the graph copied, images included): several goals
    taught in one memory, one route planned to each (a pick then a place), without a new teach.
    \throw siftvs::Exception (InvalidArgument) for a view out of range.
  */
  std::shared_ptr<const VisualMemory> withGoal(std::size_t goal) const;
  //! Which views match (a node per view).
  const control::ViewGraph &graph() const { return m_graph; }
  //! The reference of view \p i, for SiftMatcher (\throw siftvs::Exception InvalidArgument out of range).
  const std::shared_ptr<const Reference> &reference(std::size_t i) const;
  //! Intrinsics of the views.
  const vpCameraParameters &camera() const { return m_cam; }
  //! Extraction settings of the references.
  const SiftOptions &siftOptions() const { return m_sift; }

  /*!
    \brief Z* of every view from the SIFT scales alone: along the cheapest route of links from the goal
    (control::planRoute's costs), each link multiplies the depth by the median ratio of the matched
    keypoints' scales, \f$ Z_j = Z_i\,\mathrm{median}(\sigma_i / \sigma_j) \f$, starting from the goal's Z*.
    What a teach without poses can use; NaN for a view no route reaches.
  */
  std::vector<double> scaleDepths(const MatchOptions &match = MatchOptions()) const;

  /*!
    \brief The same memory with other Z*, one per view (m): the SIFT references shared, the views and the graph
    copied, images included.
    \throw siftvs::Exception (InvalidArgument) for another count or a Z* that is not positive and finite.
  */
  std::shared_ptr<const VisualMemory> withDesiredDepths(const std::vector<double> &depths) const;

private:
  VisualMemory() = default;

  std::vector<KeyView> m_views;
  std::vector<std::shared_ptr<const Reference>> m_references;
  control::ViewGraph m_graph;
  std::size_t m_goal = 0;
  vpCameraParameters m_cam;
  SiftOptions m_sift;
};

/*!
  \brief The target's plane in a key view's camera frame from its teach pose: the plane the goal view sees
  fronto-parallel at \p goalDepth (m), \f$ z_g = Z^*_g \f$. With \f$ {}^{g}\mathbf M_{k} = (\mathbf R, \mathbf t) \f$ the
  key view in the goal camera's frame, its points satisfy \f$ \mathbf n_k^\top \mathbf P = d_k \f$ with
  \f$ \mathbf n_k = \mathbf R^\top \mathbf e_z \f$ and \f$ d_k = Z^*_g - t_z \f$, i.e. \f$ (A, B, C) = \mathbf n_k / d_k \f$;
  its Z* (along the optical axis) is 1/C.
  \throw siftvs::Exception (InvalidValue) when the key view's axis does not meet the plane in front of it.
*/
PlaneDepth desiredPlaneFromPoses(const vpHomogeneousMatrix &wMgoal, double goalDepth,
                                 const vpHomogeneousMatrix &wMview);

} // namespace siftvs::perception

#endif
