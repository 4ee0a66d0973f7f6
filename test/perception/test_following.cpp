// SiftMatcher following by alignment (FollowOptions): followed frames return what full matching returns; a jump,
// a sudden half occlusion and a new texture fall back to detection and never return a wrong match; zoom, roll
// and the ViT-VS perturbation stay followed; the result does not depend on the thread count; bad frames are refused.
#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include <siftvs/Exception.h>
#include <siftvs/experiments/TexturePerturbation.h>
#include <siftvs/perception/SiftMatcher.h>

#include "Reference.h"
#include "SiftMatcherInternals.h"

#include "SyntheticImages.h"

namespace
{

using siftvs::Correspondences;
using siftvs::Exception;
using namespace siftvs::perception;
using namespace siftvs::perception::test;

// --- tolerances ------------------------------------------------------------------------------------
const cv::Size kImage(640, 480);
// a followed frame holds (nearly) every correspondence full matching returns on it, when its budget lets it try
// every reference keypoint in view
constexpr double kMinSharedWithFull = 0.95;
// both sides are the same reference patch aligned from different guesses to the same optimum (convergence
// 0.005 px at the corners): they agree far below the refinement's own error
constexpr double kMaxDifferenceFromFullPx = 0.05;
// a wrong match: another point of the texture, tens of px from the truth. A right one lies within the verification's
// 2 px of the *estimated* model, itself off the truth by a fraction of a pixel; on these synthetic textures (large flat
// shapes) a patch on a straight edge may slide along it: measured on every frame of these tests, full matching's
// worst correspondence 2.04 px from the truth, following's 2.08 px (the same patches agree to 0.01 px)
constexpr double kWrongMatchPx = 2.5;
// the followed frame's median transfer error against the true warp (full matching's: 0.11-0.14 px on these frames;
// the followed set adds patches SIFT did not match, a little less precise: 0.13-0.16 px)
constexpr double kMedianErrorPx = 0.2;

// the shared sequences' motions at this file's image size
std::vector<cv::Matx33d> convergingWarps(int frames) { return test::convergingWarps(kImage, frames); }
std::vector<cv::Matx33d> driftingWarps(int frames) { return test::driftingWarps(kImage, frames); }

// full matching of every frame, refined as by default
MatchOptions fullOnly()
{
  MatchOptions mo;
  mo.tracking.enabled = false;
  return mo;
}

// the default, with a budget that tries every reference keypoint in view
MatchOptions followEverything()
{
  MatchOptions mo;
  mo.follow.maxPatches = 100000;
  return mo;
}

// one line of stats per frame in the test log
void report(const std::string &what, std::size_t frame, const MatchStats &s)
{
  std::string statuses;
  for (std::size_t k = 0; k < s.refineStatus.size(); ++k) {
    if (s.refineStatus[k] > 0) {
      statuses += " " + toString(static_cast<RefineStatus>(k)) + " " + std::to_string(s.refineStatus[k]);
    }
  }
  std::cout << "[measured] " << what << " frame " << frame << ": " << toString(s.path) << " ("
            << toString(s.detectReason) << ") coarse " << s.followCoarseInliers << "/" << s.followCoarse
            << ", candidates " << s.followCandidates << " (retained " << s.followRetained << "), aligned "
            << s.followAligned << ", inliers " << s.inliers << ", prediction error " << s.predictionErrorPx
            << " px, alignment:" << statuses << " | follow " << s.followMs << " verify " << s.verifyMs << " total "
            << s.totalMs << " ms" << std::endl;
}

// largest transfer error of the returned correspondences against the true warp
double worstErrorPx(const Correspondences &c, const cv::Matx33d &H, const vpCameraParameters &cam)
{
  double worst = 0.0;
  for (const double e : transferErrorsPx(c, H, cam)) {
    worst = std::max(worst, e);
  }
  return worst;
}

// returned current position per reference keypoint, px
std::map<int, cv::Point2d> byReference(const SiftMatcher &m, const Correspondences &c)
{
  std::map<int, cv::Point2d> out;
  for (std::size_t k = 0; k < c.size(); ++k) {
    out[m.lastMatches()[k].second] = toPixel(c[k].current, m.cameraParameters());
  }
  return out;
}

// runs \p m over \p seq; every frame must match, and every correspondence must be right
std::vector<MatchStats> followSequence(SiftMatcher &m, const WarpedSequence &seq, const std::string &what)
{
  std::vector<MatchStats> stats;
  for (std::size_t k = 0; k < seq.frames.size(); ++k) {
    const Correspondences c = m.match(seq.frames[k]);
    stats.push_back(m.lastStats());
    report(what, k, m.lastStats());
    EXPECT_LT(worstErrorPx(c, seq.H[k], m.cameraParameters()), kWrongMatchPx) << what << " frame " << k;
  }
  return stats;
}

// the correspondences a frame returned: the refined ones unless the refinement fell back
std::size_t returnedCount(const MatchStats &s) { return s.refined > 0 && !s.refineFallback ? s.refined : s.inliers; }

// a detection that the followed attempt asked for by failing its gates (not a scheduled re-detection)
bool followFailed(const MatchStats &s)
{
  return s.detectReason == DetectReason::TooFewAligned || s.detectReason == DetectReason::RetentionDrop ||
         s.detectReason == DetectReason::LowInlierRatio;
}

// on a smooth converging sequence, followed frames return full matching's correspondences at the same positions
TEST(SiftMatcherFollowing, FollowedFramesMatchLikeFullMatching)
{
  const WarpedSequence seq = makeSequence(kImage, convergingWarps(12));
  const vpCameraParameters cam = cameraFor(kImage);
  const std::shared_ptr<const Reference> ref = Reference::create(seq.reference, cam);
  SiftMatcher follower(ref, followEverything());
  SiftMatcher full(ref, fullOnly());
  int followed = 0;
  for (std::size_t k = 0; k < seq.frames.size(); ++k) {
    const Correspondences c = follower.match(seq.frames[k]);
    const Correspondences cFull = full.match(seq.frames[k]);
    const MatchStats &s = follower.lastStats();
    report("converging", k, s);
    EXPECT_LT(worstErrorPx(c, seq.H[k], cam), kWrongMatchPx) << "frame " << k;
    if (k == 0) {
      EXPECT_EQ(s.path, FramePath::Full);
      EXPECT_EQ(s.detectReason, DetectReason::NoPrediction);
      continue;
    }
    if (k >= 2) { // the constant-velocity prediction, corrected coarsely, is then within the alignment's basin
      EXPECT_EQ(s.path, FramePath::Followed) << "frame " << k << ": " << toString(s.detectReason);
    }
    if (s.path != FramePath::Followed) {
      continue;
    }
    ++followed;
    EXPECT_TRUE(s.followAttempted);
    EXPECT_EQ(s.detectReason, DetectReason::None);
    EXPECT_LT(s.extractMs, 0.1) << "no detection: only the grey view of the frame";
    EXPECT_EQ(s.inliers, c.size());
    EXPECT_EQ(follower.currentKeypoints().size(), s.followAligned);
    const double medianError = median(transferErrorsPx(c, seq.H[k], cam));
    const double medianFull = median(transferErrorsPx(cFull, seq.H[k], cam));
    EXPECT_LT(medianError, kMedianErrorPx) << "frame " << k;
    const std::map<int, cv::Point2d> mine = byReference(follower, c);
    const std::map<int, cv::Point2d> theirs = byReference(full, cFull);
    std::size_t shared = 0;
    double worst = 0.0;
    for (const auto &[i, p] : theirs) {
      const auto it = mine.find(i);
      if (it != mine.end()) {
        ++shared;
        worst = std::max(worst, cv::norm(it->second - p));
      }
    }
    const double share = static_cast<double>(shared) / static_cast<double>(theirs.size());
    std::cout << "[measured] frame " << k << ": " << shared << " of full matching's " << theirs.size()
              << " correspondences followed (" << share << "), of " << c.size() << "; largest difference " << worst
              << " px; median error " << medianError << " px (full matching " << medianFull << " px), worst "
              << worstErrorPx(c, seq.H[k], cam) << " px (full matching " << worstErrorPx(cFull, seq.H[k], cam) << " px)"
              << std::endl;
    EXPECT_GE(share, kMinSharedWithFull) << "frame " << k;
    EXPECT_LT(worst, kMaxDifferenceFromFullPx) << "frame " << k;
  }
  EXPECT_GE(followed, 10);
}

// the default budget tries every reference keypoint in view (a drift of a few px keeps nearly all of them in view),
// and the alignment accepts as many of them as the refinement of full matching accepts of its verified matches
TEST(SiftMatcherFollowing, DefaultBudgetTriesEveryKeypointInView)
{
  const WarpedSequence seq = makeSequence(kImage, driftingWarps(8));
  const std::shared_ptr<const Reference> ref = Reference::create(seq.reference, cameraFor(kImage));
  SiftMatcher m(ref);
  SiftMatcher full(ref, fullOnly());
  const std::vector<MatchStats> stats = followSequence(m, seq, "drift");
  for (std::size_t k = 1; k < stats.size(); ++k) {
    EXPECT_EQ(stats[k].path, FramePath::Followed) << "frame " << k;
    EXPECT_LE(stats[k].followCandidates, static_cast<std::size_t>(MatchOptions().follow.maxPatches));
    EXPECT_GE(stats[k].followCandidates, 0.9 * static_cast<double>(ref->size())) << "frame " << k;
    // the alignment accepts as large a share of its candidates as the refinement of full matching does of its
    // verified matches (flat and uncertain patches are refused either way)
    full.match(seq.frames[k]);
    const MatchStats &f = full.lastStats();
    const double shareFull = static_cast<double>(f.refined) / static_cast<double>(f.inliers);
    const double share = static_cast<double>(stats[k].followAligned) / static_cast<double>(stats[k].followCandidates);
    std::cout << "[measured] frame " << k << ": aligned " << share << " of the candidates, full matching refined "
              << shareFull << " of its verified matches" << std::endl;
    EXPECT_GE(share, shareFull - 0.05) << "frame " << k;
    EXPECT_EQ(stats[k].followInliers, stats[k].inliers);
    EXPECT_GE(stats[k].inliers, 0.98 * static_cast<double>(stats[k].followAligned)) << "frame " << k;
  }
}

// a 40 px jump is beyond the prediction: the frame is detected and matched in full, right
TEST(SiftMatcherFollowing, JumpOf40PxFallsBackToDetection)
{
  std::vector<cv::Matx33d> Hs = driftingWarps(5);
  Hs.push_back(translation(40.0, 0.0) * Hs.back());
  const WarpedSequence seq = makeSequence(kImage, Hs);
  SiftMatcher m(Reference::create(seq.reference, cameraFor(kImage)));
  const std::vector<MatchStats> stats = followSequence(m, seq, "jump");
  EXPECT_EQ(stats[4].path, FramePath::Followed);
  const MatchStats &jump = stats.back();
  EXPECT_NE(jump.path, FramePath::Followed);
  EXPECT_TRUE(jump.followAttempted);
  EXPECT_TRUE(followFailed(jump)) << toString(jump.detectReason);
}

// half of the view suddenly covered: the followed points there are lost, so the frame is detected; what it
// returns lies in the visible half and is right
TEST(SiftMatcherFollowing, SuddenHalfOcclusionFallsBackToDetection)
{
  WarpedSequence seq = makeSequence(kImage, driftingWarps(6));
  cv::Mat &last = seq.frames.back();
  last(cv::Rect(0, 0, kImage.width / 2, kImage.height)).setTo(cv::Scalar(128));
  const vpCameraParameters cam = cameraFor(kImage);
  SiftMatcher m(Reference::create(seq.reference, cam));
  const std::vector<MatchStats> stats = followSequence(m, seq, "occlusion");
  const MatchStats &occluded = stats.back();
  EXPECT_EQ(stats[4].path, FramePath::Followed);
  EXPECT_NE(occluded.path, FramePath::Followed);
  EXPECT_EQ(occluded.detectReason, DetectReason::RetentionDrop);
  for (const PixelMatch &p : m.lastPixelMatches()) {
    EXPECT_GT(p.current.get_u(), kImage.width / 2 - 10.0);
  }
}

// another texture: the followed attempt and then detection find nothing; the frame throws, the output is
// untouched, and the next frame is not predicted from before it
TEST(SiftMatcherFollowing, NewTextureFallsBackAndFails)
{
  const WarpedSequence seq = makeSequence(kImage, driftingWarps(5));
  SiftMatcher m(Reference::create(seq.reference, cameraFor(kImage)));
  followSequence(m, seq, "before the cut");
  ASSERT_EQ(m.lastStats().path, FramePath::Followed);
  const cv::Mat other = makeTexture(kImage, 99);
  Correspondences out(3);
  EXPECT_THROW(m.match(other, out), Exception);
  EXPECT_EQ(out.size(), 3u);
  EXPECT_TRUE(m.lastStats().followAttempted);
  EXPECT_TRUE(followFailed(m.lastStats())) << toString(m.lastStats().detectReason);
  EXPECT_TRUE(m.lastMatches().empty());
  m.match(seq.frames.back(), out);
  EXPECT_EQ(m.lastStats().detectReason, DetectReason::NoPrediction);
}

// a blank frame and a frame of another size: a clear error and no correspondence
TEST(SiftMatcherFollowing, BadFramesAreRefused)
{
  const WarpedSequence seq = makeSequence(kImage, driftingWarps(4));
  SiftMatcher m(Reference::create(seq.reference, cameraFor(kImage)));
  followSequence(m, seq, "before");
  ASSERT_EQ(m.lastStats().path, FramePath::Followed);
  Correspondences out(2);
  try {
    m.match(cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)), out);
    ADD_FAILURE() << "a 320x240 frame was matched";
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("320x240"), std::string::npos) << e.what();
  }
  EXPECT_EQ(out.size(), 2u);
  try {
    m.match(cv::Mat(kImage, CV_8UC1, cv::Scalar(90)), out);
    ADD_FAILURE() << "a blank frame was matched";
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::TooFewCorrespondences);
    EXPECT_NE(std::string(e.what()).find("keypoints"), std::string::npos) << e.what();
  }
  EXPECT_EQ(out.size(), 2u);
  EXPECT_TRUE(m.lastMatches().empty());
  EXPECT_TRUE(m.lastStats().followAttempted);
  EXPECT_EQ(m.lastStats().refineStatus[static_cast<std::size_t>(RefineStatus::Refined)], 0u);
}

