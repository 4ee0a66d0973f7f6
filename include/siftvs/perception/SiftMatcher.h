/*!
  \file SiftMatcher.h
  \brief Reference-vs-current SIFT matching that returns siftvs::Correspondences for the servo, at camera rate.

  The one class of siftvs::perception that programs use, with its statistics (MatchStats, and observationStats()
  for the loop) and its settings (Options.h). The stages it runs (extraction, descriptor search, guided matching, geometric verification,
  photometric refinement) are internal to the library and held through a private implementation.
*/
#ifndef SIFTVS_PERCEPTION_SIFTMATCHER_H
#define SIFTVS_PERCEPTION_SIFTMATCHER_H

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpImagePoint.h>

#include <siftvs/EnumNames.h>
#include <siftvs/SiftPoint.h>
#include <siftvs/control/Observer.h>
#include <siftvs/perception/Options.h>

namespace siftvs::perception
{

// The extracted reference view (keypoints, descriptors, search structures), internal to the library and
// opaque here: SiftMatcher makes one in setReference() and hands it out through reference().
class Reference;

//! \brief Why a frame was fully matched instead of tracked (MatchStats::fallback).
enum class FallbackReason
{
  None,           //!< not fully matched: the frame was tracked (guided matching accepted)
  Disabled,       //!< tracking is off, or the geometry is not Homography (no point-to-point prediction)
  NoPrediction,   //!< no verified model of the previous frame: first frame after setReference(), or it failed
  TooFewTracked,  //!< guided matching verified fewer than max(minMatches, tracking.minInliers)
  InlierDrop,     //!< it verified fewer than tracking.minRetention × the previous frame's inliers
  LowInlierRatio, //!< fewer than tracking.minInlierRatio of the guided matches fit the verified model
};

//! Name of a fallback reason ("none", "disabled", "no-prediction", "too-few-tracked", "inlier-drop", "low-inlier-ratio").
std::string toString(FallbackReason reason);

//! \brief How a frame's correspondences were found (MatchStats::path).
enum class FramePath
{
  Followed, //!< reference patches aligned at their predicted positions, no SIFT detection (FollowOptions)
  Guided,   //!< SIFT detection, then guided matching around the predicted positions (TrackingOptions)
  Full      //!< SIFT detection, then matching against the whole reference
};

//! Name of a frame path ("followed", "guided", "full").
std::string toString(FramePath path);

//! \brief Why a frame was detected instead of followed (MatchStats::detectReason).
enum class DetectReason
{
  None,           //!< not detected: the frame was followed
  Disabled,       //!< following is off (FollowOptions::enabled, refine.enabled, Geometry::None) or features were given
  NoPrediction,   //!< no verified previous frame: the first after setReference(), resetTracking() or a failure
  RedetectCount,  //!< the previous followed frame returned < follow.redetectFraction of the last detected one's
  RedetectPeriod, //!< follow.redetectPeriod followed frames in a row
  TooFewAligned,  //!< the followed attempt verified fewer than max(minMatches, tracking.minInliers)
  RetentionDrop,  //!< ... fewer than tracking.minRetention of the previous frame's points that were candidates again
  LowInlierRatio, //!< ... fewer than tracking.minInlierRatio of its aligned patches fit the verified model
};

//! Name of a detect reason ("none", "disabled", "no-prediction", "redetect-count", "redetect-period",
//! "too-few-aligned", "retention-drop", "low-inlier-ratio").
std::string toString(DetectReason reason);

/*!
  \brief What the last SiftMatcher::match() call did; also filled when it threw TooFewCorrespondences.

  The count fields describe the matching whose correspondences were returned (or that failed): the alignment
  on a followed frame (keypoints = the aligned patches, currentKeypoints(); raw, ratio and mutual matches = the
  same), guided matching on a tracked frame, full matching otherwise. The follow* fields describe the followed
  attempt and the tracked* fields the guided one whenever it was made, so a fallback frame shows them all. Times
  are wall-clock ms of disjoint stages.
*/
struct MatchStats
{
  std::size_t referenceKeypoints = 0; //!< keypoints of the reference image
  //! SiftOptions::downscale the current images are detected at: the options', or 1 after a sparse reference
  double detectionScale = 0.0;
  std::size_t keypoints = 0; //!< keypoints of the current image
  std::size_t rawMatches =
      0; //!< current keypoints with a candidate (full: a nearest neighbour; tracked: one in the window)
  std::size_t ratioMatches = 0;  //!< ... passing the ratio test (tracked: and the descriptor-distance gate)
  std::size_t mutualMatches = 0; //!< ... passing the mutual / one-to-one check (= ratioMatches when it is off)
  /*!
    ... consistent with the geometric model (= returned correspondences on success, unless refinement dropped
    some: then #refined)
  */
  std::size_t inliers = 0;

