/*!
  \file Options.h
  \brief Tuning knobs of siftvs::perception: SIFT extraction (accuracy/compute trade-off), matching, tracking,
  photometric refinement; and the refinement outcomes (RefineStatus) that MatchStats counts.

  Every default is the measured choice of docs/perception.md ("Camera rate by default"); validate() states
  the accepted ranges, and SiftMatcher's constructors (and the library's internal stages) call it.
*/
#ifndef SIFTVS_PERCEPTION_OPTIONS_H
#define SIFTVS_PERCEPTION_OPTIONS_H

#include <cstddef>
#include <string>

#include <siftvs/EnumNames.h>

namespace siftvs::perception
{

/*!
  \brief SIFT detector/descriptor settings (OpenCV 4.6 `cv::SIFT`), plus the detection downscale.

  The accuracy/compute trade-off is driven by #downscale (the effective knob), #maxFeatures and
  #octaveLayers. The reference and the current images must be extracted with the same settings
  (scales are compared between them), which SiftMatcher enforces.
*/
struct SiftOptions
{
  int octaveLayers =
      3; //!< layers per octave (OpenCV nOctaveLayers), >= 1; 2 is 13 % faster but loses accuracy under zoom (docs/perception.md)
  /*!
    Keep at most this many keypoints, strongest |DoG| response first; 0 = all, >= 0. OpenCV applies it before
    computing descriptors (~10 µs each), so it saves extraction time. Default 1000: measured at 640×480 and
    downscale 0.5 (1650 keypoints), extraction is 27 % cheaper and the kept, strongest keypoints are better
    localised (median transfer error 0.107 px instead of 0.118 px on the rendered sequence); the price is
    40 % of the correspondences (~670 instead of ~1100 verified), which the moment features average anyway.
    With fewer keypoints (320×240, the synthetic test textures) it changes nothing.
  */
  int maxFeatures = 1000;
  /*!
    Detect on the image resized by this factor (cv::resize INTER_AREA), in (0, 1]; keypoints are returned in
    full-resolution pixels. OpenCV's SIFT doubles its input first, so at 1 its first octave has 4× the
    input's area: the dearest part of the extraction. Default 0.6: the smallest factor whose correspondences
    are still as well localised as at 1 (measured at 640×480 with the default budget on the rendered
    sequence: median transfer error 0.091 px at 0.6, 0.107 px at 0.5, 0.092 px at 1 without budget; scale
    and angle errors as at 1 or better), at half the extraction time of 1 with the same budget and a fifth
    of the previous default's (docs/perception.md).
  */
  double downscale = 0.6;
  double contrastThreshold = 0.04; //!< DoG contrast threshold (OpenCV units, divided by octaveLayers internally), >= 0
  double edgeThreshold = 10.0;     //!< principal-curvature ratio limit for edge rejection, >= 1
  double sigma = 1.6;              //!< Gaussian sigma of the first octave, in pixels of the detection image, > 0
  /*!
    Remove OpenCV 4.6's +0.25 px bias on keypoint positions (its doubled first octave is made by a
    half-pixel-centred resize but mapped back with a plain ×0.5). Measured: a 180° flip gives
    u + u' − (W − 1) = +0.49 px instead of 0. Turn off only with an OpenCV built with
    `enable_precise_upscale` (OpenCV >= 4.8), which fixes it at the source.
  */
  bool correctUpsamplingOffset = true;
  /*!
    Sparse references (a small object on a plain desk, a few hundred keypoints): when the reference image gives
    fewer than this many keypoints at #downscale < 1, it is detected again at full resolution (downscale 1), and
    the matcher detects the current frames at 1 too (MatchStats::detectionScale says which; SiftMatcher::
    detectionOptions()). 0: never. Default 300, measured on the sparse scene (a 14 × 10.5 cm package, 6 % of a
    640×480 image, 0.45 m away): 0.6 gives 117 reference keypoints and 86 verified matches at a start 20 mm and
    20° off, 1 gives 404 and 228; the poster and tabletop references give 775–1000 at 0.6 and are unchanged
    (docs/perception.md, "Sparse scenes"). Following by alignment pays the full-resolution detection only when
    it detects.
  */
  int sparseKeypoints = 300;
};

//! True when \p a and \p b extract identical keypoints (every field equal).
bool operator==(const SiftOptions &a, const SiftOptions &b);
//! Negation of operator==.
bool operator!=(const SiftOptions &a, const SiftOptions &b);

//! \brief Model used to reject outlier matches (the servoed target is planar, so Homography fits best).
enum class Geometry
{
  None,       //!< keep every match that passed the ratio (and mutual) test
  Homography, //!< robust homography, reference → current pixels (planar scene or pure rotation)
  Fundamental //!< robust fundamental matrix (any rigid scene; weaker, an outlier on its epipolar line passes)
};

//! \brief How full (unguided) matching searches the reference descriptors.
enum class FullMatcher
{
  /*! Exact: every current descriptor against every reference one, with a true mutual check.
      Cost ∝ n_cur × n_ref (measured 23–47 ms for 1650 × 1673 descriptors). */
  Exhaustive,
  /*! Approximate: best-bin-first search of a KD-tree over the reference descriptors, built once with the
      reference, MatchOptions::kdTreeChecks distance evaluations per query; mutualCheck
      becomes a one-to-one check. Measured at 640×480 (1650 × 1673 descriptors): ~20× cheaper than
      Exhaustive, 4 % fewer inliers. */
  KdTree
};

//! \brief Robust estimator of the geometric model (OpenCV calib3d). All are deterministic (fixed seeds).
enum class Estimator
{
  Ransac,      //!< classic RANSAC (cv::RANSAC / cv::FM_RANSAC) + Levenberg–Marquardt refinement
  UsacDefault, //!< OpenCV 4.6 USAC, LO-RANSAC (cv::USAC_DEFAULT)
  UsacFast,    //!< USAC with fewer local-optimisation iterations, earlier termination (cv::USAC_FAST)
  UsacAccurate //!< USAC with graph-cut RANSAC (cv::USAC_ACCURATE)
};

/*!
  \brief Guided matching on tracked frames: predict where every reference keypoint is in the current image
  from the last verified homographies and match each current keypoint only against reference keypoints
  predicted within a window around it.

  A tracked frame is accepted only if its verified matches pass all three tests below; otherwise the same
  frame is fully matched (MatchStats::fallback says why). Detection always runs on the whole current
  image, so every returned keypoint carries its measured position, scale and orientation; the prediction
  only chooses which reference keypoints a current keypoint is compared with.
  Needs Geometry::Homography (a fundamental matrix predicts no point positions).
*/
struct TrackingOptions
{
  bool enabled = true; //!< false: every frame is fully matched (FallbackReason::Disabled)
  /*!
    true: predict H_k = H_{k−1} H_{k−2}⁻¹ H_{k−1} (constant image velocity) when the two previous frames were
    both verified, else H_{k−1}; false: always H_{k−1}. A converging servo moves by a shrinking fraction of
    its error each period, so constant velocity leaves ~(1 − decay) of the motion as prediction error
    instead of all of it.
  */
  bool constantVelocity = true;
  /*!
    Smallest search radius around a predicted position, in full-resolution pixels of the current image, > 0.
    10 px is about 10× the late-sequence prediction error and still holds ~1 reference candidate per
    keypoint on average (1000 reference keypoints at 640×480).
  */
  double windowPx = 10.0;
  /*!
    The radius grows by this many times the previous frame's prediction error (MatchStats::predictionErrorPx),
    >= 0: fast, still-predictable motion keeps being tracked with a wider window.
  */
  double windowGrowth = 1.5;
  double maxWindowPx = 40.0; //!< radius cap in full-resolution pixels, >= windowPx; wider costs more per frame
  /*!
    A guided match must also be this close in descriptor space (L2, OpenCV SIFT units: every descriptor has a
    norm of about 512), > 0. Windows often hold one candidate, where the ratio test cannot judge; measured on
    the default target: verified matches 99 % < 221, max 258; unrelated pairs 1 % < 390.
  */
  double maxDescriptorDistance = 300.0;
  /*!
    Accept a tracked frame only with at least max(MatchOptions::minMatches, minInliers) verified matches,
    >= 1. Guards against a prediction that found only a few (possibly chance) candidates.
  */
  int minInliers = 30;
  /*!
    ... and at least this fraction of the previous frame's verified matches, in [0, 1]. A wrong prediction
    (jump) or a sudden occlusion shows as a drop; smooth motion changes the count by a few % per frame.
  */
  double minRetention = 0.7;
  /*!
    ... and at least this fraction of the guided matches verified by the model, in [0, 1]. Measured ~99 %
    when the prediction holds; chance candidates of a wrong prediction mostly disagree with any one model.
  */
  double minInlierRatio = 0.5;
};

/*!
  \brief Photometric refinement of every verified correspondence (docs/perception.md,
  "Photometric refinement of the correspondences").

  The square patch of reference pixels around each reference keypoint is aligned into the current image by
  Gauss–Newton on a local affine map with gain and bias, so that the current side of the correspondence is
  the image of the reference keypoint's own point instead of the position SIFT re-detects there (which
  carries a per-keypoint offset in position and scale whenever the two images differ photometrically).
  The reference side is unchanged. Positions are full-resolution pixels; grey levels are 0–255.
*/
struct RefineOptions
{
  //! Refine the verified matches in SiftMatcher::match() (on by default: docs/perception.md, "Photometric
  //! refinement of the correspondences", has what it does to each method and what it costs).
  bool enabled = true;
  /*!
    Patch half side h in reference pixels, in [1, 32]: the patch is the (2h + 1)² reference pixels around the
    keypoint. Cost and noise averaging grow as (2h + 1)².
  */
  int halfSizePx = 8;
  int maxIterations = 12; //!< Gauss–Newton iterations before NoConvergence, in [1, 100]
  //! Converged when the last step moves no corner of the patch by more than this, current-image px, > 0.
  double convergencePx = 0.005;
  //! Smallest zero-mean normalised cross-correlation of the aligned patch with the reference one, in [−1, 1].
  double minCorrelation = 0.85;
  //! Largest distance of the refined centre from the initial guess, current-image px, > 0.
  double maxShiftPx = 3.0;
  /*!
    Largest relative change of the local scale sqrt(det A) from the initial guess's, in (0, 1): rejects
    alignments that shrank or blew up the patch.
  */
  double maxScaleChange = 0.3;
  /*!
    Flat-patch threshold, grey levels per current-image px, >= 0 (added: a cheap test before iterating). The
    smallest eigenvalue of the translation block of JᵀJ divided by the number of samples (the mean squared
    gradient along the weakest direction, predicted from the reference through the guess) must reach
    minGradient². Below it the position is not determined by the image (a flat or one-dimensional patch: an
    edge slides along itself).
  */
  double minGradient = 2.0;
  /*!
    Largest predicted standard deviation of the refined position along its worst direction, current-image px,
    > 0 (added): σ_r·sqrt(λ_max(A·(H0⁻¹)_cc·Aᵀ))/g from the fit's residual σ_r and the normal equations. It sees
    what minGradient cannot: the noise actually present and the coupling of the position with the affine part
    (a patch whose texture lies off its centre). Measured with static noise σ = 12 grey levels on the synthetic
    texture: such patches reach 0.1–0.25 px of standard deviation, errors beyond 1 px, and biases up to half
    their standard deviation (the estimate is no longer linear in the noise there). Noise-free images
    give 0.005–0.02 px, so the default only drops noise-dominated patches.
  */
  double maxPositionSigmaPx = 0.2;
  /*!
    Reference pyramid levels, in [0, 4] (added): a patch whose guess shrinks it by s = sqrt(det A) < 0.71 is
    aligned with the reference halved round(−log2 s) times, at most this many, so that the reference holds no
    detail the current image has lost; 2 covers a zoom out to 1/3. An enlarged patch stays on the full-size
    images (measured more precise: PatchRefiner). Nothing changes for s ≥ 0.71.
  */
  int scaleLevels = 2;
};

/*!
  \brief Following by alignment (docs/perception.md, "Following by alignment"): after a verified frame, the
  next frame's correspondences come from aligning reference patches at their predicted positions, with no SIFT
  detection on that frame.

  Every reference keypoint predicted inside the current image with a margin is a candidate (not only the ones
  matched last time, so the set grows back as the view changes), taken in a fixed order that spreads them over
  the reference image (the strongest keypoint of each cell of a grid first, then the second of each, …) up to
  #maxPatches. A patch aligned on the previous frame is predicted from there (its position and local map moved by
  the predicted frame-to-frame motion); any other from the predicted model: the verified homographies with constant
  image velocity (TrackingOptions::constantVelocity), or with Geometry::Fundamental the dominant plane's (a RANSAC
  homography of each frame's correspondences), corrected by a coarse alignment of the first 64 candidates.
  Each patch is aligned by the photometric refinement (RefineOptions, its correlation and uncertainty gates
  included), then the aligned positions are verified by the robust model (MatchOptions::geometry) and the frame is
  accepted only with the tracking gates: at least max(minMatches, tracking.minInliers) inliers, at least
  tracking.minRetention of the previous frame's correspondences that were candidates again, and at least
  tracking.minInlierRatio of the aligned patches verified. Otherwise the same frame is detected and matched as
  when following is off (MatchStats::detectReason says why). Needs refine.enabled.
*/
struct FollowOptions
{
  //! false: every frame is detected (MatchStats::detectReason = DetectReason::Disabled); also with tracking.enabled false
  bool enabled = true;
  /*!
    Candidates aligned per followed frame, >= 1; cost grows linearly with it. 1000, the reference's own keypoint
    budget (SiftOptions::maxFeatures), tries every reference keypoint in view: measured on the rendered 640×480
    sequence, 893 correspondences a followed frame in 3.9 ms, against 394 in 1.9 ms with 400 (the same error
    per correspondence, and the features' noise falls as 1/√N).
  */
  int maxPatches = 1000;
  /*!
    Smallest distance of a candidate's predicted position from the image border, current px, >= 0, added to the
    patch's own predicted half extent: a patch that may leave the image is not tried (after the coarse
    correction the prediction is good to a fraction of a pixel).
  */
  double marginPx = 1.0;
  /*!
    Re-detect on the next frame when a followed frame returns fewer than this fraction of the correspondences
    of the last detected frame (at most #maxPatches), in [0, 1]: the view has changed enough that detection may
    find what the prediction no longer reaches.
  */
  double redetectFraction = 0.5;
  /*!
    Also re-detect after this many followed frames in a row, >= 0 (0: never on a period). Following needs no
    fresh detection to stay accurate (each patch is aligned to the reference itself, so nothing drifts).
  */
  int redetectPeriod = 0;
  /*!
    Cell side of the grid that orders the candidates, reference px, > 0: 640×480 has 48 cells of 80 px, so the
    first 48 candidates cover the whole reference.
  */
  double orderCellPx = 80.0;
};

/*!
  \brief Outcome of the photometric refinement of one verified match (RefineOptions): Refined, or why the patch
  was rejected. MatchStats::refineStatus counts them per frame.
*/
enum class RefineStatus
{
  Refined,             //!< converged and passed every check
  BadGuess,            //!< the initial guess is not finite or its A has det <= 0
  OutsideImage,        //!< a sample (or an interpolation tap of one) falls outside the reference or current image
  FlatPatch,           //!< too little gradient (RefineOptions::minGradient) or singular normal equations
  NoConvergence,       //!< no convergence within RefineOptions::maxIterations
  ShiftTooLarge,       //!< the centre moved more than RefineOptions::maxShiftPx from the guess
  ScaleChangeTooLarge, //!< sqrt(det A) changed by more than RefineOptions::maxScaleChange (or det A <= 0)
  NonPositiveGain,     //!< gain <= 0 (contrast inverted: not the same surface)
  LowCorrelation,      //!< ZNCC of the aligned patch below RefineOptions::minCorrelation (occlusion, wrong match)
  Uncertain            //!< predicted position std above RefineOptions::maxPositionSigmaPx (noise on weak texture)
};

//! Number of RefineStatus values (size of per-status histograms, indexed by static_cast<std::size_t>(status)).
constexpr std::size_t kRefineStatusCount = 10;

//! Name of a status ("refined", "bad-guess", "outside-image", "flat-patch", "no-convergence", "shift-too-large",
//! "scale-change-too-large", "non-positive-gain", "low-correlation", "uncertain"), for logs.
std::string toString(RefineStatus status);

/*!
  \brief Descriptor matching and outlier rejection settings.
*/
struct MatchOptions
{
  double ratio = 0.8;      //!< Lowe's ratio test d1 < ratio·d2 (L2 descriptor distances), in (0, 1]
  bool mutualCheck = true; //!< also require the reference keypoint's nearest current keypoint to be the same one
  Geometry geometry = Geometry::Homography; //!< outlier model
  double ransacThresholdPx =
      2.0; //!< inlier distance in full-resolution pixels (transfer error or epipolar distance), > 0
  double ransacConfidence = 0.995; //!< robust estimator confidence, in (0, 1)
  int ransacMaxIterations = 2000;  //!< robust estimator iteration cap, >= 1
  /*!
    Geometry::Fundamental only: a homography is fitted as well (same threshold), and the fundamental
    matrix's inliers are kept only when they outnumber the homography's by more than this fraction, >= 0;
    otherwise the homography's are. Near the reference pose the baseline vanishes and F is not
    determined (with no motion every skew-symmetric F fits every correct match), so RANSAC picks the F
    that also fits the wrong matches on lines through its epipole; the view then has too little parallax for F to
    check anything, and off-plane points are within the homography's threshold anyway (docs/perception.md,
    "The fundamental matrix near the goal").
    A very large value always keeps the homography's inliers; 0 keeps F's unless H explains at least as many.
  */
  double fundamentalMinGain = 0.1;
  int minMatches = 8; //!< fewer final correspondences than this is an error, >= 1 (the model needs 4 or 15 anyway)
  FullMatcher fullMatcher = FullMatcher::KdTree; //!< search used when a frame is not tracked
  /*!
    KdTree: distance evaluations per query before the search stops, >= 1; cost grows linearly with it.
    Measured on SIFT descriptors of a 640×480 pair: the exact nearest neighbour of 81 % (8 checks), 91 % (32)
    and 100 % (256) of the distinctive queries (those passing the ratio test exactly).
  */
  int kdTreeChecks = 32;
  /*!
    Robust estimator. Default UsacFast: measured 0.2 ms instead of RANSAC's 0.45–0.6 ms for 700–1100 matches
    at 640×480, with the same inliers (± 1 %) and model accuracy.
  */
  Estimator estimator = Estimator::UsacFast;
  TrackingOptions tracking; //!< guided matching on tracked frames
  RefineOptions refine;     //!< photometric refinement of the verified correspondences
  FollowOptions follow;     //!< following by alignment, without detection, after a verified frame
};

//! Checks every field of \p options; \throw siftvs::Exception (InvalidArgument) naming the first bad field.
void validate(const SiftOptions &options);

//! Checks every field of \p options (tracking, refine and follow included); \throw siftvs::Exception (InvalidArgument) naming the first bad field.
void validate(const MatchOptions &options);

//! Checks every field of \p options; \throw siftvs::Exception (InvalidArgument) naming the first bad field.
void validate(const RefineOptions &options);

//! Name of a geometry model ("none", "homography", "fundamental"), for logs.
std::string toString(Geometry geometry);

//! Name of a full matcher ("exhaustive", "kd-tree"), for logs.
std::string toString(FullMatcher matcher);

//! Name of an estimator ("ransac", "usac-default", "usac-fast", "usac-accurate"), for logs.
std::string toString(Estimator estimator);

//! Smallest number of matches the model's estimator accepts (0 for None, 4 for Homography, 15 for Fundamental).
int minimumModelMatches(Geometry geometry);

} // namespace siftvs::perception


