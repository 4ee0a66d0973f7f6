// SiftMatcher on sequences: tracked frames give the correspondences full matching gives, and a prediction
// that fails (a 40 px jump, half the image suddenly occluded, another texture) falls back to full matching.
#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <siftvs/Exception.h>
#include <siftvs/perception/SiftMatcher.h>

#include "KeyPointConversion.h"
#include "Reference.h"

#include "SyntheticImages.h"
#include "UnrefinedMatching.h"

namespace
{

using siftvs::Correspondences;
using siftvs::Exception;
using namespace siftvs::perception;
using namespace siftvs::perception::test;

// --- tolerances ------------------------------------------------------------------------------------
const cv::Size kImage(640, 480); // the resolution the default pipeline is tuned for
// 640×480 texture: SIFT localisation error grows with keypoint size (see test_sift_matcher.cpp), and the
// default detects at half resolution
constexpr double kMaxErrorPx = 1.5;
constexpr double kMinFractionWithin = 0.95; // share of correspondences under kMaxErrorPx
// a tracked frame must find (nearly) every pair full matching finds; it may find more, since a window holds
// fewer look-alikes than the whole reference (the ratio test passes more often)
constexpr double kMinSharedWithFull = 0.95;
constexpr double kMinTrackedVsFull = 0.95; // tracked count / full count

// the shared sequences' motions at this file's image size
std::vector<cv::Matx33d> convergingWarps(int frames) { return test::convergingWarps(kImage, frames); }
std::vector<cv::Matx33d> driftingWarps(int frames) { return test::driftingWarps(kImage, frames); }

// full matching only, for comparisons
MatchOptions noTracking()
{
  MatchOptions mo = unrefinedMatching();
  mo.tracking.enabled = false;
  return mo;
}

// share of correspondences within kMaxErrorPx of the true warp
double fractionCorrect(const Correspondences &c, const cv::Matx33d &H, const vpCameraParameters &cam)
{
  return fractionBelow(transferErrorsPx(c, H, cam), kMaxErrorPx);
}

// one line of stats per frame in the test log
void report(const std::string &what, std::size_t frame, const MatchStats &s)
{
  std::cout << "[measured] " << what << " frame " << frame << ": " << (s.tracked ? "tracked" : "full") << " ("
            << toString(s.fallback) << ") window " << s.windowPx << " px, prediction error " << s.predictionErrorPx
            << " px, guided " << s.trackedInliers << "/" << s.trackedMatches << ", inliers " << s.inliers
            << " | extract " << s.extractMs << " match " << s.matchMs << " verify " << s.verifyMs << " ms" << std::endl;
}

// the returned correspondences are the detected keypoints' own (measured position, size, angle): none is
// predicted, whichever way it was matched
void expectMeasuredAttributes(const SiftMatcher &m, const Correspondences &c)
{
  ASSERT_EQ(m.lastMatches().size(), c.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto [ic, ir] = m.lastMatches()[k];
    const siftvs::SiftPoint cur = toSiftPoint(m.currentKeypoints()[static_cast<std::size_t>(ic)], m.cameraParameters());
    const siftvs::SiftPoint des =
        toSiftPoint(m.referenceKeypoints()[static_cast<std::size_t>(ir)], m.cameraParameters());
    EXPECT_EQ(c[k].current.x, cur.x);
    EXPECT_EQ(c[k].current.y, cur.y);
    EXPECT_EQ(c[k].current.scale, cur.scale);
    EXPECT_EQ(c[k].current.angle, cur.angle);
    EXPECT_EQ(c[k].desired.x, des.x);
    EXPECT_EQ(c[k].desired.scale, des.scale);
  }
}

// on a smooth converging sequence, tracked frames return what full matching of the same frame returns
TEST(SiftMatcherTracking, TrackedFramesMatchLikeFullMatching)
{
  const WarpedSequence seq = makeSequence(kImage, convergingWarps(12));
  const vpCameraParameters cam = cameraFor(kImage);
  const std::shared_ptr<const Reference> ref = Reference::create(seq.reference, cam);
  SiftMatcher tracker(ref, unrefinedMatching());
  SiftMatcher full(ref, noTracking());
  int trackedFrames = 0;
  for (std::size_t k = 0; k < seq.frames.size(); ++k) {
    const Correspondences c = tracker.match(seq.frames[k]);
    const Correspondences cFull = full.match(seq.frames[k]);
    const MatchStats &s = tracker.lastStats();
    report("converging", k, s);
    EXPECT_EQ(full.lastStats().fallback, FallbackReason::Disabled);
    EXPECT_GE(fractionCorrect(c, seq.H[k], cam), kMinFractionWithin) << "frame " << k;
    expectMeasuredAttributes(tracker, c);
    if (k == 0) {
      EXPECT_FALSE(s.tracked);
      EXPECT_EQ(s.fallback, FallbackReason::NoPrediction);
      continue;
    }
    EXPECT_TRUE(s.guidedAttempted);
    // from the third frame on the constant-velocity prediction is good to a few pixels
    if (k >= 2) {
      EXPECT_TRUE(s.tracked) << "frame " << k << ": " << toString(s.fallback);
    }
    if (!s.tracked) {
      continue;
    }
    ++trackedFrames;
    EXPECT_EQ(s.fallback, FallbackReason::None);
    EXPECT_EQ(s.inliers, c.size());
    EXPECT_EQ(s.trackedInliers, s.inliers);
    EXPECT_GE(s.windowPx, MatchOptions().tracking.windowPx);
    EXPECT_GE(s.predictionErrorPx, 0.0);
    EXPECT_LT(s.predictionErrorPx, s.windowPx);
    // the same pairs as full matching, with identical values (both sides are the same detections)
    std::map<std::pair<int, int>, std::size_t> trackedIndex;
    for (std::size_t i = 0; i < c.size(); ++i) {
      trackedIndex[tracker.lastMatches()[i]] = i;
    }
    std::size_t shared = 0;
    for (std::size_t i = 0; i < cFull.size(); ++i) {
      const auto it = trackedIndex.find(full.lastMatches()[i]);
      if (it == trackedIndex.end()) {
        continue;
      }
      ++shared;
      EXPECT_EQ(c[it->second].current.x, cFull[i].current.x);
      EXPECT_EQ(c[it->second].current.scale, cFull[i].current.scale);
      EXPECT_EQ(c[it->second].current.angle, cFull[i].current.angle);
      EXPECT_EQ(c[it->second].desired.y, cFull[i].desired.y);
    }
    const double sharedFraction = static_cast<double>(shared) / static_cast<double>(cFull.size());
    std::cout << "[measured]   tracked " << c.size() << ", full " << cFull.size() << ", shared " << shared << " ("
              << sharedFraction << " of full)" << std::endl;
    EXPECT_GE(sharedFraction, kMinSharedWithFull) << "frame " << k;
    EXPECT_GE(static_cast<double>(c.size()), kMinTrackedVsFull * static_cast<double>(cFull.size())) << "frame " << k;
  }
  EXPECT_GE(trackedFrames, 10);
}

// a 40 px jump is outside the window: the frame is fully matched, correctly, and says why
TEST(SiftMatcherTracking, JumpOf40PxFallsBackToFullMatching)
{
  std::vector<cv::Matx33d> Hs = driftingWarps(6);
  const cv::Matx33d jumped = translation(40.0, 0.0) * Hs.back();
  Hs.push_back(jumped); // the jump
  Hs.push_back(jumped); // staying there
  Hs.push_back(jumped);
  const WarpedSequence seq = makeSequence(kImage, Hs);
  const vpCameraParameters cam = cameraFor(kImage);
  const std::shared_ptr<const Reference> ref = Reference::create(seq.reference, cam);
  SiftMatcher tracker(ref, unrefinedMatching());
  SiftMatcher full(ref, noTracking());
  const std::size_t jump = 6;
  for (std::size_t k = 0; k < seq.frames.size(); ++k) {
    const Correspondences c = tracker.match(seq.frames[k]);
    const MatchStats s = tracker.lastStats();
    report("jump", k, s);
    EXPECT_GE(fractionCorrect(c, seq.H[k], cam), kMinFractionWithin) << "frame " << k;
    if (k >= 2 && k < jump) {
      EXPECT_TRUE(s.tracked) << "frame " << k;
      EXPECT_LT(s.windowPx, 15.0); // the jump is far outside
    }
    if (k == jump) {
      EXPECT_FALSE(s.tracked);
      EXPECT_TRUE(s.guidedAttempted);
      EXPECT_TRUE(s.fallback == FallbackReason::TooFewTracked || s.fallback == FallbackReason::InlierDrop ||
                  s.fallback == FallbackReason::LowInlierRatio)
          << toString(s.fallback);
      EXPECT_LT(s.trackedInliers, s.inliers / 2); // the prediction found little ...
      full.match(seq.frames[k]);
      // ... and the frame got what full matching alone gets
      EXPECT_EQ(s.inliers, full.lastStats().inliers);
      EXPECT_GT(s.predictionErrorPx, 35.0); // measured against the full match's model
      expectMeasuredAttributes(tracker, c);
    }
    if (k == jump + 2) {
      EXPECT_TRUE(s.tracked) << toString(s.fallback); // tracking resumes once the motion is smooth again
    }
  }
}

// half the image is suddenly covered by another texture: the inlier count halves, the frame is fully matched
TEST(SiftMatcherTracking, SuddenHalfOcclusionFallsBackToFullMatching)
{
  std::vector<cv::Matx33d> Hs = driftingWarps(5);
  const WarpedSequence seq = makeSequence(kImage, Hs);
  const vpCameraParameters cam = cameraFor(kImage);
  const std::shared_ptr<const Reference> ref = Reference::create(seq.reference, cam);
  SiftMatcher tracker(ref, unrefinedMatching());
  for (std::size_t k = 0; k < seq.frames.size(); ++k) {
    tracker.match(seq.frames[k]);
    report("before occlusion", k, tracker.lastStats());
  }
  ASSERT_TRUE(tracker.lastStats().tracked);
  const std::size_t before = tracker.lastStats().inliers;
  // the last pose again, right half occluded by an unrelated textured object
  cv::Mat occluded = seq.frames.back().clone();
  const cv::Rect right(kImage.width / 2, 0, kImage.width - kImage.width / 2, kImage.height);
  makeTexture(right.size(), 4242).copyTo(occluded(right));
  const Correspondences c = tracker.match(occluded);
  const MatchStats s = tracker.lastStats();
  report("occluded", 0, s);
  EXPECT_FALSE(s.tracked);
  EXPECT_EQ(s.fallback, FallbackReason::InlierDrop);
  EXPECT_LT(s.inliers, before * 7 / 10);
  EXPECT_GT(s.inliers, before / 4);
  EXPECT_GE(fractionCorrect(c, seq.H.back(), cam), kMinFractionWithin);
  // every correspondence is on the visible half (a keypoint's support may reach a few px over the edge)
  constexpr double kEdgeMarginPx = 8.0;
  for (const auto &corr : c) {
    EXPECT_LT(toPixel(corr.current, cam).x, right.x + kEdgeMarginPx);
  }
  // the occluder stays: the lower count is the new normal and the next frame is tracked again
  tracker.match(occluded);
  report("still occluded", 1, tracker.lastStats());
  EXPECT_TRUE(tracker.lastStats().tracked) << toString(tracker.lastStats().fallback);
}

// another texture: the prediction finds nothing, full matching finds nothing, the error says both
TEST(SiftMatcherTracking, NewTextureFallsBackAndFails)
{
  const WarpedSequence seq = makeSequence(kImage, driftingWarps(4));
  const vpCameraParameters cam = cameraFor(kImage);
  SiftMatcher tracker(cam, SiftOptions(), unrefinedMatching());
  tracker.setReference(seq.reference);
  for (const cv::Mat &frame : seq.frames) {
    tracker.match(frame);
  }
  ASSERT_TRUE(tracker.lastStats().tracked);
  Correspondences out(3);
  std::string message;
  try {
    tracker.match(makeTexture(kImage, 31337), out);
    ADD_FAILURE() << "no exception for another texture";
  }
  catch (const Exception &e) {
    EXPECT_EQ(static_cast<int>(e.code()), static_cast<int>(Exception::Code::TooFewCorrespondences));
    message = e.what();
  }
  const MatchStats s = tracker.lastStats();
  report("new texture", 0, s);
  EXPECT_FALSE(s.tracked);
  EXPECT_TRUE(s.guidedAttempted);
  EXPECT_EQ(s.fallback, FallbackReason::TooFewTracked);
  EXPECT_NE(message.find("tracking rejected (too-few-tracked)"), std::string::npos) << message;
  EXPECT_NE(message.find("geometrically consistent"), std::string::npos) << message;
  EXPECT_EQ(out.size(), 3u);
  EXPECT_TRUE(tracker.lastMatches().empty());
  // the failure dropped the prediction: the scene coming back is fully matched
  const Correspondences back = tracker.match(seq.frames.back());
  EXPECT_FALSE(tracker.lastStats().tracked);
  EXPECT_EQ(tracker.lastStats().fallback, FallbackReason::NoPrediction);
  EXPECT_GE(fractionCorrect(back, seq.H.back(), cam), kMinFractionWithin);
}

// tracking needs a point-to-point model, and can be switched off
TEST(SiftMatcherTracking, DisabledWithoutHomographyOrWhenOff)
{
  // a perspective warp (a fundamental matrix is degenerate for an identity or a near-affine warp of a plane)
  const cv::Size size(320, 240);
  const float w = static_cast<float>(size.width - 1);
  const float h = static_cast<float>(size.height - 1);
  const std::vector<cv::Point2f> from{{0, 0}, {w, 0}, {w, h}, {0, h}};
  const std::vector<cv::Point2f> to{{30, 12}, {w - 8, 0}, {w, h}, {18, h - 25}};
  const cv::Matx33d H(cv::getPerspectiveTransform(from, to));
  const WarpedSequence seq = makeSequence(size, {H, translation(1.0, 0.0) * H});
  const vpCameraParameters cam = cameraFor(size);
  for (const Geometry g : {Geometry::Fundamental, Geometry::None}) {
    MatchOptions mo = unrefinedMatching();
    mo.geometry = g;
    SiftMatcher m(cam, SiftOptions(), mo);
    m.setReference(seq.reference);
    m.match(seq.frames[0]);
    m.match(seq.frames[1]);
    EXPECT_FALSE(m.lastStats().tracked) << toString(g);
    EXPECT_EQ(m.lastStats().fallback, FallbackReason::Disabled) << toString(g);
    EXPECT_FALSE(m.lastStats().guidedAttempted);
  }
  SiftMatcher off(cam, SiftOptions(), noTracking());
  off.setReference(seq.reference);
  off.match(seq.frames[0]);
  off.match(seq.frames[1]);
  EXPECT_EQ(off.lastStats().fallback, FallbackReason::Disabled);
}

// resetTracking() and a new reference both forget the prediction
TEST(SiftMatcherTracking, ResetAndNewReferenceForgetThePrediction)
{
  const WarpedSequence seq = makeSequence(cv::Size(320, 240), driftingWarps(3));
  const vpCameraParameters cam = cameraFor(cv::Size(320, 240));
  SiftMatcher m(cam, SiftOptions(), unrefinedMatching());
  m.setReference(seq.reference);
  m.match(seq.frames[0]);
  m.match(seq.frames[1]);
  EXPECT_TRUE(m.lastStats().tracked) << toString(m.lastStats().fallback);
  m.resetTracking();
  m.match(seq.frames[2]);
  EXPECT_EQ(m.lastStats().fallback, FallbackReason::NoPrediction);
  m.setReference(seq.reference);
  m.match(seq.frames[2]);
  EXPECT_EQ(m.lastStats().fallback, FallbackReason::NoPrediction);
  EXPECT_EQ(toString(FallbackReason::InlierDrop), "inlier-drop");
}

} // namespace