  FramePath path = FramePath::Full;               //!< how the returned correspondences were found
  DetectReason detectReason = DetectReason::None; //!< why the frame was detected (None when followed)
  bool followAttempted = false;                   //!< alignment at predicted positions ran (followed, or rejected)
  /*!
    Homography model: of the first 64 candidates aligned two pyramid levels up (a basin 4× wider), those accepted
    (followCoarse) and those agreeing on the homography that then replaced the prediction (followCoarseInliers;
    0 when fewer than 12 agreed and the prediction was kept).
  */
  std::size_t followCoarse = 0;
  std::size_t followCoarseInliers = 0; //!< see followCoarse
  std::size_t followCandidates = 0;    //!< reference patches predicted inside the image and aligned (≤ maxPatches)
  std::size_t followRetained = 0;      //!< ... of them returned by the previous frame (the retention gate's base)
  std::size_t followAligned = 0;       //!< ... accepted by the alignment's gates (RefineStatus::Refined)
  std::size_t followInliers = 0;       //!< ... verified by the robust model
  double followMs = 0.0; //!< the followed attempt's candidates and alignment, ms (its verification: verifyMs)

  bool tracked = false;                           //!< true: guided matching was accepted for this frame
  FallbackReason fallback = FallbackReason::None; //!< why the frame was fully matched (None when tracked)
  bool guidedAttempted = false;                   //!< guided matching ran (tracked, or tried and rejected)
  std::size_t trackedMatches = 0;                 //!< guided matches before verification (0 without an attempt)
  std::size_t trackedInliers = 0;                 //!< ... verified by the model
  double windowPx = 0.0;                          //!< guided search radius, current-image px (0 without an attempt)
  /*!
    Largest distance, over the image corners and centre, between the prediction and the model verified on
    this frame (tracked or full), current-image px; −1 without a prediction. Sets the next window.
  */
  double predictionErrorPx = -1.0;

  /*
    photometric refinement (MatchOptions::refine; all 0/false when it is off). On a followed frame the alignment is
    the refinement: refined = inliers = the returned correspondences, refineRejected = the candidates the alignment
    refused (followCandidates − followAligned), and refineStatus counts every candidate's outcome (its Refined entry
    is followAligned, before verification).
  */
  std::size_t refined = 0;        //!< verified matches the refinement accepted (= returned unless #refineFallback)
  std::size_t refineRejected = 0; //!< verified matches it rejected (#inliers − #refined)
  //! Outcome of every verified match, indexed by static_cast<std::size_t>(RefineStatus) (Refined: = #refined).
  std::array<std::size_t, kRefineStatusCount> refineStatus{};
  /*!
    true: fewer than MatchOptions::minMatches were refined, so this frame returned the #inliers unrefined
    correspondences (the SIFT detections) instead.
  */
  bool refineFallback = false;