// a zoom to ×2.5 (and out to 1/2.5) over a sequence: the scale levels keep the patches aligned; the view changes, so
// re-detection may be scheduled, but the followed attempt fails only on the count gate, once zooming in has left
// fewer than twice its count of reference keypoints in view (1/6.25 of the reference at ×2.5)
TEST(SiftMatcherFollowing, ZoomOf2Point5StaysFollowed)
{
  for (const double end : {2.5, 1.0 / 2.5}) {
    SCOPED_TRACE("zoom to " + std::to_string(end));
    std::vector<cv::Matx33d> Hs;
    constexpr int kFrames = 30;
    for (int k = 0; k < kFrames; ++k) {
      Hs.push_back(rotationZoom(kImage, 0.0, std::pow(end, k / (kFrames - 1.0))));
    }
    const WarpedSequence seq = makeSequence(kImage, Hs);
    SiftMatcher m(Reference::create(seq.reference, cameraFor(kImage)));
    const std::vector<MatchStats> stats = followSequence(m, seq, "zoom");
    int followed = 0;
    const auto countGate = static_cast<std::size_t>(MatchOptions().tracking.minInliers);
    for (std::size_t k = 2; k < stats.size(); ++k) { // frame 1 has no velocity to predict the zoom with
      const bool fewInView = stats[k].followCandidates < 2 * countGate;
      const DetectReason why = stats[k].detectReason;
      const bool explained = why == DetectReason::None || why == DetectReason::RedetectCount ||
                             (why == DetectReason::TooFewAligned && fewInView);
      EXPECT_TRUE(explained) << "frame " << k << ": " << toString(why) << ", " << stats[k].followCandidates
                             << " candidates";
      followed += stats[k].path == FramePath::Followed ? 1 : 0;
    }
    EXPECT_GE(followed, kFrames / 2);
    const std::vector<RefinedPatch> &patches = lastRefinedPatches(m);
    ASSERT_FALSE(patches.empty());
    // zoomed out by 2.5 (1.3 octaves) the reference's level 1; zoomed in, the full-size images
    EXPECT_EQ(patches.front().referenceLevel, end > 1.0 ? 0 : 1);
    EXPECT_EQ(patches.front().currentLevel, 0);
  }
}

