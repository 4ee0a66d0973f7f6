#include <siftvs/perception/SiftMatcher.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <string>

#include <siftvs/Exception.h>

#include "ImageInput.h"
#include "KeyPointConversion.h"
#include "SiftMatcherImpl.h"

namespace siftvs::perception
{

namespace
{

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

} // namespace

// names for logs
std::string toString(FallbackReason reason) { return nameOf(reason); }

// names for logs
std::string toString(FramePath path) { return nameOf(path); }

// names for logs
std::string toString(DetectReason reason) { return nameOf(reason); }


// the sub-objects validate their own options; px, py are checked here because normalization divides by them
SiftMatcher::Impl::Impl(const vpCameraParameters &cam, const SiftOptions &siftOptions, const MatchOptions &matchOptions)
  : m_cam(cam),
    m_matchOptions(validated(matchOptions)),
    m_requested(siftOptions),
    m_extractor(siftOptions),
    m_ratioMatcher(matchOptions.ratio, matchOptions.mutualCheck),
    m_indexMatcher(matchOptions.ratio, matchOptions.mutualCheck, matchOptions.kdTreeChecks),
    m_guidedMatcher(matchOptions.ratio, matchOptions.mutualCheck, matchOptions.tracking.maxDescriptorDistance),
    m_verifier(matchOptions),
    m_refiner(matchOptions.refine, kCoarseLevels),
    m_follower(matchOptions.follow, matchOptions.refine.halfSizePx),
    m_coarseOptions(coarseAlignmentOptions(matchOptions.refine))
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
  setReference(Reference::create(I, m_impl->m_cam, m_impl->m_requested));
}

// OpenCV overload: gray pass-through or conversion inside Reference::create
void SiftMatcher::setReference(const cv::Mat &image)
{
  setReference(Reference::create(image, m_impl->m_cam, m_impl->m_requested));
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
  if (reference->siftOptions() != m_requested) {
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
  if (reference->detectionOptions() != m_extractor.options()) { // a sparse reference was detected at full resolution
    m_extractor = SiftExtractor(reference->detectionOptions());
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

const SiftOptions &SiftMatcher::siftOptions() const { return m_impl->m_requested; }

const SiftOptions &SiftMatcher::detectionOptions() const { return m_impl->m_extractor.options(); }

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
  m_stats.detectionScale = m_extractor.options().downscale;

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
  if (!m_stats.followAttempted) {
    m_refiner.setCurrent(gray); // a rejected followed attempt has converted this very frame already
  }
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