//! The names of Geometry, as `--geometry` takes them and the logs write them.
template <>
struct siftvs::EnumNames<siftvs::perception::Geometry>
{
  using E = siftvs::perception::Geometry;         //!< the enum named
  static constexpr const char *what = "geometry"; //!< for error messages
  //! one name each
  static constexpr std::array<EnumName<E>, 3> table = {
      {{E::None, "none"}, {E::Homography, "homography"}, {E::Fundamental, "fundamental"}}};
};

//! The names of FullMatcher, as `--full-matcher` takes them and the logs write them.
template <>
struct siftvs::EnumNames<siftvs::perception::FullMatcher>
{
  using E = siftvs::perception::FullMatcher;          //!< the enum named
  static constexpr const char *what = "full matcher"; //!< for error messages
  //! one name each
  static constexpr std::array<EnumName<E>, 2> table = {{{E::Exhaustive, "exhaustive"}, {E::KdTree, "kd-tree"}}};
};

//! The names of Estimator, as `--estimator` takes them and the logs write them.
template <>
struct siftvs::EnumNames<siftvs::perception::Estimator>
{
  using E = siftvs::perception::Estimator;         //!< the enum named
  static constexpr const char *what = "estimator"; //!< for error messages
  //! one name each
  static constexpr std::array<EnumName<E>, 4> table = {{{E::Ransac, "ransac"},
                                                        {E::UsacDefault, "usac-default"},
                                                        {E::UsacFast, "usac-fast"},
                                                        {E::UsacAccurate, "usac-accurate"}}};
};

//! The names of RefineStatus, for logs.
template <>
struct siftvs::EnumNames<siftvs::perception::RefineStatus>
{
  using E = siftvs::perception::RefineStatus;              //!< the enum named
  static constexpr const char *what = "refinement status"; //!< for error messages
  //! one name each
  static constexpr std::array<EnumName<E>, 10> table = {{{E::Refined, "refined"},
                                                         {E::BadGuess, "bad-guess"},
                                                         {E::OutsideImage, "outside-image"},
                                                         {E::FlatPatch, "flat-patch"},
                                                         {E::NoConvergence, "no-convergence"},
                                                         {E::ShiftTooLarge, "shift-too-large"},
                                                         {E::ScaleChangeTooLarge, "scale-change-too-large"},
                                                         {E::NonPositiveGain, "non-positive-gain"},
                                                         {E::LowCorrelation, "low-correlation"},
                                                         {E::Uncertain, "uncertain"}}};
};

#endif