// a roll of 180° over a sequence (6° a frame) stays followed
TEST(SiftMatcherFollowing, RollOf180DegreesStaysFollowed)
{
  std::vector<cv::Matx33d> Hs;
  constexpr int kFrames = 31;
  for (int k = 0; k < kFrames; ++k) {
    Hs.push_back(rotationZoom(kImage, 6.0 * k, 1.0));
  }
  const WarpedSequence seq = makeSequence(kImage, Hs);
  SiftMatcher m(Reference::create(seq.reference, cameraFor(kImage)));
  const std::vector<MatchStats> stats = followSequence(m, seq, "roll");
  int followed = 0;
  for (std::size_t k = 2; k < stats.size(); ++k) { // frame 1 has no velocity to predict the roll with
    EXPECT_FALSE(followFailed(stats[k])) << "frame " << k << ": " << toString(stats[k].detectReason);
    followed += stats[k].path == FramePath::Followed ? 1 : 0;
  }
  EXPECT_GE(followed, kFrames - 5);
}

// the ViT-VS perturbation printed on the target (erasing, brightness, contrast, static noise): followed, right
TEST(SiftMatcherFollowing, PerturbedTargetIsFollowed)
{
  const cv::Mat clean = sequenceTexture(kImage);
  int followed = 0;
  int frames = 0;
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    cv::Mat perturbed;
    siftvs::experiments::perturbTexture(clean, siftvs::experiments::TexturePerturbation::Vitvs, seed, perturbed);
    const WarpedSequence seq = makeSequence(kImage, convergingWarps(12), clean, perturbed);
    SiftMatcher m(Reference::create(seq.reference, cameraFor(kImage)));
    const std::vector<MatchStats> stats = followSequence(m, seq, "perturbed " + std::to_string(seed));
    for (std::size_t k = 2; k < stats.size(); ++k, ++frames) {
      followed += stats[k].path == FramePath::Followed ? 1 : 0;
    }
  }
  EXPECT_GE(followed, frames - 3);
}

