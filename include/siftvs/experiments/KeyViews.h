/*!
  \file KeyViews.h
  \brief A visual memory taught in the simulator: key views on rings about the target, rendered
  from the clean scene, with their Z* from the teach poses or from the SIFT scales; and the
  rendered camera as a control::ViewObserver over it.
*/
#ifndef SIFTVS_EXPERIMENTS_KEYVIEWS_H
#define SIFTVS_EXPERIMENTS_KEYVIEWS_H

#include <memory>
#include <string>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>

#include <siftvs/EnumNames.h>
#include <siftvs/experiments/SimulatedServo.h>
#include <siftvs/perception/MemoryObserver.h>
#include <siftvs/perception/VisualMemory.h>

namespace siftvs::experiments
{

//! Where each key view's Z* comes from.
enum class KeyViewDepth
{
  Teach, //!< the teach pose the robot reported and the goal's Z* (perception::desiredPlaneFromPoses)
  Scale  //!< the SIFT scales along the graph from the goal (perception::VisualMemory::scaleDepths)
};

} // namespace siftvs::experiments

//! The names of KeyViewDepth, as `--key-view-depth` takes them and protocol.json writes them.
template <>
struct siftvs::EnumNames<siftvs::experiments::KeyViewDepth>
{
  using E = siftvs::experiments::KeyViewDepth;          //!< the enum named
  static constexpr const char *what = "key-view depth"; //!< for error messages
  static constexpr std::array<EnumName<E>, 2> table = {{{E::Teach, "teach"}, {E::Scale, "scale"}}}; //!< one name each
};

namespace siftvs::experiments
{

/*!
  \brief Key views on rings about the target's centre: for each off-axis angle (deg, from the target's normal
  through its centre, on the goal camera's side) its #azimuths views evenly spread about the normal, the first
  towards the goal camera's x; each looks at the centre from the goal camera's distance to it (or, with
  #distancesM, from each of those distances: every ring at each), its x axis the goal camera's x made
  orthogonal to its axis (no roll). The goal view comes first.
*/
struct RingViews
{
  std::vector<double> offAxisDeg; //!< one ring per angle, each in (0, 90)
  std::vector<int> azimuths{8};   //!< views per ring, each >= 1: one count for every ring, or one per ring
  std::vector<double> distancesM; //!< from the target's centre, m, each > 0; empty: the goal camera's distance
};

/*!
  \brief "rings:E1,E2,...:N" (angles in deg, N views per ring), "rings:E1,E2,...:N1,N2,..." (as many views on
  each ring) or either with ":D1,D2,..." after it (the distances from the target's centre, m) as RingViews.
  \throw siftvs::Exception (InvalidArgument) naming the expected form, for anything else.
*/
RingViews parseRingViews(const std::string &text);

//! The text parseRingViews() reads ("rings:20,40,60:8", "rings:25,50,70:8,12,16:0.6,0.8").
std::string toString(const RingViews &rings);

/*!
  \brief The key views' poses in the goal camera frame, \f$ {}^{c^*}\mathbf M_k \f$ (m): the goal (identity)
  first, then ring by ring, azimuth by azimuth; \p cdMo places the target's centre (its origin).
*/
std::vector<vpHomogeneousMatrix> ringPoses(const RingViews &rings, const vpHomogeneousMatrix &cdMo);

/*!
  \brief A goal taught by name: the camera at \p pose from the reference pose (mm, deg, the reference camera's
  frame; a zero displacement names the reference view itself), its view labelled \p label.
*/
struct GoalView
{
  std::string label;      //!< KeyView::label, non-empty
  sim::Displacement pose; //!< from the reference pose
};

/*!
  \brief Teaches a memory in \p servo's scene: moves the robot to each ring pose it can reach, renders the
  clean view as the reference image is rendered (a view with fewer keypoints than a reference needs is left
  out, as are the poses the robot cannot reach), sets its Z* by \p depth, and
  builds the memory with \p servo's intrinsics and SIFT / matching settings; the goal view is the
  reference pose's. \p goals adds labelled views (after the goal view, in their order; the rings stay about
  the reference view's target): other goals a program may select (VisualMemory::viewLabelled(), withGoal()),
  their Z* and plane from the teach poses as the rings'. The robot is left at the reference pose.
  \throw siftvs::Exception as perception::VisualMemory::build(); (InvalidArgument) for a goal without a label
  or whose pose the robot cannot reach.
*/
std::shared_ptr<const perception::VisualMemory> teachRingViews(SimulatedServo &servo, const SimulatedServoSpec &spec,
                                                               const RingViews &rings, KeyViewDepth depth,
                                                               const std::vector<GoalView> &goals = {});

/*!
  \brief The simulated camera over a memory: each capture renders \p servo's servo camera as
  RenderedObserver does (image perturbations included; wrong-match injection does not apply).
  \p servo must outlive it.
*/
std::unique_ptr<perception::MemoryObserver>
renderedMemoryObserver(SimulatedServo &servo, std::shared_ptr<const perception::VisualMemory> memory,
                       const perception::MatchOptions &match);

} // namespace siftvs::experiments

#endif
