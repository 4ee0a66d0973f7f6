#include <siftvs/perception/SiftMatcher.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <string>

#include <siftvs/Exception.h>

#include "GeometricVerifier.h"
#include "GuidedMatcher.h"
#include "ImageInput.h"
#include "KeyPointConversion.h"
#include "Numeric.h"
#include "PatchFollower.h"
#include "PatchRefiner.h"
#include "RatioMatcher.h"
#include "Reference.h"
#include "SiftExtractor.h"
#include "SiftMatcherInternals.h"

namespace siftvs::perception
{

namespace
{

using Clock = std::chrono::steady_clock;

// milliseconds between two steady_clock instants
double msBetween(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// "W×H" for messages
std::string sizeString(const cv::Size &s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

// validates before the matcher members copy fields out of the options, so the message names MatchOptions
const MatchOptions &validated(const MatchOptions &options)
{
  validate(options);
  return options;
}

// the reference of the pointer constructor, refused when null before any member uses it
const Reference &nonNull(const std::shared_ptr<const Reference> &reference)
{
  if (!reference) {
    throw Exception(Exception::Code::InvalidArgument, "SiftMatcher: the reference is null");
  }
  return *reference;
}

// H applied to a pixel
cv::Point2d transfer(const cv::Matx33d &H, const cv::Point2d &p)
{
  const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

// largest displacement between two homographies' images of the reference corners and centre, px
double modelDistancePx(const cv::Matx33d &A, const cv::Matx33d &B, const cv::Size &size)
{
  const double w = size.width - 1.0;
  const double h = size.height - 1.0;
  double worst = 0.0;
  for (const cv::Point2d &p :
       {cv::Point2d(0, 0), cv::Point2d(w, 0), cv::Point2d(0, h), cv::Point2d(w, h), cv::Point2d(0.5 * w, 0.5 * h)}) {
    const double d = cv::norm(transfer(A, p) - transfer(B, p));
    worst = std::isfinite(d) ? std::max(worst, d) : HUGE_VAL;
  }
  return worst;
}

const std::vector<cv::KeyPoint> kNoKeypoints; // referenceKeypoints() before any reference

// the followed frame's coarse alignment: levels up (4× the basin at 640×480, whose level 2 is 160×120), how many
// patches (the first of every cell of the candidate order and some), and how many must agree on a homography
constexpr int kCoarseLevels = 2;
constexpr std::size_t kCoarsePatches = 64;
constexpr int kCoarseMinInliers = 12;
constexpr double kCoarseThresholdPx = 3.0; // its RANSAC threshold: a coarse position is good to ~0.1 level px

// the gates of the coarse alignment, in full-size px: the shift 2^levels times the fine one, the precision looser,
// the flatness test the fine one's per level px
RefineOptions coarseOptions(const RefineOptions &fine)
{
  RefineOptions o = fine;
  const double scale = std::ldexp(1.0, kCoarseLevels);
  o.maxShiftPx = fine.maxShiftPx * scale;
  o.convergencePx = fine.convergencePx * scale;
  o.maxPositionSigmaPx = fine.maxPositionSigmaPx * scale;
  o.maxIterations = std::max(fine.maxIterations, 20);
  o.minGradient = fine.minGradient / scale; // the fine gate per level px: fine texture has averaged out up there
  return o;
}

} // namespace

// names for logs
std::string toString(FallbackReason reason) { return nameOf(reason); }

// names for logs
std::string toString(FramePath path) { return nameOf(path); }

// names for logs
std::string toString(DetectReason reason) { return nameOf(reason); }

/*!
  What a SiftMatcher holds: its settings, the stages it runs, their per-frame buffers and the tracking state.
  Allocated once by the matcher's constructor (and copied with it); every member function of SiftMatcher
  that does work forwards to the one here of the same name.
*/
struct SiftMatcher::Impl
{
  //! The sub-objects validate their own options; px, py are checked here because normalization divides by them.
  Impl(const vpCameraParameters &cam, const SiftOptions &siftOptions, const MatchOptions &matchOptions);

  //! See SiftMatcher::setReference(std::shared_ptr<const Reference>).
  void setReference(std::shared_ptr<const Reference> reference);
  //! See SiftMatcher::resetTracking().
  void resetTracking();
  //! See SiftMatcher::referenceKeypoints().
  const std::vector<cv::KeyPoint> &referenceKeypoints() const;
  //! See SiftMatcher::lastPixelMatches().
  std::vector<PixelMatch> lastPixelMatches() const;

  //! Shared body of the match() overloads; \p conversionMs is the time already spent converting the input;
  //! \p given, when not null, holds the current image's keypoints and descriptors, not extracted again.
  void matchGray(const cv::Mat &gray, double conversionMs, Correspondences &out,
                 const ExtractedFeatures *given = nullptr);
  //! Whether this frame may be followed, or why it is detected (m_stats.detectReason).
  bool mayFollow(bool featuresGiven);
  //! The followed attempt: candidates aligned, verified, gated; true when the frame counts as followed.
  bool tryFollowed(const cv::Mat &gray);
  //! The prediction of a followed frame from the verified history.
  FollowPrediction followPrediction() const;
  //! The coarse alignment of the first candidates; corrects \p prediction's homography when enough agree.
  void correctCoarsely(FollowPrediction &prediction, const cv::Size &imageSize);
  //! After a returned frame: the follower's memory, the next prediction's plane and the re-detection schedule.
  void commitFollowing();
  //! Geometry::Fundamental: the dominant plane of the frame's correspondences (refined or detected) into the history.
  void commitPlane(bool refined);
  //! The homography the last frame's points are moved from (m_H1, or m_plane with relief).
  const cv::Matx33d &lastPlane() const;
  //! Extraction (or \p given's copy), then tracked or full matching; a TooFewCorrespondences throw also
  //! resets the tracking state.
  void extractAndMatch(const cv::Mat &gray, double conversionMs, Clock::time_point tStart,
                       const ExtractedFeatures *given);
  //! The correspondences of m_matches into m_corrBuffer, at the refined positions when \p refined.
  void fillCorrespondences(bool refined);
  //! Guided matching + verification + the acceptance checks; true when the frame counts as tracked.
  bool tryTracked(const cv::Size &imageSize);
  //! Full matching + verification; throws TooFewCorrespondences when too few survive.
  void matchFull();
  //! The homography predicted for this frame from the verified history.
  cv::Matx33d predictedModel() const;
  //! Refines every verified match into m_refinedMatches/m_refinedPatches; true when enough survive to be used.
  bool refineMatches(const cv::Mat &gray);
  //! Remembers this frame's verified model and inlier count for the next prediction.
  void commitTracking(const cv::Size &imageSize);
  //! Throws TooFewCorrespondences with the per-stage counts when \p count < \p needed.
  void requireAtLeast(std::size_t count, std::size_t needed, const char *stage) const;

  vpCameraParameters m_cam;
  MatchOptions m_matchOptions;
  SiftExtractor m_extractor;
  RatioMatcher m_ratioMatcher;
  IndexRatioMatcher m_indexMatcher;
  GuidedMatcher m_guidedMatcher;
  GeometricVerifier m_verifier;
  PatchRefiner m_refiner;
  PatchFollower m_follower;

  std::shared_ptr<const Reference> m_reference;

  cv::Mat m_grayBuffer; //!< colour-to-gray conversion buffer
  std::vector<cv::KeyPoint> m_curKeypoints;
  cv::Mat m_curDescriptors;
  std::vector<std::pair<int, int>> m_matches;
  cv::Mat m_model;
  Correspondences m_corrBuffer;                      //!< output buffer swapped with the caller's vector
  std::vector<std::pair<int, int>> m_refinedMatches; //!< the refined subset of m_matches (swapped in when used)
  std::vector<RefinedPatch> m_refinedPatches;        //!< one per refined match
  std::vector<cv::Point2d> m_refineTargets;          //!< per verified match: its reference keypoint, px
  std::vector<PatchGuess> m_refineGuesses;           //!< its initial guess in the current image
  std::vector<RefinedPatch> m_refineResults;         //!< its alignment (refined or not)
  MatchStats m_stats;

  // tracking state: the verified homographies of the last two frames (if they were consecutive successes)
  int m_history = 0; //!< how many of m_H1, m_H2 are valid (0, 1 or 2)
  cv::Matx33d m_H1;  //!< model of the previous frame
  cv::Matx33d m_H2;  //!< model of the frame before it
  std::size_t m_lastInliers = 0;
  double m_lastPredictionErrorPx = 0.0; //!< of the previous frame, 0 when it had no prediction
  cv::Matx33d m_prediction;             //!< this frame's prediction (valid when m_stats.guidedAttempted)

  // following state
  RefineOptions m_coarseOptions;             //!< the coarse alignment's gates (wider basin, looser precision)
  std::vector<cv::Point2d> m_coarseTargets;  //!< the coarse alignment's patches, reference px
  std::vector<PatchGuess> m_coarseGuesses;   //!< their guesses
  std::vector<RefinedPatch> m_coarseResults; //!< their alignments
  std::vector<unsigned char> m_coarseMask;   //!< its RANSAC mask
  std::vector<int> m_followIndex;            //!< per aligned patch of a followed attempt: its candidate number
  std::vector<RefinedPatch> m_followAligned; //!< the aligned patches of a followed attempt
  std::vector<cv::Point2f> m_planeRef;       //!< scratch of the homography fits (reference px)
  std::vector<cv::Point2f> m_planeCur;       //!< ... and current px
  std::vector<unsigned char> m_planeMask;    //!< ... their RANSAC mask
  // Geometry::Fundamental: the dominant plane's homography (RANSAC) of the last two returned frames, which stands
  // for the homography model in the prediction
  cv::Matx33d m_plane;                          //!< of the last returned frame
  cv::Matx33d m_planePrev;                      //!< of the frame before it
  int m_planeHistory = 0;                       //!< how many of them are valid (0, 1 or 2: consecutive frames)
  std::size_t m_detectedCount = 0;              //!< correspondences of the last detected frame (≤ follow.maxPatches)
  int m_followedInRow = 0;                      //!< followed frames since the last detected one
  DetectReason m_redetect = DetectReason::None; //!< set by a followed frame to have the next one detected
};

// the sub-objects validate their own options; px, py are checked here because normalization divides by them
SiftMatcher::Impl::Impl(const vpCameraParameters &cam, const SiftOptions &siftOptions, const MatchOptions &matchOptions)
  : m_cam(cam),
    m_matchOptions(validated(matchOptions)),
    m_extractor(siftOptions),
    m_ratioMatcher(matchOptions.ratio, matchOptions.mutualCheck),
    m_indexMatcher(matchOptions.ratio, matchOptions.mutualCheck, matchOptions.kdTreeChecks),
    m_guidedMatcher(matchOptions.ratio, matchOptions.mutualCheck, matchOptions.tracking.maxDescriptorDistance),
    m_verifier(matchOptions),
    m_refiner(matchOptions.refine, kCoarseLevels),
    m_follower(matchOptions.follow, matchOptions.refine.halfSizePx),
    m_coarseOptions(coarseOptions(matchOptions.refine))
{
  requirePositiveFocal(cam, "SiftMatcher");
}

// the whole state in one allocation, made here and never by match()
SiftMatcher::SiftMatcher(const vpCameraParameters &cam, const SiftOptions &siftOptions,
                         const MatchOptions &matchOptions)
  : m_impl(std::make_unique<Impl>(cam, siftOptions, matchOptions))
{}

// camera and extraction settings come from the reference, so they match it by construction; both
// arguments go through nonNull, as their evaluation order is unspecified (UBSan caught a null call)
SiftMatcher::SiftMatcher(std::shared_ptr<const Reference> reference, const MatchOptions &matchOptions)
  : SiftMatcher(nonNull(reference).camera(), nonNull(reference).siftOptions(), matchOptions)
{
  setReference(std::move(reference));
}

// defined here, where Impl is complete
SiftMatcher::~SiftMatcher() = default;

// a deep copy of the whole state: what the implicit copy did when the stages were held by value
SiftMatcher::SiftMatcher(const SiftMatcher &other) : m_impl(std::make_unique<Impl>(*other.m_impl)) {}

// memberwise into the existing state (its buffers are reused); a moved-from matcher gets a new one
SiftMatcher &SiftMatcher::operator=(const SiftMatcher &other)
{
  if (this != &other) {
    if (m_impl) {
      *m_impl = *other.m_impl;
    }
    else {
      m_impl = std::make_unique<Impl>(*other.m_impl);
    }
  }
  return *this;
}

SiftMatcher::SiftMatcher(SiftMatcher &&other) = default;

SiftMatcher &SiftMatcher::operator=(SiftMatcher &&other) = default;

// ViSP overload: zero-copy view
void SiftMatcher::setReference(const vpImage<unsigned char> &I)
{
  setReference(Reference::create(I, m_impl->m_cam, m_impl->m_extractor.options()));
}

// OpenCV overload: gray pass-through or conversion inside Reference::create
void SiftMatcher::setReference(const cv::Mat &image)
{
  setReference(Reference::create(image, m_impl->m_cam, m_impl->m_extractor.options()));
}

void SiftMatcher::setReference(std::shared_ptr<const Reference> reference)
{
  m_impl->setReference(std::move(reference));
}

bool SiftMatcher::hasReference() const { return m_impl->m_reference != nullptr; }

std::shared_ptr<const Reference> SiftMatcher::reference() const { return m_impl->m_reference; }

// every check before the swap, so that a failure keeps the previous reference
void SiftMatcher::Impl::setReference(std::shared_ptr<const Reference> reference)
{
  if (!reference) {
    throw Exception(Exception::Code::InvalidArgument, "SiftMatcher::setReference: the reference is null");
  }
  if (!sameIntrinsics(reference->camera(), m_cam)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "SiftMatcher::setReference: the reference was made with other camera intrinsics");
  }
  if (reference->siftOptions() != m_extractor.options()) {
    throw Exception(Exception::Code::InvalidArgument,
                    "SiftMatcher::setReference: the reference was extracted with other SiftOptions (scales and "
                    "positions would not be comparable)");
  }
  const auto needed = static_cast<std::size_t>(m_matchOptions.minMatches);
  if (reference->size() < needed) {
    throw Exception(Exception::Code::TooFewCorrespondences,
                    "SiftMatcher::setReference: only " + std::to_string(reference->size()) +
                        " keypoints in reference image, need >= " + std::to_string(needed) +
                        " (blank or untextured image?)");
  }
  if (m_matchOptions.refine.enabled) {
    m_refiner.setReference(reference->grayImage()); // cannot throw: a Reference's image is non-empty CV_8UC1
  }
  m_follower.setReference(reference->keypoints(), reference->imageSize());
  m_reference = std::move(reference);
  resetTracking();
}

void SiftMatcher::resetTracking() { m_impl->resetTracking(); }

// the history is what predictions are made from
void SiftMatcher::Impl::resetTracking()
{
  m_history = 0;
  m_lastInliers = 0;
  m_lastPredictionErrorPx = 0.0;
  m_follower.reset();
  m_planeHistory = 0;
  m_followedInRow = 0;
  m_redetect = DetectReason::None;
}

const MatchStats &SiftMatcher::lastStats() const { return m_impl->m_stats; }

const std::vector<cv::KeyPoint> &SiftMatcher::referenceKeypoints() const { return m_impl->referenceKeypoints(); }

const std::vector<cv::KeyPoint> &SiftMatcher::currentKeypoints() const { return m_impl->m_curKeypoints; }

const std::vector<std::pair<int, int>> &SiftMatcher::lastMatches() const { return m_impl->m_matches; }

std::vector<PixelMatch> SiftMatcher::lastPixelMatches() const { return m_impl->lastPixelMatches(); }

const cv::Mat &SiftMatcher::lastModel() const { return m_impl->m_model; }

const vpCameraParameters &SiftMatcher::cameraParameters() const { return m_impl->m_cam; }

const SiftOptions &SiftMatcher::siftOptions() const { return m_impl->m_extractor.options(); }

const MatchOptions &SiftMatcher::matchOptions() const { return m_impl->m_matchOptions; }

// reference keypoints, or an empty list before any reference
const std::vector<cv::KeyPoint> &SiftMatcher::Impl::referenceKeypoints() const
{
  return m_reference ? m_reference->keypoints() : kNoKeypoints;
}

// ViSP overload returning a fresh vector
Correspondences SiftMatcher::match(const vpImage<unsigned char> &I)
{
  Correspondences out;
  match(I, out);
  return out;
}

// OpenCV overload returning a fresh vector
Correspondences SiftMatcher::match(const cv::Mat &image)
{
  Correspondences out;
  match(image, out);
  return out;
}

// ViSP overload into a caller-owned vector
void SiftMatcher::match(const vpImage<unsigned char> &I, Correspondences &out)
{
  const auto t0 = Clock::now();
  const cv::Mat gray = grayView(I);
  m_impl->matchGray(gray, msBetween(t0, Clock::now()), out);
}

// OpenCV overload into a caller-owned vector
void SiftMatcher::match(const cv::Mat &image, Correspondences &out)
{
  const auto t0 = Clock::now();
  const cv::Mat gray = toGray8(image, m_impl->m_grayBuffer);
  m_impl->matchGray(gray, msBetween(t0, Clock::now()), out);
}

// extract → tracked or full matching → normalized correspondences, with per-stage counts and times
void SiftMatcher::Impl::matchGray(const cv::Mat &gray, double conversionMs, Correspondences &out,
                                  const ExtractedFeatures *given)
{
  const auto tStart = Clock::now();
  if (!m_reference) {
    throw Exception(Exception::Code::NotInitialized, "SiftMatcher::match: call setReference() first");
  }
  const Reference &ref = *m_reference;
  if (gray.size() != ref.imageSize()) {
    throw Exception(Exception::Code::InvalidArgument, "SiftMatcher::match: current image is " +
                                                          sizeString(gray.size()) + " but the reference is " +
                                                          sizeString(ref.imageSize()));
  }
  m_matches.clear();
  m_refinedPatches.clear();
  m_model.release();
  m_stats = MatchStats();
  m_stats.referenceKeypoints = ref.size();

  bool refined = false;
  if (mayFollow(given != nullptr) && tryFollowed(gray)) {
    m_stats.extractMs = conversionMs;
    refined = true; // the aligned patches are the refined correspondences
    commitTracking(gray.size());
  }
  else {
    extractAndMatch(gray, conversionMs, tStart, given);
    commitTracking(gray.size());
    refined = m_matchOptions.refine.enabled && refineMatches(gray);
  }
  commitFollowing();

  // fill a member buffer, then swap: the caller's vector is untouched if a conversion throws, and the two
  // allocations alternate between calls instead of a new one per call
  fillCorrespondences(refined);
  out.swap(m_corrBuffer);
  m_stats.totalMs = conversionMs + msBetween(tStart, Clock::now());
}

// apart so matchGray() reads as its steps: the stages after which a TooFewCorrespondences throw resets tracking
void SiftMatcher::Impl::extractAndMatch(const cv::Mat &gray, double conversionMs, Clock::time_point tStart,
                                        const ExtractedFeatures *given)
{
  (void)tStart; // the extraction is timed from here: a rejected followed attempt ran before it
  const auto tExtract = Clock::now();
  m_stats.path = FramePath::Full;
  try {
    if (given) {
      m_curKeypoints.assign(given->keypoints.begin(), given->keypoints.end()); // reuses the buffers
      given->descriptors.copyTo(m_curDescriptors);
    }
    else {
      m_extractor.extract(gray, m_curKeypoints, m_curDescriptors);
    }
    m_stats.extractMs = conversionMs + msBetween(tExtract, Clock::now());
    m_stats.keypoints = m_curKeypoints.size();
    requireAtLeast(m_stats.keypoints, static_cast<std::size_t>(m_matchOptions.minMatches),
                   "keypoints in current image");

    if (!m_matchOptions.tracking.enabled || m_matchOptions.geometry != Geometry::Homography) {
      m_stats.fallback = FallbackReason::Disabled;
    }
    else if (m_history == 0) {
      m_stats.fallback = FallbackReason::NoPrediction;
    }
    else {
      m_stats.tracked = tryTracked(gray.size());
    }
    if (!m_stats.tracked) {
      matchFull();
    }
    else {
      m_stats.path = FramePath::Guided;
    }
  }
  catch (const Exception &e) {
    // nothing verified on this frame: the next one must not be predicted from before it
    if (e.code() == Exception::Code::TooFewCorrespondences) {
      resetTracking();
    }
    throw;
  }
}

// apart so matchGray() reads as its steps: the refined and the detected positions are converted differently
void SiftMatcher::Impl::fillCorrespondences(bool refined)
{
  const std::vector<SiftPoint> &desired = m_reference->points();
  m_corrBuffer.clear();
  if (refined) {
    for (std::size_t k = 0; k < m_matches.size(); ++k) {
      const SiftPoint &d = desired[static_cast<std::size_t>(m_matches[k].second)];
      m_corrBuffer.push_back(Correspondence{refinedSiftPoint(m_refinedPatches[k], d, m_cam), d});
    }
  }
  else {
    for (const auto &[ic, ir] : m_matches) {
      m_corrBuffer.push_back(Correspondence{toSiftPoint(m_curKeypoints[static_cast<std::size_t>(ic)], m_cam),
                                            desired[static_cast<std::size_t>(ir)]});
    }
  }
}

// following needs the refinement (it is the alignment), a model to verify with, an image to align in (not only
// given features), a verified previous frame, and no re-detection scheduled by the last followed frame
bool SiftMatcher::Impl::mayFollow(bool featuresGiven)
{
  const MatchOptions &o = m_matchOptions;
  DetectReason reason = DetectReason::None;
  if (!o.follow.enabled || !o.tracking.enabled || !o.refine.enabled || o.geometry == Geometry::None || featuresGiven) {
    reason = DetectReason::Disabled;
  }
  else if ((o.geometry == Geometry::Homography ? m_history : m_planeHistory) == 0) {
    reason = DetectReason::NoPrediction;
  }
  else {
    reason = m_redetect;
  }
  m_stats.detectReason = reason;
  return reason == DetectReason::None;
}

// constant image velocity of the verified homographies (as the guided matcher predicts), or with relief of the
// dominant plane's; M moves the last frame's points
FollowPrediction SiftMatcher::Impl::followPrediction() const
{
  FollowPrediction p;
  const cv::Matx33d &last = lastPlane();
  if (m_matchOptions.geometry == Geometry::Homography) {
    p.H = predictedModel();
  }
  else {
    const bool velocity = m_planeHistory >= 2 && m_matchOptions.tracking.constantVelocity;
    p.H = velocity ? m_plane * m_planePrev.inv() * m_plane : m_plane;
  }
  p.M = p.H * last.inv();
  return p;
}

// the homography the last frame's points are moved from: the verified model, or the dominant plane with relief
const cv::Matx33d &SiftMatcher::Impl::lastPlane() const
{
  return m_matchOptions.geometry == Geometry::Homography ? m_H1 : m_plane;
}

// the first candidates aligned two levels up, whose homography (when enough agree) replaces the predicted one: a
// prediction off by more than the fine alignment's basin (its maxShiftPx) is then still followed
void SiftMatcher::Impl::correctCoarsely(FollowPrediction &prediction, const cv::Size &imageSize)
{
  m_follower.select(prediction, imageSize);
  const std::size_t n = std::min(kCoarsePatches, m_follower.indices().size());
  m_coarseTargets.assign(m_follower.targets().begin(), m_follower.targets().begin() + static_cast<std::ptrdiff_t>(n));
  m_coarseGuesses.assign(m_follower.guesses().begin(), m_follower.guesses().begin() + static_cast<std::ptrdiff_t>(n));
  m_refiner.refineAll(m_coarseTargets, m_coarseGuesses, m_coarseResults, kCoarseLevels, m_coarseOptions);
  m_planeRef.clear();
  m_planeCur.clear();
  for (std::size_t k = 0; k < n; ++k) {
    if (m_coarseResults[k].status == RefineStatus::Refined) {
      m_planeRef.emplace_back(static_cast<float>(m_coarseTargets[k].x), static_cast<float>(m_coarseTargets[k].y));
      m_planeCur.emplace_back(static_cast<float>(m_coarseResults[k].c.x), static_cast<float>(m_coarseResults[k].c.y));
    }
  }
  m_stats.followCoarse = m_planeRef.size();
  if (m_planeRef.size() < static_cast<std::size_t>(kCoarseMinInliers)) {
    return;
  }
  std::vector<unsigned char> &mask = m_coarseMask;
  const cv::Mat H = cv::findHomography(m_planeRef, m_planeCur, cv::RANSAC, kCoarseThresholdPx, mask);
  const auto agreeing = static_cast<std::size_t>(std::count(mask.begin(), mask.end(), 1));
  if (H.empty() || agreeing < static_cast<std::size_t>(kCoarseMinInliers)) {
    return;
  }
  prediction.H = cv::Matx33d(H);
  prediction.M = prediction.H * lastPlane().inv();
  m_stats.followCoarseInliers = agreeing;
}

// candidates → alignment (its correlation and uncertainty gates) → the robust model → the tracking gates
bool SiftMatcher::Impl::tryFollowed(const cv::Mat &gray)
{
  const TrackingOptions &t = m_matchOptions.tracking;
  const auto t0 = Clock::now();
  m_stats.followAttempted = true;
  FollowPrediction prediction = followPrediction();
  m_refiner.setCurrent(gray);
  m_prediction = prediction.H; // what the prediction error is measured against: the motion model's
  correctCoarsely(prediction, gray.size());
  m_stats.followRetained = m_follower.select(prediction, gray.size());
  m_stats.followCandidates = m_follower.indices().size();
  m_refiner.refineAll(m_follower.targets(), m_follower.guesses(), m_refineResults);

  // the aligned patches become this frame's keypoints; a match pairs keypoint k with its reference keypoint
  const std::vector<cv::KeyPoint> &refKps = m_reference->keypoints();
  const std::vector<int> &indices = m_follower.indices();
  m_curKeypoints.clear();
  m_matches.clear();
  m_followAligned.clear();
  m_followIndex.clear();
  for (std::size_t k = 0; k < m_refineResults.size(); ++k) {
    const RefinedPatch &patch = m_refineResults[k];
    ++m_stats.refineStatus[static_cast<std::size_t>(patch.status)];
    if (patch.status != RefineStatus::Refined) {
      continue;
    }
    const cv::KeyPoint &kr = refKps[static_cast<std::size_t>(indices[k])];
    const double det = patch.A(0, 0) * patch.A(1, 1) - patch.A(0, 1) * patch.A(1, 0);
    const double turn = std::atan2(patch.A(1, 0) - patch.A(0, 1), patch.A(0, 0) + patch.A(1, 1)) * detail::kDegPerRad;
    m_curKeypoints.emplace_back(cv::Point2f(static_cast<float>(patch.c.x), static_cast<float>(patch.c.y)),
                                static_cast<float>(kr.size * std::sqrt(det)),
                                static_cast<float>(std::fmod(kr.angle + turn + 360.0, 360.0)), kr.response, kr.octave);
    m_matches.emplace_back(static_cast<int>(m_followAligned.size()), indices[k]);
    m_followAligned.push_back(patch);
    m_followIndex.push_back(static_cast<int>(k));
  }
  m_stats.followAligned = m_followAligned.size();
  const auto t1 = Clock::now();
  m_verifier.verify(m_curKeypoints, refKps, m_matches, m_model);
  const auto t2 = Clock::now();
  m_stats.followMs = msBetween(t0, t1);
  m_stats.verifyMs += msBetween(t1, t2);
  m_stats.followInliers = m_matches.size();

  std::size_t retained = 0;
  for (const auto &match : m_matches) {
    retained +=
        m_follower.wasFollowed(static_cast<std::size_t>(m_followIndex[static_cast<std::size_t>(match.first)])) ? 1 : 0;
  }
  const double inliers = static_cast<double>(m_stats.followInliers);
  DetectReason reason = DetectReason::None;
  if (m_model.empty() ||
      m_stats.followInliers < static_cast<std::size_t>(std::max(m_matchOptions.minMatches, t.minInliers))) {
    reason = DetectReason::TooFewAligned;
  }
  else if (static_cast<double>(retained) < t.minRetention * static_cast<double>(m_stats.followRetained)) {
    reason = DetectReason::RetentionDrop;
  }
  else if (inliers < t.minInlierRatio * static_cast<double>(m_stats.followAligned)) {
    reason = DetectReason::LowInlierRatio;
  }
  if (reason != DetectReason::None) {
    m_stats.detectReason = reason;
    m_stats.refineStatus.fill(0); // the detected frame's refinement counts its own
    m_matches.clear();
    m_model.release();
    return false;
  }
  // the verified patches are the frame's refined correspondences, in match order
  m_refinedPatches.clear();
  for (const auto &match : m_matches) {
    m_refinedPatches.push_back(m_followAligned[static_cast<std::size_t>(match.first)]);
  }
  m_stats.path = FramePath::Followed;
  m_stats.keypoints = m_curKeypoints.size();
  m_stats.rawMatches = m_stats.followAligned;
  m_stats.ratioMatches = m_stats.followAligned;
  m_stats.mutualMatches = m_stats.followAligned;
  m_stats.inliers = m_stats.followInliers;
  m_stats.refined = m_stats.followInliers;
  m_stats.refineRejected = m_stats.followCandidates - m_stats.followAligned;
  return true;
}

// the returned points for the next prediction; with relief also the dominant plane through them; the re-detection
// schedule from the count of this frame against the last detected one's
void SiftMatcher::Impl::commitFollowing()
{
  const bool refined = !m_refinedPatches.empty();
  m_follower.commit(m_matches, m_refinedPatches);
  if (m_matchOptions.geometry == Geometry::Fundamental) {
    commitPlane(refined);
  }

  const FollowOptions &f = m_matchOptions.follow;
  const std::size_t returned = m_matches.size();
  m_redetect = DetectReason::None;
  if (m_stats.path != FramePath::Followed) {
    m_detectedCount = std::min(returned, static_cast<std::size_t>(f.maxPatches));
    m_followedInRow = 0;
    return;
  }
  ++m_followedInRow;
  if (static_cast<double>(returned) < f.redetectFraction * static_cast<double>(m_detectedCount)) {
    m_redetect = DetectReason::RedetectCount;
  }
  else if (f.redetectPeriod > 0 && m_followedInRow >= f.redetectPeriod) {
    m_redetect = DetectReason::RedetectPeriod;
  }
}

// RANSAC at the coarse threshold: the plane that most points of the frame lie on, a predictor (the frame itself was
// verified by F); points off it are moved by its motion from where they were, which differs from theirs only by
// the change of their parallax in a period
void SiftMatcher::Impl::commitPlane(bool refined)
{
  const std::vector<cv::KeyPoint> &refKps = m_reference->keypoints();
  m_planeRef.clear();
  m_planeCur.clear();
  for (std::size_t k = 0; k < m_matches.size(); ++k) {
    const cv::KeyPoint &kr = refKps[static_cast<std::size_t>(m_matches[k].second)];
    m_planeRef.push_back(kr.pt);
    m_planeCur.push_back(
        refined ? cv::Point2f(static_cast<float>(m_refinedPatches[k].c.x), static_cast<float>(m_refinedPatches[k].c.y))
                : m_curKeypoints[static_cast<std::size_t>(m_matches[k].first)].pt);
  }
  cv::Mat H;
  if (m_planeRef.size() >= static_cast<std::size_t>(kCoarseMinInliers)) {
    H = cv::findHomography(m_planeRef, m_planeCur, cv::RANSAC, kCoarseThresholdPx, m_planeMask);
  }
  if (H.empty()) {
    m_planeHistory = 0;
    return;
  }
  m_planePrev = m_plane;
  m_plane = cv::Matx33d(H);
  m_planeHistory = std::min(2, m_planeHistory + 1);
}

// constant image velocity when the last two frames were verified, else the last model
cv::Matx33d SiftMatcher::Impl::predictedModel() const
{
  if (m_history >= 2 && m_matchOptions.tracking.constantVelocity) {
    return m_H1 * m_H2.inv() * m_H1;
  }
  return m_H1;
}

// the three acceptance checks of TrackingOptions, in the order documented for FallbackReason
bool SiftMatcher::Impl::tryTracked(const cv::Size &imageSize)
{
  const TrackingOptions &t = m_matchOptions.tracking;
  m_prediction = predictedModel();
  const double radius = std::min(t.maxWindowPx, t.windowPx + t.windowGrowth * m_lastPredictionErrorPx);
  m_stats.guidedAttempted = true;
  m_stats.windowPx = radius;

  const auto t0 = Clock::now();
  const RatioMatchCounts counts =
      m_guidedMatcher.match(m_curKeypoints, m_curDescriptors, *m_reference, m_prediction, radius, imageSize, m_matches);
  const auto t1 = Clock::now();
  m_stats.trackedMatches = counts.mutual;
  m_verifier.verify(m_curKeypoints, m_reference->keypoints(), m_matches, m_model);
  const auto t2 = Clock::now();
  m_stats.matchMs += msBetween(t0, t1);
  m_stats.verifyMs += msBetween(t1, t2);
  m_stats.trackedInliers = m_matches.size();

  const double inliers = static_cast<double>(m_stats.trackedInliers);
  FallbackReason reason = FallbackReason::None;
  if (m_stats.trackedInliers < static_cast<std::size_t>(std::max(m_matchOptions.minMatches, t.minInliers))) {
    reason = FallbackReason::TooFewTracked;
  }
  else if (inliers < t.minRetention * static_cast<double>(m_lastInliers)) {
    reason = FallbackReason::InlierDrop;
  }
  else if (inliers < t.minInlierRatio * static_cast<double>(m_stats.trackedMatches)) {
    reason = FallbackReason::LowInlierRatio;
  }
  if (reason != FallbackReason::None) {
    m_stats.fallback = reason;
    m_matches.clear();
    m_model.release();
    return false;
  }
  m_stats.rawMatches = counts.raw;
  m_stats.ratioMatches = counts.ratio;
  m_stats.mutualMatches = counts.mutual;
  m_stats.inliers = m_stats.trackedInliers;
  return true;
}

// the whole reference: KD-tree or exhaustive ratio matching, then verification
void SiftMatcher::Impl::matchFull()
{
  const auto t0 = Clock::now();
  const RatioMatchCounts counts = m_matchOptions.fullMatcher == FullMatcher::KdTree
                                      ? m_indexMatcher.match(m_curDescriptors, m_reference->index(), m_matches)
                                      : m_ratioMatcher.match(m_curDescriptors, m_reference->descriptors(), m_matches);
  const auto t1 = Clock::now();
  m_stats.rawMatches = counts.raw;
  m_stats.ratioMatches = counts.ratio;
  m_stats.mutualMatches = counts.mutual;
  m_verifier.verify(m_curKeypoints, m_reference->keypoints(), m_matches, m_model);
  const auto t2 = Clock::now();
  m_stats.matchMs += msBetween(t0, t1);
  m_stats.verifyMs += msBetween(t1, t2);
  m_stats.inliers = m_matches.size();
  const auto needed = static_cast<std::size_t>(m_matchOptions.minMatches);
  if (m_stats.inliers < needed) {
    m_matches.clear();
    m_model.release();
    requireAtLeast(m_stats.inliers, needed, "geometrically consistent matches");
  }
}

// each verified match: guess from the verified homography (a planar model, better than one keypoint's size and
// angle) or from the keypoint pair, align, keep the accepted ones; too few → this frame stays unrefined
bool SiftMatcher::Impl::refineMatches(const cv::Mat &gray)
{
  const auto t0 = Clock::now();
  m_refiner.setCurrent(gray);
  const bool fromModel = m_matchOptions.geometry == Geometry::Homography && !m_model.empty();
  const cv::Matx33d H = fromModel ? cv::Matx33d(m_model) : cv::Matx33d::eye();
  const std::vector<cv::KeyPoint> &refKps = m_reference->keypoints();
  m_refineTargets.clear();
  m_refineGuesses.clear();
  for (const auto &match : m_matches) {
    const cv::KeyPoint &kr = refKps[static_cast<std::size_t>(match.second)];
    const cv::Point2d xr(kr.pt.x, kr.pt.y);
    m_refineTargets.push_back(xr);
    m_refineGuesses.push_back(fromModel
                                  ? guessFromHomography(H, xr)
                                  : guessFromKeypoints(kr, m_curKeypoints[static_cast<std::size_t>(match.first)]));
  }
  m_refiner.refineAll(m_refineTargets, m_refineGuesses, m_refineResults);
  m_refinedMatches.clear();
  m_refinedPatches.clear();
  for (std::size_t k = 0; k < m_matches.size(); ++k) {
    const RefinedPatch &patch = m_refineResults[k];
    ++m_stats.refineStatus[static_cast<std::size_t>(patch.status)];
    if (patch.status == RefineStatus::Refined) {
      m_refinedMatches.push_back(m_matches[k]);
      m_refinedPatches.push_back(patch);
    }
  }
  m_stats.refined = m_refinedPatches.size();
  m_stats.refineRejected = m_matches.size() - m_stats.refined;
  const bool enough = m_stats.refined >= static_cast<std::size_t>(m_matchOptions.minMatches);
  if (enough) {
    m_matches.swap(m_refinedMatches);
  }
  else {
    m_stats.refineFallback = true;
    m_refinedPatches.clear();
  }
  m_stats.refineMs = msBetween(t0, Clock::now());
  return enough;
}

// a verified homography extends the history; any other outcome (None, Fundamental) leaves nothing to predict from
void SiftMatcher::Impl::commitTracking(const cv::Size &imageSize)
{
  if (m_matchOptions.geometry != Geometry::Homography || m_model.empty()) {
    resetTracking();
    return;
  }
  const cv::Matx33d H(m_model);
  m_lastPredictionErrorPx = 0.0;
  if (m_stats.guidedAttempted || m_stats.followAttempted) {
    m_stats.predictionErrorPx = modelDistancePx(H, m_prediction, imageSize);
    m_lastPredictionErrorPx = m_stats.predictionErrorPx;
  }
  m_H2 = m_H1;
  m_H1 = H;
  m_history = std::min(2, m_history + 1);
  m_lastInliers = m_stats.inliers;
}

// the message carries every count so that a log line alone explains the failure
void SiftMatcher::Impl::requireAtLeast(std::size_t count, std::size_t needed, const char *stage) const
{
  if (count >= needed) {
    return;
  }
  std::string tracking;
  if (m_stats.guidedAttempted) {
    tracking = "; tracking rejected (" + toString(m_stats.fallback) + "): " + std::to_string(m_stats.trackedInliers) +
               " of " + std::to_string(m_stats.trackedMatches) + " guided matches verified";
  }
  throw Exception(Exception::Code::TooFewCorrespondences,
                  "SiftMatcher::match: only " + std::to_string(count) + " " + stage +
                      ", need >= " + std::to_string(needed) + " (keypoints " + std::to_string(m_stats.keypoints) + "/" +
                      std::to_string(m_stats.referenceKeypoints) + " current/reference, ratio " +
                      std::to_string(m_stats.ratioMatches) + ", mutual " + std::to_string(m_stats.mutualMatches) +
                      ", " + toString(m_matchOptions.geometry) + " inliers " + std::to_string(m_stats.inliers) +
                      tracking + ")");
}

// positions only (the refined current one when refined); vpImagePoint takes (i, j) = (row v, column u)
std::vector<PixelMatch> SiftMatcher::Impl::lastPixelMatches() const
{
  std::vector<PixelMatch> out;
  out.reserve(m_matches.size());
  const std::vector<cv::KeyPoint> &refKps = referenceKeypoints();
  for (std::size_t k = 0; k < m_matches.size(); ++k) {
    const auto &[ic, ir] = m_matches[k];
    const cv::Point2f &r = refKps[static_cast<std::size_t>(ir)].pt;
    if (!m_refinedPatches.empty()) {
      const cv::Point2d &c = m_refinedPatches[k].c;
      out.push_back(PixelMatch{vpImagePoint(c.y, c.x), vpImagePoint(r.y, r.x)});
      continue;
    }
    const cv::Point2f &c = m_curKeypoints[static_cast<std::size_t>(ic)].pt;
    out.push_back(PixelMatch{vpImagePoint(c.y, c.x), vpImagePoint(r.y, r.x)});
  }
  return out;
}

// the match of an image whose features the caller extracted (a memory matches one image against many views)
void SiftMatcherInternals::matchExtracted(SiftMatcher &matcher, const vpImage<unsigned char> &I,
                                          const ExtractedFeatures &features, Correspondences &out)
{
  if (features.descriptors.rows != static_cast<int>(features.keypoints.size()) ||
      (!features.keypoints.empty() && (features.descriptors.cols != 128 || features.descriptors.type() != CV_32F))) {
    throw Exception(Exception::Code::InvalidArgument,
                    "SiftMatcher::match: the given features are not one 128-float descriptor per keypoint");
  }
  matcher.m_impl->matchGray(grayView(I), 0.0, out, &features);
}

// the refined patches stay with the stage state: only the tests read them
const std::vector<RefinedPatch> &SiftMatcherInternals::lastRefinedPatches(const SiftMatcher &matcher)
{
  return matcher.m_impl->m_refinedPatches;
}

} // namespace siftvs::perception
