// SiftMatcher's following by alignment (docs/perception.md, "Following by alignment"): whether a frame may be
// followed, its prediction and coarse correction, the followed attempt with its gates, and what a returned frame
// leaves for the next prediction.
#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/calib3d.hpp>

#include "Numeric.h"
#include "SiftMatcherImpl.h"

namespace siftvs::perception
{

namespace
{

// the followed frame's coarse alignment (kCoarseLevels up: 4× the basin; at 640×480 level 2 is 160×120): how many
// patches (the first of every cell of the candidate order and some), and how many must agree on a homography
constexpr std::size_t kCoarsePatches = 64;
constexpr int kCoarseMinInliers = 12;
constexpr double kCoarseThresholdPx = 3.0; // its RANSAC threshold: a coarse position is good to ~0.1 level px

} // namespace

// the gates of the coarse alignment, in full-size px: the shift 2^levels times the fine one, the precision looser,
// the flatness test the fine one's per level px
RefineOptions coarseAlignmentOptions(const RefineOptions &fine)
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
  m_follower.select(prediction, imageSize, kCoarsePatches);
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

} // namespace siftvs::perception