// one thread or two: the same path, matches and correspondences, bit for bit
TEST(SiftMatcherFollowing, IdenticalAtOneAndTwoThreads)
{
  const WarpedSequence seq = makeSequence(kImage, convergingWarps(10));
  const std::shared_ptr<const Reference> ref = Reference::create(seq.reference, cameraFor(kImage));
  const int threads = cv::getNumThreads();
  std::vector<std::vector<Correspondences>> results;
  std::vector<std::vector<FramePath>> paths;
  for (const int n : {1, 2}) {
    cv::setNumThreads(n);
    SiftMatcher m(ref);
    results.emplace_back();
    paths.emplace_back();
    for (const cv::Mat &frame : seq.frames) {
      results.back().push_back(m.match(frame));
      paths.back().push_back(m.lastStats().path);
    }
  }
  cv::setNumThreads(threads);
  EXPECT_EQ(paths[0], paths[1]);
  ASSERT_EQ(results[0].size(), results[1].size());
  for (std::size_t k = 0; k < results[0].size(); ++k) {
    ASSERT_EQ(results[0][k].size(), results[1][k].size()) << "frame " << k;
    for (std::size_t i = 0; i < results[0][k].size(); ++i) {
      EXPECT_EQ(results[0][k][i].current.x, results[1][k][i].current.x);
      EXPECT_EQ(results[0][k][i].current.y, results[1][k][i].current.y);
      EXPECT_EQ(results[0][k][i].current.scale, results[1][k][i].current.scale);
      EXPECT_EQ(results[0][k][i].current.angle, results[1][k][i].current.angle);
      EXPECT_EQ(results[0][k][i].desired.x, results[1][k][i].desired.x);
    }
  }
}

