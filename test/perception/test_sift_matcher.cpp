// SiftMatcher on image pairs related by known warps of a synthetic texture, options and error paths.
#include <cmath>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <visp3/core/vpImage.h>

#include <siftvs/Exception.h>
#include <siftvs/perception/SiftMatcher.h>

#include "Reference.h"
#include "SiftExtractor.h"
#include "SiftMatcherInternals.h"

#include "SyntheticImages.h"
#include "UnrefinedMatching.h"

namespace
{

using siftvs::Correspondences;
using siftvs::Exception;
using namespace siftvs::perception;
using namespace siftvs::perception::test;

// --- tolerances ------------------------------------------------------------------------------------
const cv::Size kImage(320, 240);      // main test resolution
const cv::Size kLargeImage(640, 480); // for the 0.5 downscale case (detection at 320×240)
constexpr double kMaxErrorPx = 1.0;   // transfer error that counts as "correct" at full resolution
// 640×480 cases: the texture's shapes are twice as large in pixels, and SIFT localisation error grows with
// keypoint size (measured median 0.15–0.2 px under 8 px, 0.5 px at 16–32 px); 1.5 px = 0.75 px at downscale 0.5
constexpr double kMaxErrorLargePx = 1.5;
constexpr double kMinFractionWithin = 0.95; // required share of correspondences under the error limit
constexpr std::size_t kMinCorrespondences = 50;
constexpr double kScaleRelTol = 0.05; // median size ratio vs zoom (relative)
constexpr double kAngleTolDeg = 2.0;  // median wrapped angle difference vs expected
constexpr double kDeg = M_PI / 180.0;

// the default before "camera rate by default": detection at full resolution, every keypoint
SiftOptions fullResolution()
{
  SiftOptions so;
  so.downscale = 1.0;
  so.maxFeatures = 0;
  return so;
}

// accuracy summary of one run against the true homography
struct Measured
{
  std::size_t count = 0;
  double fractionWithin = 0.0; // under the error limit
  double medianErrorPx = 0.0;
  double medianScaleRatio = 0.0;       // current.scale / desired.scale
  double medianAngleDiffDeg = 0.0;     // wrap(current.angle − desired.angle)
  double medianScaleResidual = 0.0;    // |ratio / sqrt|det J(H)| − 1|, local zoom of any homography
  double medianAngleResidualDeg = 0.0; // |wrap(current.angle − J(H)^-T·desired direction)|
};

// Jacobian of the pixel homography at p (the local affine map of the warp)
cv::Matx22d jacobian(const cv::Matx33d &H, const cv::Point2d &p)
{
  const double w = H(2, 0) * p.x + H(2, 1) * p.y + H(2, 2);
  const cv::Point2d q = apply(H, p);
  return cv::Matx22d(H(0, 0) - q.x * H(2, 0), H(0, 1) - q.x * H(2, 1), H(1, 0) - q.y * H(2, 0),
                     H(1, 1) - q.y * H(2, 1)) *
         (1.0 / w);
}

// compares every correspondence with what the true warp predicts (square-pixel camera)
Measured measure(const Correspondences &c, const cv::Matx33d &H, const vpCameraParameters &cam, double limitPx)
{
  Measured m;
  m.count = c.size();
  const std::vector<double> err = transferErrorsPx(c, H, cam);
  m.fractionWithin = fractionBelow(err, limitPx);
  m.medianErrorPx = median(err);
  std::vector<double> ratio, dAngle, scaleRes, angleRes;
  for (const auto &k : c) {
    ratio.push_back(k.current.scale / k.desired.scale);
    dAngle.push_back(wrapPi(k.current.angle - k.desired.angle) / kDeg);
    const cv::Matx22d J = jacobian(H, toPixel(k.desired, cam));
    // SIFT's orientation is a dominant image gradient, and gradients map with J^-T (= J up to scale for a similarity)
    const cv::Vec2d dir = J.inv().t() * cv::Vec2d(std::cos(k.desired.angle), std::sin(k.desired.angle));
    angleRes.push_back(std::abs(wrapPi(k.current.angle - std::atan2(dir[1], dir[0]))) / kDeg);
    scaleRes.push_back(std::abs(ratio.back() / std::sqrt(std::abs(cv::determinant(J))) - 1.0));
  }
  m.medianScaleRatio = median(ratio);
  m.medianAngleDiffDeg = median(dAngle);
  m.medianScaleResidual = median(scaleRes);
  m.medianAngleResidualDeg = median(angleRes);
  return m;
}

// one line per case, so the measured numbers are visible in the test log
void report(const std::string &name, const Measured &m, const MatchStats &s)
{
  std::cout << "[measured] " << name << ": n=" << m.count << " within=" << m.fractionWithin
            << " medErr=" << m.medianErrorPx << "px scaleRatio=" << m.medianScaleRatio
            << " dAngle=" << m.medianAngleDiffDeg << "deg scaleRes=" << m.medianScaleResidual
            << " angleRes=" << m.medianAngleResidualDeg << "deg | kp " << s.keypoints << "/" << s.referenceKeypoints
            << " ratio " << s.ratioMatches << " mutual " << s.mutualMatches << " inliers " << s.inliers << " | extract "
            << s.extractMs << "ms match " << s.matchMs << "ms" << std::endl;
}

// runs the default matcher on a pair and measures it
Measured runPair(const std::string &name, const WarpedPair &pair, const SiftOptions &so = SiftOptions(),
                 const MatchOptions &mo = MatchOptions(), double limitPx = kMaxErrorPx)
{
  const vpCameraParameters cam = cameraFor(pair.reference.size());
  SiftMatcher matcher(cam, so, mo);
  matcher.setReference(pair.reference);
  const Correspondences c = matcher.match(pair.current);
  const Measured m = measure(c, pair.H, cam, limitPx);
  report(name, m, matcher.lastStats());
  return m;
}

// the accuracy contract shared by all warp cases
void expectAccurate(const Measured &m)
{
  EXPECT_GE(m.count, kMinCorrespondences);
  EXPECT_GE(m.fractionWithin, kMinFractionWithin);
}

// vpImage copy of a CV_8UC1 Mat
vpImage<unsigned char> toVisp(const cv::Mat &gray)
{
  vpImage<unsigned char> I(static_cast<unsigned int>(gray.rows), static_cast<unsigned int>(gray.cols));
  for (int r = 0; r < gray.rows; ++r) {
    std::copy(gray.ptr<unsigned char>(r), gray.ptr<unsigned char>(r) + gray.cols, I[static_cast<unsigned int>(r)]);
  }
  return I;
}

// expects fn to throw siftvs::Exception with this code; returns its message
std::string expectThrowCode(const std::function<void()> &fn, Exception::Code code)
{
  try {
    fn();
  }
  catch (const Exception &e) {
    EXPECT_EQ(static_cast<int>(e.code()), static_cast<int>(code)) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no siftvs::Exception thrown";
  return {};
}

// --- known warps -----------------------------------------------------------------------------------

// content turned +30° counter-clockwise on screen: OpenCV angles are clockwise, so Δangle = −30°
TEST(SiftMatcherWarp, RotationCounterClockwiseGivesNegativeAngleShift)
{
  const Measured m = runPair("rot+30", makePair(kImage, rotationZoom(kImage, 30.0, 1.0)));
  expectAccurate(m);
  EXPECT_NEAR(m.medianAngleDiffDeg, -30.0, kAngleTolDeg);
  EXPECT_NEAR(m.medianScaleRatio, 1.0, kScaleRelTol);
}

// clockwise by 45° gives +45°, including keypoints whose angles cross the 0/360 cut
TEST(SiftMatcherWarp, RotationClockwiseGivesPositiveAngleShift)
{
  const Measured m = runPair("rot-45", makePair(kImage, rotationZoom(kImage, -45.0, 1.0)));
  expectAccurate(m);
  EXPECT_NEAR(m.medianAngleDiffDeg, 45.0, kAngleTolDeg);
}

// zoom 1.3 about the centre: every keypoint size grows by 1.3, angles unchanged
TEST(SiftMatcherWarp, ZoomInScalesKeypointSizes)
{
  const double zoom = 1.3;
  const Measured m = runPair("zoom1.3", makePair(kImage, rotationZoom(kImage, 0.0, zoom)));
  expectAccurate(m);
  EXPECT_NEAR(m.medianScaleRatio, zoom, kScaleRelTol * zoom);
  EXPECT_NEAR(m.medianAngleDiffDeg, 0.0, kAngleTolDeg);
}

// zoom out and rotation together
TEST(SiftMatcherWarp, ZoomOutAndRotationCombine)
{
  const double zoom = 0.8;
  const Measured m = runPair("zoom0.8rot-20", makePair(kImage, rotationZoom(kImage, -20.0, zoom)));
  expectAccurate(m);
  EXPECT_NEAR(m.medianScaleRatio, zoom, kScaleRelTol * zoom);
  EXPECT_NEAR(m.medianAngleDiffDeg, 20.0, kAngleTolDeg);
}

// perspective warp (a tilted plane): scale and angle follow the local Jacobian of H at each point
TEST(SiftMatcherWarp, PerspectiveFollowsLocalJacobian)
{
  const float w = static_cast<float>(kImage.width - 1);
  const float h = static_cast<float>(kImage.height - 1);
  const std::vector<cv::Point2f> from{{0, 0}, {w, 0}, {w, h}, {0, h}};
  const std::vector<cv::Point2f> to{{30, 12}, {w - 8, 0}, {w, h}, {18, h - 25}};
  const cv::Matx33d H(cv::getPerspectiveTransform(from, to));
  const Measured m = runPair("perspective", makePair(kImage, H));
  expectAccurate(m);
  EXPECT_LT(m.medianScaleResidual, kScaleRelTol);
  EXPECT_LT(m.medianAngleResidualDeg, kAngleTolDeg);
}

// the fundamental-matrix model also works on the planar scene (weaker but still accurate here)
TEST(SiftMatcherWarp, FundamentalGeometryOnPerspective)
{
  MatchOptions mo;
  mo.geometry = Geometry::Fundamental;
  const float w = static_cast<float>(kImage.width - 1);
  const float h = static_cast<float>(kImage.height - 1);
  const std::vector<cv::Point2f> from{{0, 0}, {w, 0}, {w, h}, {0, h}};
  const std::vector<cv::Point2f> to{{30, 12}, {w - 8, 0}, {w, h}, {18, h - 25}};
  const Measured m =
      runPair("perspective-F", makePair(kImage, cv::Matx33d(cv::getPerspectiveTransform(from, to))), SiftOptions(), mo);
  expectAccurate(m);
}

// without a geometric model, ratio + mutual tests alone are already clean on this texture
TEST(SiftMatcherWarp, RatioAndMutualAloneAreMostlyCorrect)
{
  MatchOptions mo;
  mo.geometry = Geometry::None;
  const Measured m = runPair("rot+30-none", makePair(kImage, rotationZoom(kImage, 30.0, 1.0)), SiftOptions(), mo);
  expectAccurate(m);
}

// mean signed transfer error H·p_ref − p_cur over a half turn (an exact pixel permutation, A = −I):
// a position bias b common to both images shows up as −2b, whatever the texture
cv::Point2d halfTurnMeanError(const cv::Size &size, double downscale, bool correct)
{
  const cv::Mat ref = makeTexture(size, 11);
  cv::Mat cur;
  cv::flip(ref, cur, -1);
  const cv::Matx33d H(-1, 0, size.width - 1, 0, -1, size.height - 1, 0, 0, 1);
  const vpCameraParameters cam = cameraFor(size);
  SiftOptions so;
  so.downscale = downscale;
  so.correctUpsamplingOffset = correct;
  SiftMatcher matcher(cam, so, unrefinedMatching()); // SIFT's own positions: the refinement has no such bias
  matcher.setReference(ref);
  const Correspondences c = matcher.match(cur);
  EXPECT_GE(c.size(), kMinCorrespondences);
  cv::Point2d sum(0, 0);
  for (const auto &k : c) {
    sum += apply(H, toPixel(k.desired, cam)) - toPixel(k.current, cam);
  }
  const cv::Point2d mean = sum * (1.0 / static_cast<double>(c.size()));
  std::cout << "[measured] half-turn " << size << " downscale " << downscale << (correct ? " corrected" : " raw")
            << ": mean error (" << mean.x << ", " << mean.y << ") px, n=" << c.size() << std::endl;
  return mean;
}

// OpenCV's +0.25 px bias (×1/downscale at full resolution) is visible without the correction and gone with it;
// at 0.5 this also checks the (u_d + 0.5)/s − 0.5 mapping, which a plain u_d/s would miss by 0.5 px
TEST(SiftMatcherWarp, HalfTurnShowsNoPositionBias)
{
  constexpr double kBiasTolPx = 0.05; // mean over > 100 points; measured < 0.01
  for (const auto &[size, downscale] :
       {std::make_pair(kImage, 1.0), std::make_pair(kLargeImage, 0.5), std::make_pair(kLargeImage, 0.6)}) {
    const double bias = kOpenCvSiftUpsamplingOffsetPx / downscale; // in full-resolution pixels
    const cv::Point2d raw = halfTurnMeanError(size, downscale, false);
    EXPECT_NEAR(raw.x, -2.0 * bias, 2.0 * kBiasTolPx);
    EXPECT_NEAR(raw.y, -2.0 * bias, 2.0 * kBiasTolPx);
    const cv::Point2d corrected = halfTurnMeanError(size, downscale, true);
    EXPECT_NEAR(corrected.x, 0.0, kBiasTolPx);
    EXPECT_NEAR(corrected.y, 0.0, kBiasTolPx);
  }
}

// --- options ---------------------------------------------------------------------------------------

// share of correspondences within 1 px on a pair
double measureWithin1(const WarpedPair &pair, const SiftOptions &so)
{
  const vpCameraParameters cam = cameraFor(pair.reference.size());
  SiftMatcher matcher(cam, so);
  matcher.setReference(pair.reference);
  return fractionBelow(transferErrorsPx(matcher.match(pair.current), pair.H, cam), 1.0);
}

// detection at half resolution, positions and sizes mapped back to 640×480 pixels
TEST(SiftMatcherOptions, HalfDownscaleMapsBackToFullResolution)
{
  SiftOptions so;
  so.downscale = 0.5;
  const double zoom = 1.2;
  const WarpedPair pair = makePair(kLargeImage, rotationZoom(kLargeImage, 20.0, zoom));
  const Measured m = runPair("640x480-downscale0.5", pair, so, MatchOptions(), kMaxErrorLargePx);
  expectAccurate(m);
  EXPECT_NEAR(m.medianScaleRatio, zoom, kScaleRelTol * zoom);
  EXPECT_NEAR(m.medianAngleDiffDeg, -20.0, kAngleTolDeg);
  // the same pair at full resolution, for the accuracy comparison in docs/perception.md
  const Measured full = runPair("640x480-downscale1", pair, fullResolution(), MatchOptions(), kMaxErrorLargePx);
  expectAccurate(full);
  // and with the default options (downscale 0.6, a non-integer factor)
  const Measured def = runPair("640x480-default", pair, SiftOptions(), MatchOptions(), kMaxErrorLargePx);
  expectAccurate(def);
  EXPECT_NEAR(def.medianScaleRatio, zoom, kScaleRelTol * zoom);
  EXPECT_NEAR(def.medianAngleDiffDeg, -20.0, kAngleTolDeg);
  // informational comparison at the 1 px limit (for docs/perception.md)
  std::cout << "[measured] 640x480 within 1 px: downscale 0.5 " << measureWithin1(pair, so) << ", downscale 1 "
            << measureWithin1(pair, fullResolution()) << std::endl;
}

// reference keypoint count of one option set on the standard texture
std::size_t referenceKeypoints(const SiftOptions &so)
{
  SiftMatcher matcher(cameraFor(kImage), so);
  matcher.setReference(makeTexture(kImage, 7));
  return matcher.referenceKeypoints().size();
}

// fewer layers per octave sample scale more coarsely, hence fewer extrema
TEST(SiftMatcherOptions, FewerOctaveLayersGiveFewerKeypoints)
{
  SiftOptions one = fullResolution();
  one.octaveLayers = 1;
  const std::size_t nDefault = referenceKeypoints(fullResolution());
  const std::size_t nOne = referenceKeypoints(one);
  std::cout << "[measured] keypoints octaveLayers 3: " << nDefault << ", 1: " << nOne << std::endl;
  EXPECT_LT(nOne, nDefault);
}

// maxFeatures is a hard cap that keeps the strongest responses
TEST(SiftMatcherOptions, MaxFeaturesIsAHardCapOnStrongest)
{
  const cv::Mat texture = makeTexture(kImage, 7);
  SiftOptions noCap;
  noCap.maxFeatures = 0;
  SiftMatcher all(cameraFor(kImage), noCap);
  all.setReference(texture);
  SiftOptions so;
  so.maxFeatures = 100;
  SiftMatcher capped(cameraFor(kImage), so);
  capped.setReference(texture);
  ASSERT_GT(all.referenceKeypoints().size(), 100u);
  ASSERT_EQ(capped.referenceKeypoints().size(), 100u);
  std::vector<double> responses;
  for (const auto &kp : all.referenceKeypoints()) {
    responses.push_back(kp.response);
  }
  std::sort(responses.rbegin(), responses.rend());
  for (const auto &kp : capped.referenceKeypoints()) {
    EXPECT_GE(kp.response, responses[99]);
  }
  // still enough to servo on a pure rotation
  const WarpedPair pair = makePair(kImage, rotationZoom(kImage, 30.0, 1.0));
  const Measured m = runPair("maxFeatures100", pair, so);
  EXPECT_GE(m.fractionWithin, kMinFractionWithin);
  EXPECT_GE(m.count, 20u);
}

// a smaller detection image has fewer keypoints
TEST(SiftMatcherOptions, DownscaleGivesFewerKeypoints)
{
  SiftOptions half;
  half.downscale = 0.5;
  half.sparseKeypoints = 0; // the downscale itself, not the sparse references' adaptation
  EXPECT_LT(referenceKeypoints(half), referenceKeypoints(fullResolution()));
}

// every out-of-range option is rejected with a message naming it
TEST(SiftMatcherOptions, BadOptionsAreRejected)
{
  const vpCameraParameters cam = cameraFor(kImage);
  const std::vector<std::pair<std::string, std::function<void(SiftOptions &)>>> badSift{
      {"octaveLayers", [](SiftOptions &o) { o.octaveLayers = 0; }},
      {"maxFeatures", [](SiftOptions &o) { o.maxFeatures = -1; }},
      {"downscale", [](SiftOptions &o) { o.downscale = 0.0; }},
      {"downscale", [](SiftOptions &o) { o.downscale = 1.5; }},
      {"downscale", [](SiftOptions &o) { o.downscale = std::nan(""); }},
      {"contrastThreshold", [](SiftOptions &o) { o.contrastThreshold = -0.1; }},
      {"edgeThreshold", [](SiftOptions &o) { o.edgeThreshold = 0.5; }},
      {"sigma", [](SiftOptions &o) { o.sigma = 0.0; }},
  };
  for (const auto &[field, mutate] : badSift) {
    SiftOptions o;
    mutate(o);
    const std::string msg = expectThrowCode([&] { SiftMatcher m(cam, o); }, Exception::Code::InvalidArgument);
    EXPECT_NE(msg.find(field), std::string::npos) << msg;
  }
  const std::vector<std::pair<std::string, std::function<void(MatchOptions &)>>> badMatch{
      {"ratio", [](MatchOptions &o) { o.ratio = 0.0; }},
      {"ratio", [](MatchOptions &o) { o.ratio = 1.01; }},
      {"geometry", [](MatchOptions &o) { o.geometry = static_cast<Geometry>(7); }},
      {"ransacThresholdPx", [](MatchOptions &o) { o.ransacThresholdPx = 0.0; }},
      {"ransacConfidence", [](MatchOptions &o) { o.ransacConfidence = 1.0; }},
      {"ransacMaxIterations", [](MatchOptions &o) { o.ransacMaxIterations = 0; }},
      {"fundamentalMinGain", [](MatchOptions &o) { o.fundamentalMinGain = -0.1; }},
      {"fundamentalMinGain", [](MatchOptions &o) { o.fundamentalMinGain = std::nan(""); }},
      {"minMatches", [](MatchOptions &o) { o.minMatches = 0; }},
      {"fullMatcher", [](MatchOptions &o) { o.fullMatcher = static_cast<FullMatcher>(5); }},
      {"kdTreeChecks", [](MatchOptions &o) { o.kdTreeChecks = 0; }},
      {"estimator", [](MatchOptions &o) { o.estimator = static_cast<Estimator>(9); }},
      {"tracking.windowPx", [](MatchOptions &o) { o.tracking.windowPx = 0.0; }},
      {"tracking.windowGrowth", [](MatchOptions &o) { o.tracking.windowGrowth = -1.0; }},
      {"tracking.maxWindowPx", [](MatchOptions &o) { o.tracking.maxWindowPx = 5.0; }}, // < windowPx
      {"tracking.maxDescriptorDistance", [](MatchOptions &o) { o.tracking.maxDescriptorDistance = 0.0; }},
      {"tracking.minInliers", [](MatchOptions &o) { o.tracking.minInliers = 0; }},
      {"tracking.minRetention", [](MatchOptions &o) { o.tracking.minRetention = 1.5; }},
      {"tracking.minInlierRatio", [](MatchOptions &o) { o.tracking.minInlierRatio = std::nan(""); }},
      {"refine.scaleLevels", [](MatchOptions &o) { o.refine.scaleLevels = 5; }},
      {"follow.maxPatches", [](MatchOptions &o) { o.follow.maxPatches = 0; }},
      {"follow.marginPx", [](MatchOptions &o) { o.follow.marginPx = -1.0; }},
      {"follow.redetectFraction", [](MatchOptions &o) { o.follow.redetectFraction = 1.5; }},
      {"follow.redetectPeriod", [](MatchOptions &o) { o.follow.redetectPeriod = -1; }},
      {"follow.orderCellPx", [](MatchOptions &o) { o.follow.orderCellPx = std::nan(""); }},
  };
  for (const auto &[field, mutate] : badMatch) {
    MatchOptions o;
    mutate(o);
    const std::string msg =
        expectThrowCode([&] { SiftMatcher m(cam, SiftOptions(), o); }, Exception::Code::InvalidArgument);
    EXPECT_NE(msg.find(field), std::string::npos) << msg;
    EXPECT_NE(msg.find("MatchOptions"), std::string::npos) << msg;
  }
  // the same checks for a matcher on a shared reference
  MatchOptions bad;
  bad.tracking.minInliers = 0;
  const auto ref = Reference::create(makeTexture(kImage, 7), cam);
  expectThrowCode([&] { SiftMatcher m(ref, bad); }, Exception::Code::InvalidArgument);
  EXPECT_EQ(toString(FullMatcher::KdTree), "kd-tree");
  EXPECT_EQ(toString(Estimator::UsacFast), "usac-fast");
}

// --- errors ----------------------------------------------------------------------------------------

// an untextured current image is reported, with its counts, and leaves the output alone
TEST(SiftMatcherErrors, BlankCurrentImageIsTooFewCorrespondences)
{
  SiftMatcher matcher(cameraFor(kImage));
  matcher.setReference(makeTexture(kImage, 7));
  Correspondences out(3);
  const cv::Mat blank(kImage, CV_8UC1, cv::Scalar(90));
  const std::string msg = expectThrowCode([&] { matcher.match(blank, out); }, Exception::Code::TooFewCorrespondences);
  EXPECT_NE(msg.find("only 0 keypoints in current image"), std::string::npos) << msg;
  EXPECT_EQ(out.size(), 3u);
  EXPECT_EQ(matcher.lastStats().keypoints, 0u);
  EXPECT_GT(matcher.lastStats().referenceKeypoints, 0u);
  EXPECT_TRUE(matcher.lastMatches().empty());
  EXPECT_TRUE(matcher.lastModel().empty());
}

// a different texture has keypoints but no geometrically consistent match set
TEST(SiftMatcherErrors, UnrelatedSceneIsTooFewCorrespondences)
{
  SiftMatcher matcher(cameraFor(kImage));
  matcher.setReference(makeTexture(kImage, 7));
  const std::string msg =
      expectThrowCode([&] { matcher.match(makeTexture(kImage, 12345)); }, Exception::Code::TooFewCorrespondences);
  EXPECT_NE(msg.find("geometrically consistent"), std::string::npos) << msg;
  EXPECT_GT(matcher.lastStats().keypoints, 100u);
  EXPECT_LT(matcher.lastStats().inliers, 8u);
}

// a blank reference is refused at once and does not replace a previous one
TEST(SiftMatcherErrors, BlankReferenceKeepsPreviousReference)
{
  SiftMatcher matcher(cameraFor(kImage));
  const std::string msg = expectThrowCode([&] { matcher.setReference(cv::Mat(kImage, CV_8UC1, cv::Scalar(0))); },
                                          Exception::Code::TooFewCorrespondences);
  EXPECT_NE(msg.find("only 0 keypoints in reference image"), std::string::npos) << msg;
  EXPECT_FALSE(matcher.hasReference());
  const cv::Mat texture = makeTexture(kImage, 7);
  matcher.setReference(texture);
  const std::size_t n = matcher.referenceKeypoints().size();
  EXPECT_THROW(matcher.setReference(cv::Mat(kImage, CV_8UC1, cv::Scalar(0))), Exception);
  EXPECT_TRUE(matcher.hasReference());
  EXPECT_EQ(matcher.referenceKeypoints().size(), n);
  EXPECT_GE(matcher.match(texture).size(), kMinCorrespondences);
}

// match() before setReference()
TEST(SiftMatcherErrors, MatchWithoutReferenceIsNotInitialized)
{
  SiftMatcher matcher(cameraFor(kImage));
  expectThrowCode([&] { matcher.match(makeTexture(kImage, 7)); }, Exception::Code::NotInitialized);
}

// images of the wrong size or type, and intrinsics for another resolution
TEST(SiftMatcherErrors, InvalidImagesAreRejected)
{
  SiftMatcher matcher(cameraFor(kImage));
  expectThrowCode([&] { matcher.setReference(cv::Mat()); }, Exception::Code::InvalidArgument);
  expectThrowCode([&] { matcher.setReference(vpImage<unsigned char>()); }, Exception::Code::InvalidArgument);
  expectThrowCode([&] { matcher.setReference(cv::Mat(kImage, CV_16UC1, cv::Scalar(0))); },
                  Exception::Code::InvalidArgument);
  // principal point (320, 240) of a 640×480 camera is outside a 320×240 image
  SiftMatcher wrongCam(cameraFor(kLargeImage));
  const std::string msg =
      expectThrowCode([&] { wrongCam.setReference(makeTexture(kImage, 7)); }, Exception::Code::InvalidArgument);
  EXPECT_NE(msg.find("principal point"), std::string::npos) << msg;

  matcher.setReference(makeTexture(kImage, 7));
  const std::string sizeMsg =
      expectThrowCode([&] { matcher.match(makeTexture(cv::Size(300, 240), 7)); }, Exception::Code::InvalidArgument);
  EXPECT_NE(sizeMsg.find("300x240"), std::string::npos) << sizeMsg;
}

// a negative focal would flip the normalized axes
TEST(SiftMatcherErrors, NonPositiveFocalIsRejected)
{
  vpCameraParameters cam;
  cam.initPersProjWithoutDistortion(-300.0, 300.0, 160.0, 120.0); // ViSP itself refuses 0, not negatives
  expectThrowCode([&] { SiftMatcher m(cam); }, Exception::Code::InvalidArgument);
}

// --- API -------------------------------------------------------------------------------------------

// vpImage, gray Mat and BGR Mat inputs produce the same correspondences
TEST(SiftMatcherApi, ViSPGrayAndBgrInputsAgree)
{
  const WarpedPair pair = makePair(kImage, rotationZoom(kImage, 15.0, 1.1));
  SiftMatcher matcher(cameraFor(kImage));
  matcher.setReference(toVisp(pair.reference));
  // each call fully matched, as the first frame: a second call of the same image would be tracked
  const Correspondences fromVisp = matcher.match(toVisp(pair.current));
  matcher.resetTracking();
  const Correspondences fromGray = matcher.match(pair.current);
  matcher.resetTracking();
  cv::Mat bgr;
  cv::cvtColor(pair.current, bgr, cv::COLOR_GRAY2BGR);
  const Correspondences fromBgr = matcher.match(bgr);
  ASSERT_GE(fromVisp.size(), kMinCorrespondences);
  ASSERT_EQ(fromGray.size(), fromVisp.size());
  ASSERT_EQ(fromBgr.size(), fromVisp.size());
  for (std::size_t k = 0; k < fromVisp.size(); ++k) {
    EXPECT_EQ(fromGray[k].current.x, fromVisp[k].current.x);
    EXPECT_EQ(fromBgr[k].desired.angle, fromVisp[k].desired.angle);
  }
}

// stats, index pairs, pixel pairs and the model all describe the returned correspondences
TEST(SiftMatcherApi, AccessorsDescribeTheLastMatch)
{
  const WarpedPair pair = makePair(kImage, rotationZoom(kImage, 10.0, 1.15));
  const vpCameraParameters cam = cameraFor(kImage);
  SiftMatcher matcher(cam);
  matcher.setReference(pair.reference);
  Correspondences out;
  matcher.match(pair.current, out);
  const MatchStats &s = matcher.lastStats();
  EXPECT_EQ(s.referenceKeypoints, matcher.referenceKeypoints().size());
  EXPECT_EQ(s.keypoints, matcher.currentKeypoints().size());
  EXPECT_EQ(s.rawMatches, s.keypoints);
  EXPECT_LE(s.ratioMatches, s.rawMatches);
  EXPECT_LE(s.mutualMatches, s.ratioMatches);
  EXPECT_LE(s.inliers, s.mutualMatches);
  // the default refines the verified matches and returns the refined ones
  ASSERT_FALSE(s.refineFallback);
  EXPECT_EQ(s.refined + s.refineRejected, s.inliers);
  EXPECT_EQ(s.refined, out.size());
  EXPECT_GT(s.refined, s.inliers * 3 / 4);
  EXPECT_GT(s.extractMs, 0.0);
  EXPECT_GT(s.matchMs, 0.0);
  EXPECT_GT(s.verifyMs, 0.0);
  // disjoint stages: their sum fits in the whole call
  EXPECT_LE(s.extractMs + s.matchMs + s.verifyMs, s.totalMs);
  // a first frame is fully matched, and says why
  EXPECT_FALSE(s.tracked);
  EXPECT_EQ(s.fallback, FallbackReason::NoPrediction);
  EXPECT_FALSE(s.guidedAttempted);
  EXPECT_EQ(s.predictionErrorPx, -1.0);

  ASSERT_EQ(matcher.lastMatches().size(), out.size());
  const std::vector<PixelMatch> pixels = matcher.lastPixelMatches();
  ASSERT_EQ(pixels.size(), out.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    const cv::Point2d cur = toPixel(out[k].current, cam);
    EXPECT_NEAR(pixels[k].current.get_u(), cur.x, 1e-4);
    EXPECT_NEAR(pixels[k].current.get_v(), cur.y, 1e-4);
    const cv::Point2d des = toPixel(out[k].desired, cam);
    EXPECT_NEAR(pixels[k].desired.get_u(), des.x, 1e-4);
    EXPECT_NEAR(pixels[k].desired.get_v(), des.y, 1e-4);
  }

  // the RANSAC homography transfers points like the true one, to well under a pixel
  ASSERT_EQ(matcher.lastModel().rows, 3);
  const cv::Matx33d Hest(matcher.lastModel());
  for (const cv::Point2d p : {cv::Point2d(40, 40), cv::Point2d(280, 60), cv::Point2d(160, 120), cv::Point2d(60, 200)}) {
    EXPECT_LT(cv::norm(apply(Hest, p) - apply(pair.H, p)), 0.5) << p;
  }
}

// expects two correspondence lists to be identical, field by field
void expectIdentical(const Correspondences &a, const Correspondences &b)
{
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].current.x, b[k].current.x);
    EXPECT_EQ(a[k].current.y, b[k].current.y);
    EXPECT_EQ(a[k].current.scale, b[k].current.scale);
    EXPECT_EQ(a[k].current.angle, b[k].current.angle);
    EXPECT_EQ(a[k].desired.x, b[k].desired.x);
    EXPECT_EQ(a[k].desired.scale, b[k].desired.scale);
  }
}