  double extractMs = 0.0; //!< image conversion + resize + SIFT + rescaling of the current image, ms
  double matchMs = 0.0;   //!< descriptor matching (guided attempt + full matching when it ran), ms
  double verifyMs = 0.0;  //!< geometric verification (every attempt), ms
  double refineMs = 0.0;  //!< photometric refinement (current image conversion + every patch), ms
  double totalMs = 0.0;   //!< the whole match() call, including the conversion to normalized correspondences, ms
};

//! \brief One returned match in full-resolution pixels (vpImagePoint: i = row v, j = column u), for drawing.
struct PixelMatch
{
  vpImagePoint current; //!< keypoint position in the current image
  vpImagePoint desired; //!< keypoint position in the reference image
};

/*!
  \brief Matches every current image against one reference and returns normalized correspondences.

  Pipeline per frame: grayscale → [downscale] → `cv::SIFT` on the whole image → keypoints back to
  full-resolution pixels → then either
  - tracked: predict the homography from the last verified ones, match each keypoint against the reference
    keypoints predicted within a window, verify; accepted only if the checks of TrackingOptions pass, or
  - full (first frame, after a failure, or when the tracked checks fail — MatchStats::fallback says why):
    ratio test [+ mutual/one-to-one check] against the whole reference (KD-tree or exhaustive), verify;
  → siftvs::SiftPoint (normalized x right / y down, scale = size / px, angle in rad). Every returned
  correspondence carries the measured keypoints of both images, whichever way it was matched.

  With MatchOptions::refine.enabled, every verified match is then refined photometrically (the reference
  keypoint's patch aligned into the current image, initial guess from the verified homography with
  Geometry::Homography, else from the keypoint pair): rejected ones are dropped, and the current side of each
  returned correspondence is where the reference keypoint's point is in the current image, with the scale
  and angle of the aligned patch; the desired side is unchanged. If fewer than minMatches are refined, the
  frame returns the unrefined correspondences (MatchStats::refineFallback).

  The reference is an immutable, shareable object, opaque to programs and held by
  `std::shared_ptr<const Reference>`: setReference(image) extracts one, reference() hands it out, and
  setReference(ptr) or the constructor from a pointer reuses it (e.g. extracted once by one matcher for
  several matchers in several threads).

  Errors (siftvs::Exception):
  - NotInitialized: match() before setReference();
  - InvalidArgument: bad options, empty image or unsupported pixel type, principal point outside the
    reference image (intrinsics for another resolution), current image size ≠ reference size, a shared
    reference made with other intrinsics or SiftOptions than this matcher's;
  - TooFewCorrespondences: fewer than MatchOptions::minMatches survive full matching (blank or untextured
    image, wrong scene). The message gives the per-stage counts, e.g. "only 0 keypoints in current image",
    and the rejected tracking attempt if there was one.

  After match() throws TooFewCorrespondences, lastStats() and currentKeypoints() describe the failed
  image (so it can be logged and drawn), lastMatches() is empty, the output vector is untouched and the
  next frame is fully matched (no prediction from before the failure). After setReference() throws, the
  previous reference is kept. One matcher is not thread-safe; matchers sharing a reference are independent.

  Copyable (the copy has the same settings, reference, buffers and tracking state) and movable; a moved-from
  matcher may only be destroyed or assigned to. The private state is allocated by the constructor (and a copy),
  never by match().
*/
class SiftMatcher
{
public:
  /*!
    \param cam intrinsics of both the reference and the current images (distortion ignored).
    \param siftOptions extraction settings. \param matchOptions matching settings.
    \throw siftvs::Exception (InvalidArgument) for bad options or non-positive px, py.
  */
  explicit SiftMatcher(const vpCameraParameters &cam, const SiftOptions &siftOptions = SiftOptions(),
                       const MatchOptions &matchOptions = MatchOptions());

  /*!
    \brief A matcher on a shared reference, with its camera and extraction settings.
    \throw siftvs::Exception (InvalidArgument) for a null reference or bad \p matchOptions;
      (TooFewCorrespondences) as setReference(std::shared_ptr<const Reference>).
  */
  explicit SiftMatcher(std::shared_ptr<const Reference> reference, const MatchOptions &matchOptions = MatchOptions());

  //! Releases the matcher (its share of the reference too).
  ~SiftMatcher();
  //! A copy with the same settings, reference, buffers and tracking state.
  SiftMatcher(const SiftMatcher &other);
  //! Becomes a copy of \p other (see the copy constructor).
  SiftMatcher &operator=(const SiftMatcher &other);
  //! Takes over \p other's state; \p other may then only be destroyed or assigned to.
  SiftMatcher(SiftMatcher &&other);
  //! Takes over \p other's state; \p other may then only be destroyed or assigned to.
  SiftMatcher &operator=(SiftMatcher &&other);

  //! Extracts the reference (desired) keypoints from a grayscale image (a new reference owned by this matcher).
  void setReference(const vpImage<unsigned char> &I);
  //! Extracts the reference keypoints from a CV_8UC1, BGR or BGRA image.
  void setReference(const cv::Mat &image);
  /*!
    \brief Uses an existing reference (no extraction); it may be shared with other matchers and threads.
    \throw siftvs::Exception (InvalidArgument) for a null pointer, or a reference made with other intrinsics
      or SiftOptions than this matcher's; (TooFewCorrespondences) if it has fewer than minMatches keypoints.
  */
  void setReference(std::shared_ptr<const Reference> reference);
  //! True once setReference() has succeeded.
  bool hasReference() const;
  //! The reference in use (null before setReference()); hand it to other matchers to share the extraction.
  std::shared_ptr<const Reference> reference() const;

  //! Matches a grayscale current image; one Correspondence per inlier, current = this image, desired = reference.
  Correspondences match(const vpImage<unsigned char> &I);
  //! Matches a CV_8UC1, BGR or BGRA current image.
  Correspondences match(const cv::Mat &image);
  //! As match(I), writing into \p out; passing the same vector every call reuses its allocation.
  void match(const vpImage<unsigned char> &I, Correspondences &out);
  //! As match(image), writing into \p out; passing the same vector every call reuses its allocation.
  void match(const cv::Mat &image, Correspondences &out);