// re-detection: on the count (a view that lost most of its candidates) and on a period
TEST(SiftMatcherFollowing, RedetectsOnCountAndPeriod)
{
  const WarpedSequence seq = makeSequence(kImage, driftingWarps(8));
  MatchOptions periodic;
  periodic.follow.redetectPeriod = 3;
  SiftMatcher m(Reference::create(seq.reference, cameraFor(kImage)), periodic);
  const std::vector<MatchStats> stats = followSequence(m, seq, "period 3");
  // frame 0 detected; 1, 2, 3 followed; 4 re-detected; 5, 6, 7 followed
  for (std::size_t k = 1; k < stats.size(); ++k) {
    const bool due = k == 4;
    EXPECT_EQ(stats[k].path == FramePath::Followed, !due) << "frame " << k;
    if (due) {
      EXPECT_EQ(stats[k].detectReason, DetectReason::RedetectPeriod);
    }
  }

  MatchOptions byCount;
  byCount.follow.redetectFraction = 1.0; // any followed frame returning fewer than the last detected one
  SiftMatcher n(Reference::create(seq.reference, cameraFor(kImage)), byCount);
  const std::vector<MatchStats> counted = followSequence(n, seq, "count");
  std::size_t lastDetected = 0; // what the last detected frame returned, within the budget
  int redetected = 0;
  for (std::size_t k = 0; k + 1 < counted.size(); ++k) {
    if (counted[k].path != FramePath::Followed) {
      lastDetected = std::min(returnedCount(counted[k]), static_cast<std::size_t>(byCount.follow.maxPatches));
      continue;
    }
    const bool due = counted[k].inliers < lastDetected;
    EXPECT_EQ(counted[k + 1].detectReason == DetectReason::RedetectCount, due) << "frame " << k + 1;
    redetected += due ? 1 : 0;
  }
  EXPECT_GE(redetected, 1);
}