// features extracted once for many references give what each match() would (a memory's pairs and localization)
TEST(SiftMatcherApi, GivenFeaturesMatchAsExtractedOnes)
{
  const WarpedPair pair = makePair(kImage, rotationZoom(kImage, 20.0, 0.9));
  const vpCameraParameters cam = cameraFor(kImage);
  SiftMatcher matcher(cam);
  matcher.setReference(pair.reference);
  const vpImage<unsigned char> current = toVisp(pair.current);
  const Correspondences extracted = matcher.match(current);
  const MatchStats byMatch = matcher.lastStats();
  matcher.resetTracking();
  const std::shared_ptr<const Reference> features = Reference::create(current, cam, matcher.siftOptions());
  Correspondences given;
  SiftMatcherInternals::matchExtracted(matcher, current,
                                       ExtractedFeatures{features->keypoints(), features->descriptors()}, given);
  ASSERT_GE(extracted.size(), kMinCorrespondences);
  expectIdentical(given, extracted);
  EXPECT_EQ(matcher.lastStats().keypoints, byMatch.keypoints);
  EXPECT_EQ(matcher.lastStats().mutualMatches, byMatch.mutualMatches);
  EXPECT_EQ(matcher.lastStats().inliers, byMatch.inliers);

  const cv::Mat wrongWidth(static_cast<int>(features->keypoints().size()), 64, CV_32F, cv::Scalar(0));
  EXPECT_THROW(SiftMatcherInternals::matchExtracted(matcher, current,
                                                    ExtractedFeatures{features->keypoints(), wrongWidth}, given),
               Exception);
}

// repeated calls reuse buffers and give identical results: a second matcher, or the same one after
// resetTracking() (the second call of the same image is otherwise tracked, see test_tracking.cpp)
TEST(SiftMatcherApi, RepeatedCallsAreDeterministic)
{
  const WarpedPair pair = makePair(kImage, rotationZoom(kImage, 25.0, 0.9));
  SiftMatcher matcher(cameraFor(kImage));
  matcher.setReference(pair.reference);
  SiftMatcher other(cameraFor(kImage));
  other.setReference(pair.reference);
  Correspondences first;
  Correspondences second;
  Correspondences third;
  matcher.match(pair.current, first);
  EXPECT_FALSE(matcher.lastStats().tracked);
  other.match(pair.current, second);
  expectIdentical(first, second);
  matcher.resetTracking();
  matcher.match(pair.current, third);
  EXPECT_FALSE(matcher.lastStats().tracked);
  EXPECT_EQ(matcher.lastStats().fallback, FallbackReason::NoPrediction);
  expectIdentical(first, third);
}

} // namespace