  //! Forgets the tracking state: the next match() is fully matched (FallbackReason::NoPrediction), e.g. after a cut.
  void resetTracking();

  //! Counts, timings and the tracked/fallback decision of the last match() call.
  const MatchStats &lastStats() const;
  //! Reference keypoints, full-resolution pixels (OpenCV convention: degrees, diameter); empty without a reference.
  const std::vector<cv::KeyPoint> &referenceKeypoints() const;
  //! Keypoints of the last current image, full-resolution pixels.
  const std::vector<cv::KeyPoint> &currentKeypoints() const;
  /*!
    Last returned matches as (index into currentKeypoints(), index into referenceKeypoints()), in output order.
    With refinement, only the refined ones; the current index is still the SIFT detection the match was made
    with, while the returned current point is the refined one.
  */
  const std::vector<std::pair<int, int>> &lastMatches() const;
  /*!
    Last returned matches as pixel positions, in output order (builds a new vector): the reference keypoint and
    the returned current position (the refined one when the correspondences were refined).
  */
  std::vector<PixelMatch> lastPixelMatches() const;
  /*!
    Last verified model, reference → current pixels (3×3 CV_64F); empty with Geometry::None or after a failure.
    With Geometry::Fundamental it is F, or the homography when no F could be estimated (a view without
    parallax, e.g. the reference itself).
  */
  const cv::Mat &lastModel() const;

  //! Camera intrinsics used for normalization.
  const vpCameraParameters &cameraParameters() const;
  //! Extraction settings given to the constructor (a reference must be made with these).
  const SiftOptions &siftOptions() const;
  /*!
    The settings the current images are detected with: siftOptions(), or with downscale 1 after a sparse
    reference (SiftOptions::sparseKeypoints).
  */
  const SiftOptions &detectionOptions() const;
  //! Matching settings in use.
  const MatchOptions &matchOptions() const;

private:
  //! The stages, buffers and tracking state (defined in the library's sources).
  struct Impl;
  //! The tests' access to the state of the internal stages (the library's src/perception/SiftMatcherInternals.h).
  friend struct SiftMatcherInternals;

  std::unique_ptr<Impl> m_impl; //!< never null, except in a moved-from matcher
};

/*!
  \brief The loop's counts and times of one match: keypoints; candidate matches (guided ones when the
  frame was tracked, else the mutual ones); the correspondences returned (the refined ones when the
  refinement ran without falling back); tracked and why not (static text); extract, match and verify
  times, ms (verify includes the refinement). The render time is left 0: the caller adds the camera's.
*/
control::ObservationStats observationStats(const MatchStats &stats);

} // namespace siftvs::perception


//! The names of FramePath, for logs.
template <>
struct siftvs::EnumNames<siftvs::perception::FramePath>
{
  using E = siftvs::perception::FramePath;          //!< the enum named
  static constexpr const char *what = "frame path"; //!< for error messages
  //! one name each
  static constexpr std::array<EnumName<E>, 3> table = {
      {{E::Followed, "followed"}, {E::Guided, "guided"}, {E::Full, "full"}}};
};

//! The names of DetectReason, for logs.
template <>
struct siftvs::EnumNames<siftvs::perception::DetectReason>
{
  using E = siftvs::perception::DetectReason;          //!< the enum named
  static constexpr const char *what = "detect reason"; //!< for error messages
  //! one name each
  static constexpr std::array<EnumName<E>, 8> table = {{{E::None, "none"},
                                                        {E::Disabled, "disabled"},
                                                        {E::NoPrediction, "no-prediction"},
                                                        {E::RedetectCount, "redetect-count"},
                                                        {E::RedetectPeriod, "redetect-period"},
                                                        {E::TooFewAligned, "too-few-aligned"},
                                                        {E::RetentionDrop, "retention-drop"},
                                                        {E::LowInlierRatio, "low-inlier-ratio"}}};
};

//! The names of FallbackReason, for logs.
template <>
struct siftvs::EnumNames<siftvs::perception::FallbackReason>
{
  using E = siftvs::perception::FallbackReason;          //!< the enum named
  static constexpr const char *what = "fallback reason"; //!< for error messages
  //! one name each
  static constexpr std::array<EnumName<E>, 6> table = {{{E::None, "none"},
                                                        {E::Disabled, "disabled"},
                                                        {E::NoPrediction, "no-prediction"},
                                                        {E::TooFewTracked, "too-few-tracked"},
                                                        {E::InlierDrop, "inlier-drop"},
                                                        {E::LowInlierRatio, "low-inlier-ratio"}}};
};

#endif