// a scene with relief is verified by the fundamental matrix and predicted through its dominant plane (RANSAC over the
// last frame's correspondences, constant velocity, the coarse correction); on this planar sequence every frame after
// the first is followed
TEST(SiftMatcherFollowing, FundamentalGeometryFollowsThroughTheDominantPlane)
{
  const WarpedSequence seq = makeSequence(kImage, driftingWarps(8));
  MatchOptions fundamental;
  fundamental.geometry = Geometry::Fundamental;
  SiftMatcher m(Reference::create(seq.reference, cameraFor(kImage)), fundamental);
  const std::vector<MatchStats> stats = followSequence(m, seq, "fundamental");
  EXPECT_EQ(stats[0].detectReason, DetectReason::NoPrediction);
  for (std::size_t k = 1; k < stats.size(); ++k) {
    EXPECT_EQ(stats[k].path, FramePath::Followed) << "frame " << k << ": " << toString(stats[k].detectReason);
    EXPECT_GT(stats[k].followCoarseInliers, 0u) << "frame " << k << ": the coarse correction of the plane";
  }
}

// following is off with tracking off, without refinement, without a model, and when given features
TEST(SiftMatcherFollowing, DisabledWhereItCannotRun)
{
  const WarpedSequence seq = makeSequence(kImage, driftingWarps(3));
  const std::shared_ptr<const Reference> ref = Reference::create(seq.reference, cameraFor(kImage));
  std::vector<MatchOptions> off(4);
  off[0].follow.enabled = false;
  off[1].tracking.enabled = false;
  off[2].refine.enabled = false;
  off[3].geometry = Geometry::None;
  for (const MatchOptions &o : off) {
    SiftMatcher m(ref, o);
    for (const cv::Mat &frame : seq.frames) {
      m.match(frame);
      EXPECT_EQ(m.lastStats().detectReason, DetectReason::Disabled);
      EXPECT_FALSE(m.lastStats().followAttempted);
      EXPECT_NE(m.lastStats().path, FramePath::Followed);
    }
  }
}

// the names of the new enums, as the logs write them
TEST(SiftMatcherFollowing, NamesOfPathsAndReasons)
{
  EXPECT_EQ(toString(FramePath::Followed), "followed");
  EXPECT_EQ(toString(FramePath::Guided), "guided");
  EXPECT_EQ(toString(FramePath::Full), "full");
  EXPECT_EQ(toString(DetectReason::RedetectCount), "redetect-count");
  EXPECT_EQ(toString(DetectReason::RetentionDrop), "retention-drop");
}

} // namespace
