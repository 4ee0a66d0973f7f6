// The building blocks of siftvs::perception one at a time: options, image input, keypoint rescaling,
// ratio/mutual matching, geometric verification (also through SiftMatcher) and the SIFT extractor.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <siftvs/Exception.h>
#include <siftvs/perception/Options.h>
#include <siftvs/perception/SiftMatcher.h>

#include "GeometricVerifier.h"
#include "ImageInput.h"
#include "KeyPointRescaling.h"
#include "RatioMatcher.h"
#include "SiftExtractor.h"

#include "SyntheticImages.h"
#include "UnrefinedMatching.h"

namespace
{

using siftvs::Exception;
using namespace siftvs::perception;

constexpr float kTolPx = 1e-4f; // float keypoint fields
constexpr float kTolDeg = 1e-3f;

// --- options -----------------------------------------------------------------------------------------

// defaults are valid and the model sample sizes are what OpenCV needs
TEST(PerceptionOptions, DefaultsAreValid)
{
  EXPECT_NO_THROW(validate(SiftOptions()));
  EXPECT_NO_THROW(validate(MatchOptions()));
  EXPECT_EQ(minimumModelMatches(Geometry::None), 0);
  EXPECT_EQ(minimumModelMatches(Geometry::Homography), 4);
  EXPECT_EQ(minimumModelMatches(Geometry::Fundamental), 15); // FM_RANSAC falls back to LMedS below 15
  EXPECT_EQ(toString(Geometry::Homography), "homography");
}

// --- image input -------------------------------------------------------------------------------------

// the ViSP view aliases the bitmap (no copy)
TEST(PerceptionImageInput, GrayViewAliasesVispBitmap)
{
  vpImage<unsigned char> I(4, 6, 17);
  const cv::Mat view = grayView(I);
  EXPECT_EQ(view.rows, 4);
  EXPECT_EQ(view.cols, 6);
  EXPECT_EQ(view.type(), CV_8UC1);
  EXPECT_EQ(view.data, I.bitmap);
  EXPECT_THROW(grayView(vpImage<unsigned char>()), Exception);
}

// gray passes through, BGR and BGRA convert into the buffer, anything else is refused
TEST(PerceptionImageInput, ToGray8HandlesSupportedTypes)
{
  cv::Mat buffer;
  const cv::Mat gray(3, 5, CV_8UC1, cv::Scalar(40));
  EXPECT_EQ(toGray8(gray, buffer).data, gray.data);

  const cv::Mat bgr(3, 5, CV_8UC3, cv::Scalar(255, 0, 0)); // pure blue
  const cv::Mat g = toGray8(bgr, buffer);
  EXPECT_EQ(g.type(), CV_8UC1);
  EXPECT_EQ(g.data, buffer.data);
  EXPECT_EQ(g.at<unsigned char>(0, 0), 29); // 0.114 · 255, i.e. the first channel is read as blue

  const cv::Mat bgra(3, 5, CV_8UC4, cv::Scalar(0, 0, 255, 255)); // pure red
  EXPECT_EQ(toGray8(bgra, buffer).at<unsigned char>(1, 1), 76);

  EXPECT_THROW(toGray8(cv::Mat(), buffer), Exception);
  EXPECT_THROW(toGray8(cv::Mat(3, 5, CV_32FC1), buffer), Exception);
}

// --- keypoint rescaling ------------------------------------------------------------------------------

// half resolution: u = (u_d + 0.5)/0.5 − 0.5, size doubles, angle kept
TEST(PerceptionKeyPointRescaling, HalfResolutionUsesPixelCentreConvention)
{
  const cv::KeyPoint small(cv::Point2f(10.0f, 20.0f), 4.0f, 33.0f, 0.5f, 2, 9);
  const cv::KeyPoint full = toFullResolution(small, 0.5, 0.5, 0.0);
  EXPECT_NEAR(full.pt.x, 20.5f, kTolPx);
  EXPECT_NEAR(full.pt.y, 40.5f, kTolPx);
  EXPECT_NEAR(full.size, 8.0f, kTolPx);
  EXPECT_NEAR(full.angle, 33.0f, kTolDeg);
  EXPECT_EQ(full.response, 0.5f);
  EXPECT_EQ(full.octave, 2);
  EXPECT_EQ(full.class_id, 9);
}

// the detector offset is removed in detection pixels, before the scale change
TEST(PerceptionKeyPointRescaling, OffsetIsRemovedInDetectionPixels)
{
  const cv::KeyPoint kp(cv::Point2f(10.25f, 20.25f), 4.0f, 10.0f);
  const cv::KeyPoint same = toFullResolution(kp, 1.0, 1.0, 0.25);
  EXPECT_NEAR(same.pt.x, 10.0f, kTolPx);
  EXPECT_NEAR(same.pt.y, 20.0f, kTolPx);
  EXPECT_NEAR(same.size, 4.0f, kTolPx);
  const cv::KeyPoint half = toFullResolution(kp, 0.5, 0.5, 0.25);
  EXPECT_NEAR(half.pt.x, 20.5f, kTolPx);
}

// a point sampled by cv::resize lands where the formula says: resize a one-pixel dot and find it again
TEST(PerceptionKeyPointRescaling, MatchesCvResizeGeometry)
{
  cv::Mat full(64, 64, CV_32FC1, cv::Scalar(0));
  // the 2×2 block of full pixels 20..21 × 30..31, centred at (20.5, 30.5), becomes pixel (10, 15) at half size
  full(cv::Rect(20, 30, 2, 2)).setTo(1.0f);
  cv::Mat half;
  cv::resize(full, half, cv::Size(32, 32), 0, 0, cv::INTER_AREA);
  cv::Point maxLoc;
  cv::minMaxLoc(half, nullptr, nullptr, nullptr, &maxLoc);
  const cv::KeyPoint mapped = toFullResolution(cv::KeyPoint(cv::Point2f(maxLoc), 1.0f), 0.5, 0.5, 0.0);
  EXPECT_EQ(maxLoc, cv::Point(10, 15));
  EXPECT_NEAR(mapped.pt.x, 20.5f, kTolPx);
  EXPECT_NEAR(mapped.pt.y, 30.5f, kTolPx);
}

// unequal axis factors (rounded sizes) bend directions; "no angle" (−1) is preserved
TEST(PerceptionKeyPointRescaling, AnisotropicFactorsBendAngles)
{
  const cv::KeyPoint kp(cv::Point2f(0, 0), 2.0f, 45.0f);
  const cv::KeyPoint out = toFullResolution(kp, 0.5, 0.25, 0.0);
  // direction (1, 1) becomes (2, 4)
  EXPECT_NEAR(out.angle, static_cast<float>(std::atan2(4.0, 2.0) * 180.0 / M_PI), kTolDeg);
  EXPECT_NEAR(out.size, static_cast<float>(2.0 / std::sqrt(0.125)), kTolPx);
  const cv::KeyPoint down(cv::Point2f(0, 0), 2.0f, 300.0f);
  EXPECT_GE(toFullResolution(down, 0.5, 0.25, 0.0).angle, 0.0f);
  const cv::KeyPoint none(cv::Point2f(0, 0), 2.0f, -1.0f);
  EXPECT_EQ(toFullResolution(none, 0.5, 0.25, 0.0).angle, -1.0f);
}

// the list version takes its factors from the image sizes
TEST(PerceptionKeyPointRescaling, ListVersionUsesImageSizes)
{
  std::vector<cv::KeyPoint> kps{cv::KeyPoint(cv::Point2f(0.0f, 0.0f), 3.0f, 0.0f)};
  toFullResolution(kps, cv::Size(160, 120), cv::Size(320, 240), 0.0);
  EXPECT_NEAR(kps[0].pt.x, 0.5f, kTolPx);
  EXPECT_NEAR(kps[0].size, 6.0f, kTolPx);
  EXPECT_THROW(toFullResolution(kps, cv::Size(0, 120), cv::Size(320, 240), 0.0), Exception);
}

// --- ratio / mutual matcher --------------------------------------------------------------------------

// random CV_32F descriptors, one per row
cv::Mat randomDescriptors(int rows, std::uint64_t seed)
{
  cv::Mat d(rows, 128, CV_32F);
  cv::RNG rng(seed);
  rng.fill(d, cv::RNG::UNIFORM, 0.0, 1.0);
  return d;
}

// a permuted, slightly noisy copy is matched back exactly, across several distance blocks
TEST(PerceptionRatioMatcher, RecoversPermutationAcrossBlocks)
{
  const int n = 600; // > 2 blocks of 256 rows
  const cv::Mat train = randomDescriptors(n, 1);
  cv::Mat query(n, 128, CV_32F);
  cv::Mat noise(1, 128, CV_32F);
  cv::RNG rng(2);
  std::vector<int> truth(static_cast<std::size_t>(n));
  for (int q = 0; q < n; ++q) {
    truth[static_cast<std::size_t>(q)] = (q * 7 + 3) % n; // a permutation since gcd(7, 600) = 1
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 0.01);
    query.row(q) = train.row(truth[static_cast<std::size_t>(q)]) + noise;
  }
  RatioMatcher matcher(0.8, true);
  std::vector<std::pair<int, int>> matches;
  const RatioMatchCounts counts = matcher.match(query, train, matches);
  EXPECT_EQ(counts.raw, static_cast<std::size_t>(n));
  EXPECT_EQ(counts.ratio, static_cast<std::size_t>(n));
  EXPECT_EQ(counts.mutual, static_cast<std::size_t>(n));
  ASSERT_EQ(matches.size(), static_cast<std::size_t>(n));
  for (const auto &[q, t] : matches) {
    EXPECT_EQ(t, truth[static_cast<std::size_t>(q)]);
  }
}

// two near-identical train rows make the nearest neighbour ambiguous: the ratio test drops it
TEST(PerceptionRatioMatcher, RatioTestRejectsAmbiguousMatches)
{
  cv::Mat train = randomDescriptors(3, 3);
  train.row(0).copyTo(train.row(1));
  train.at<float>(1, 0) += 0.01f;
  // 0.0045 from row 0 and 0.0055 from row 1: distance ratio 0.82 > 0.8
  cv::Mat query = train.row(0).clone();
  query.at<float>(0, 0) += 0.0045f;
  std::vector<std::pair<int, int>> matches;
  RatioMatcher matcher(0.8, false);
  const RatioMatchCounts counts = matcher.match(query, train, matches);
  EXPECT_EQ(counts.raw, 1u);
  EXPECT_EQ(counts.ratio, 0u);
  EXPECT_TRUE(matches.empty());
  // ratio 1 accepts everything that is not an exact tie
  RatioMatcher loose(1.0, false);
  loose.match(query, train, matches);
  EXPECT_EQ(matches.size(), 1u);
}

// two query rows near the same train row: only the nearer one is its mutual match
TEST(PerceptionRatioMatcher, MutualCheckKeepsOneToOne)
{
  const cv::Mat train = randomDescriptors(4, 4);
  cv::Mat query(2, 128, CV_32F);
  train.row(2).copyTo(query.row(0));
  train.row(2).copyTo(query.row(1));
  query.at<float>(0, 5) += 0.02f; // query 0 is nearer train 2
  query.at<float>(1, 5) += 0.05f;
  std::vector<std::pair<int, int>> matches;
  RatioMatcher noMutual(0.8, false);
  EXPECT_EQ(noMutual.match(query, train, matches).ratio, 2u);
  RatioMatcher mutual(0.8, true);
  const RatioMatchCounts counts = mutual.match(query, train, matches);
  EXPECT_EQ(counts.ratio, 2u);
  EXPECT_EQ(counts.mutual, 1u);
  ASSERT_EQ(matches.size(), 1u);
  EXPECT_EQ(matches[0], std::make_pair(0, 2));
}

// degenerate inputs: empty sets, a single train row (no second neighbour), bad types
TEST(PerceptionRatioMatcher, DegenerateInputs)
{
  RatioMatcher matcher(0.8, true);
  std::vector<std::pair<int, int>> matches{{1, 1}};
  EXPECT_EQ(matcher.match(cv::Mat(), randomDescriptors(3, 5), matches).raw, 0u);
  EXPECT_TRUE(matches.empty());
  EXPECT_EQ(matcher.match(randomDescriptors(3, 5), randomDescriptors(1, 6), matches).ratio, 0u);
  EXPECT_THROW(matcher.match(randomDescriptors(3, 5), cv::Mat(3, 64, CV_32F, cv::Scalar(0)), matches), Exception);
  EXPECT_THROW(matcher.match(randomDescriptors(3, 5), cv::Mat(3, 128, CV_8U, cv::Scalar(0)), matches), Exception);
  EXPECT_THROW(RatioMatcher(0.0, true), Exception);
}

// --- geometric verification --------------------------------------------------------------------------

// exact homography matches plus 10 % gross outliers, reference and current keypoints
struct OutlierSet
{
  cv::Matx33d H{1.1, 0.05, 12.0, -0.04, 0.95, -7.0, 1e-4, -2e-4, 1.0};
  std::vector<cv::KeyPoint> ref, cur;
  std::vector<std::pair<int, int>> matches;
};

// every tenth match displaced by 20–40 px
OutlierSet makeOutlierSet()
{
  OutlierSet s;
  cv::RNG rng(9);
  for (int k = 0; k < 100; ++k) {
    const cv::Point2d p(rng.uniform(0.0, 320.0), rng.uniform(0.0, 240.0));
    cv::Point2d q = siftvs::perception::test::apply(s.H, p);
    if (k % 10 == 0) {
      q += cv::Point2d(rng.uniform(20.0, 40.0), rng.uniform(-40.0, -20.0)); // outlier
    }
    s.ref.emplace_back(cv::Point2f(p), 3.0f);
    s.cur.emplace_back(cv::Point2f(q), 3.0f);
    s.matches.emplace_back(k, k);
  }
  return s;
}

// every estimator removes exactly the outliers and recovers H
TEST(PerceptionGeometricVerifier, HomographyRejectsOutliers)
{
  for (const Estimator e : {Estimator::Ransac, Estimator::UsacDefault, Estimator::UsacFast, Estimator::UsacAccurate}) {
    OutlierSet set = makeOutlierSet();
    MatchOptions mo;
    mo.estimator = e;
    GeometricVerifier verifier{mo};
    cv::Mat model;
    verifier.verify(set.cur, set.ref, set.matches, model);
    ASSERT_EQ(set.matches.size(), 90u) << toString(e);
    for (const auto &[c, r] : set.matches) {
      EXPECT_NE(c % 10, 0);
      EXPECT_EQ(c, r);
    }
    ASSERT_FALSE(model.empty());
    const cv::Matx33d Hest(model);
    EXPECT_LT(cv::norm(siftvs::perception::test::apply(Hest, {100, 100}) -
                       siftvs::perception::test::apply(set.H, {100, 100})),
              1e-2)
        << toString(e);
  }
}

// Two views of points on two planes (Z = 1 m and, for every third point, Z = 0.7 m) seen by a pinhole
// camera (f = 500 px, 320×240) from the reference and from a camera moved by baselineM along x and
// turned turnDeg about y; every tenth match is wrong, its current point moved by 20–40 px in a random
// direction; jitterPx > 0 adds Gaussian noise of that sigma to each coordinate of every current point.
OutlierSet makeTwoPlaneSet(double baselineM, double turnDeg = 2.0, double jitterPx = 0.0)
{
  OutlierSet s;
  cv::RNG rng(11);
  cv::RNG jitter(13); // its own generator: the points do not depend on jitterPx
  const double f = 500.0, cx = 160.0, cy = 120.0, a = turnDeg * M_PI / 180.0;
  for (int k = 0; k < 150; ++k) {
    const double Z = k % 3 == 0 ? 0.7 : 1.0;
    const double X = rng.uniform(-0.3, 0.3) * Z, Y = rng.uniform(-0.22, 0.22) * Z;
    // current frame: rotated by a about y, then shifted by -baseline along x
    const double Xc = std::cos(a) * X + std::sin(a) * Z - baselineM, Zc = -std::sin(a) * X + std::cos(a) * Z;
    const cv::Point2d p(cx + f * X / Z, cy + f * Y / Z);
    cv::Point2d q(cx + f * Xc / Zc, cy + f * Y / Zc);
    if (k % 10 == 5) {
      const double r = rng.uniform(20.0, 40.0), phi = rng.uniform(0.0, 2.0 * M_PI);
      q += cv::Point2d(r * std::cos(phi), r * std::sin(phi)); // wrong match
    }
    if (jitterPx > 0.0) {
      q += cv::Point2d(jitter.gaussian(jitterPx), jitter.gaussian(jitterPx));
    }
    s.ref.emplace_back(cv::Point2f(p), 3.0f);
    s.cur.emplace_back(cv::Point2f(q), 3.0f);
    s.matches.emplace_back(k, k);
  }
  return s;
}

// how many of the matches left are wrong ones, and how many of the 1/3 on the near plane survived
std::pair<int, int> wrongAndNearPlaneKept(const std::vector<std::pair<int, int>> &matches)
{
  int wrong = 0, nearPlane = 0;
  for (const auto &[c, r] : matches) {
    wrong += c % 10 == 5 ? 1 : 0;
    nearPlane += (c % 3 == 0 && c % 10 != 5) ? 1 : 0;
  }
  return {wrong, nearPlane};
}

// verifies \p set in place with the fundamental matrix (default options otherwise); true when the
// verifier kept the homography's inliers instead of F's
bool verifyWithFundamental(OutlierSet &set)
{
  MatchOptions mo;
  mo.geometry = Geometry::Fundamental;
  GeometricVerifier verifier{mo};
  cv::Mat model;
  verifier.verify(set.cur, set.ref, set.matches, model);
  EXPECT_FALSE(model.empty());
  return verifier.lastKeptHomography();
}

// Without a baseline F is not determined: OpenCV's F itself keeps the wrong matches that happen to lie on
// lines through the epipole it picks, and the verifier keeps the homography's inliers instead (none wrong)
TEST(PerceptionGeometricVerifier, FundamentalWithoutParallaxKeepsTheHomographysInliers)
{
  OutlierSet set = makeTwoPlaneSet(0.0);
  std::vector<cv::Point2f> ref, cur;
  for (std::size_t k = 0; k < set.ref.size(); ++k) {
    ref.push_back(set.ref[k].pt);
    cur.push_back(set.cur[k].pt);
  }
  std::vector<unsigned char> mask;
  ASSERT_FALSE(cv::findFundamentalMat(ref, cur, cv::USAC_FAST, 2.0, 0.995, 2000, mask).empty());
  int wrongPassingF = 0;
  for (std::size_t k = 0; k < mask.size(); ++k) {
    wrongPassingF += (mask[k] != 0 && k % 10 == 5) ? 1 : 0;
  }
  EXPECT_GT(wrongPassingF, 0) << "the degeneracy this guards against is gone";

  EXPECT_TRUE(verifyWithFundamental(set));
  EXPECT_EQ(set.matches.size(), 135u); // 150 less the 15 wrong ones
  EXPECT_EQ(wrongAndNearPlaneKept(set.matches).first, 0);
}

// With 10 cm of baseline the near plane is ~20 px of parallax away from the far plane's homography: F's
// inliers outnumber H's, so F's are kept, the near plane's points among them
TEST(PerceptionGeometricVerifier, FundamentalWithParallaxKeepsPointsOffThePlane)
{
  OutlierSet set = makeTwoPlaneSet(0.1);
  EXPECT_FALSE(verifyWithFundamental(set));
  const auto [wrong, nearPlane] = wrongAndNearPlaneKept(set.matches);
  EXPECT_EQ(nearPlane, 45); // every correct match on the near plane (50 points, 5 of them wrong)
  EXPECT_LE(wrong, 3) << "wrong matches along an epipolar line may pass; most must not";
  EXPECT_GE(set.matches.size(), 135u);

  // a homography alone keeps one plane only
  OutlierSet planar = makeTwoPlaneSet(0.1);
  cv::Mat model;
  GeometricVerifier{MatchOptions()}.verify(planar.cur, planar.ref, planar.matches, model);
  EXPECT_LT(wrongAndNearPlaneKept(planar.matches).second, 10);
}

constexpr Estimator kEstimators[] = {Estimator::Ransac, Estimator::UsacDefault, Estimator::UsacFast,
                                     Estimator::UsacAccurate};

// Two depth layers seen from the reference pose itself (no baseline, no turn), the current points jittered
// by σ = 0 or 0.3 px: H and F, with every estimator, reject exactly the 15 wrong matches and keep the 135
// correct ones (F keeps the homography's inliers)
TEST(PerceptionGeometricVerifier, NoParallaxKeepsEveryCorrectMatch)
{
  for (const double jitterPx : {0.0, 0.3}) {
    for (const Geometry g : {Geometry::Homography, Geometry::Fundamental}) {
      for (const Estimator e : kEstimators) {
        OutlierSet set = makeTwoPlaneSet(0.0, 0.0, jitterPx);
        MatchOptions mo;
        mo.geometry = g;
        mo.estimator = e;
        GeometricVerifier verifier{mo};
        cv::Mat model;
        verifier.verify(set.cur, set.ref, set.matches, model);
        const std::string what = toString(g) + "/" + toString(e) + " jitter " + std::to_string(jitterPx);
        EXPECT_FALSE(model.empty()) << what;
        EXPECT_EQ(set.matches.size(), 135u) << what;
        EXPECT_EQ(wrongAndNearPlaneKept(set.matches).first, 0) << what;
        EXPECT_EQ(verifier.lastKeptHomography(), g == Geometry::Fundamental) << what;
      }
    }
  }
}

// SIFT keypoints of a texture matched to themselves (seed 1 is one of the sets where USAC finds no F at
// all, since every skew-symmetric F fits): with every estimator F's verification keeps every match, through
// the homography, which is then also the model when OpenCV returned no F
TEST(PerceptionGeometricVerifier, FundamentalOnAnExactCopyKeepsEveryMatch)
{
  const cv::Mat image = siftvs::perception::test::makeTexture(cv::Size(320, 240), 1);
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  SiftExtractor().extract(image, kps, desc);
  ASSERT_GT(kps.size(), 300u);
  std::vector<cv::Point2f> pts;
  for (const auto &kp : kps) {
    pts.push_back(kp.pt);
  }
  for (const Estimator e : kEstimators) {
    MatchOptions mo;
    mo.geometry = Geometry::Fundamental;
    mo.estimator = e;
    std::vector<unsigned char> mask;
    const int flag = e == Estimator::Ransac        ? static_cast<int>(cv::FM_RANSAC)
                     : e == Estimator::UsacDefault ? static_cast<int>(cv::USAC_DEFAULT)
                     : e == Estimator::UsacFast    ? static_cast<int>(cv::USAC_FAST)
                                                   : static_cast<int>(cv::USAC_ACCURATE);
    const bool noF =
        cv::findFundamentalMat(pts, pts, flag, mo.ransacThresholdPx, mo.ransacConfidence, mo.ransacMaxIterations, mask)
            .empty();
    if (e != Estimator::Ransac) {
      EXPECT_TRUE(noF) << toString(e) << ": the degeneracy this guards against is gone";
    }

    std::vector<std::pair<int, int>> matches;
    for (int k = 0; k < static_cast<int>(kps.size()); ++k) {
      matches.emplace_back(k, k);
    }
    GeometricVerifier verifier{mo};
    cv::Mat model;
    verifier.verify(kps, kps, matches, model);
    EXPECT_EQ(matches.size(), kps.size()) << toString(e);
    EXPECT_TRUE(verifier.lastKeptHomography()) << toString(e);
    EXPECT_EQ(verifier.lastModelIsHomography(), noF) << toString(e);
    ASSERT_FALSE(model.empty()) << toString(e);
    if (noF) {
      const cv::Point2d p = siftvs::perception::test::apply(cv::Matx33d(model), {100, 100});
      EXPECT_LT(cv::norm(p - cv::Point2d(100, 100)), 1e-3) << toString(e);
    }
  }
}

// the matches of \p matcher's last image whose two keypoints are within \p maxPx of each other
std::vector<std::pair<int, int>> matchesWithinPx(const SiftMatcher &matcher, double maxPx)
{
  std::vector<std::pair<int, int>> out;
  for (const auto &[c, r] : matcher.lastMatches()) {
    const cv::Point2f d = matcher.currentKeypoints()[static_cast<std::size_t>(c)].pt -
                          matcher.referenceKeypoints()[static_cast<std::size_t>(r)].pt;
    if (std::hypot(d.x, d.y) <= maxPx) {
      out.push_back({c, r});
    }
  }
  return out;
}

// The reference image itself as the current image (the report of issue 21: F threw "only 0 geometrically
// consistent matches"): every geometry and estimator returns every ratio/mutual match, each pairing a
// keypoint with itself. Seeds 1 and 3 are sets where USAC finds no F.
TEST(PerceptionGeometricVerifier, ExactCopyThroughSiftMatcherLosesNoMatch)
{
  const cv::Size size(320, 240);
  for (const std::uint64_t seed : {1u, 3u}) {
    const cv::Mat image = siftvs::perception::test::makeTexture(size, seed);
    SiftMatcher first(siftvs::perception::test::cameraFor(size));
    first.setReference(image);
    for (const Geometry g : {Geometry::None, Geometry::Homography, Geometry::Fundamental}) {
      for (const Estimator e : kEstimators) {
        MatchOptions mo = siftvs::perception::test::unrefinedMatching();
        mo.geometry = g;
        mo.estimator = e;
        SiftMatcher matcher(first.reference(), mo);
        const std::string what = "seed " + std::to_string(seed) + " " + toString(g) + "/" + toString(e);
        siftvs::Correspondences c;
        ASSERT_NO_THROW(c = matcher.match(image)) << what;
        EXPECT_GT(matcher.lastStats().mutualMatches, 300u) << what;
        EXPECT_EQ(c.size(), matcher.lastStats().mutualMatches) << what;
        EXPECT_EQ(matchesWithinPx(matcher, 0.0).size(), c.size()) << what << ": a keypoint not paired with itself";
      }
    }
  }
}

// The reference plus Gaussian noise of σ = 2 grey levels: no motion, so the correct matches are those within
// the threshold (2 px) of the identity. H and F keep exactly them with every estimator (seeds 3 and 4: classic
// RANSAC's own mask dropped 11 and 10 of them); None keeps every ratio/mutual match.
TEST(PerceptionGeometricVerifier, NoisyCopyThroughSiftMatcherKeepsEveryCorrectMatch)
{
  const cv::Size size(320, 240);
  for (const std::uint64_t seed : {3u, 4u}) {
    const cv::Mat image = siftvs::perception::test::makeTexture(size, seed);
    cv::Mat noise(size, CV_32F), noisy;
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 2.0);
    image.convertTo(noisy, CV_32F);
    noisy += noise;
    noisy.convertTo(noisy, CV_8U);

    MatchOptions none = siftvs::perception::test::unrefinedMatching();
    none.geometry = Geometry::None;
    SiftMatcher unverified(siftvs::perception::test::cameraFor(size), SiftOptions(), none);
    unverified.setReference(image);
    const std::size_t all = unverified.match(noisy).size();
    EXPECT_EQ(all, unverified.lastStats().mutualMatches) << "seed " << seed;
    const std::vector<std::pair<int, int>> correct = matchesWithinPx(unverified, none.ransacThresholdPx);
    ASSERT_GT(correct.size(), 250u);
    EXPECT_GT(correct.size(), all * 99 / 100) << "seed " << seed;
    for (const Geometry g : {Geometry::Homography, Geometry::Fundamental}) {
      for (const Estimator e : kEstimators) {
        MatchOptions mo = siftvs::perception::test::unrefinedMatching();
        mo.geometry = g;
        mo.estimator = e;
        SiftMatcher matcher(unverified.reference(), mo);
        const std::string what = "seed " + std::to_string(seed) + " " + toString(g) + "/" + toString(e);
        ASSERT_NO_THROW(matcher.match(noisy)) << what;
        EXPECT_EQ(matcher.lastMatches(), correct) << what;
      }
    }
  }
}

// USAC seeds its own generator: the result does not depend on OpenCV's or the C library's global RNG state
TEST(PerceptionGeometricVerifier, UsacIsDeterministic)
{
  OutlierSet a = makeOutlierSet();
  // noisier inliers, so that different samples would give visibly different models
  cv::RNG noise(3);
  for (auto &kp : a.cur) {
    kp.pt += cv::Point2f(static_cast<float>(noise.gaussian(0.5)), static_cast<float>(noise.gaussian(0.5)));
  }
  OutlierSet b = a;
  GeometricVerifier verifier{MatchOptions()};
  cv::Mat modelA, modelB;
  verifier.verify(a.cur, a.ref, a.matches, modelA);
  cv::theRNG().state = 12345;
  std::srand(777);
  verifier.verify(b.cur, b.ref, b.matches, modelB);
  EXPECT_EQ(a.matches, b.matches);
  ASSERT_FALSE(modelA.empty());
  EXPECT_EQ(cv::norm(modelA, modelB, cv::NORM_INF), 0.0);
}

// below the model's sample size nothing can be verified; None passes everything through
TEST(PerceptionGeometricVerifier, TooFewAndNone)
{
  std::vector<cv::KeyPoint> kps(3, cv::KeyPoint(cv::Point2f(1, 1), 3.0f));
  std::vector<std::pair<int, int>> matches{{0, 0}, {1, 1}, {2, 2}};
  cv::Mat model = cv::Mat::eye(3, 3, CV_64F);
  GeometricVerifier{MatchOptions()}.verify(kps, kps, matches, model);
  EXPECT_TRUE(matches.empty());
  EXPECT_TRUE(model.empty());

  MatchOptions none = siftvs::perception::test::unrefinedMatching();
  none.geometry = Geometry::None;
  matches = {{0, 0}, {1, 1}, {2, 2}};
  GeometricVerifier{none}.verify(kps, kps, matches, model);
  EXPECT_EQ(matches.size(), 3u);
  EXPECT_TRUE(model.empty());
}

// --- extractor ---------------------------------------------------------------------------------------

// descriptors are 128-float rows, one per keypoint; every keypoint has an orientation and lies in the image
TEST(PerceptionSiftExtractor, KeypointsAndDescriptorsAgree)
{
  const cv::Mat image = siftvs::perception::test::makeTexture(cv::Size(320, 240), 7);
  for (const double downscale : {1.0, 0.5}) {
    SiftOptions o;
    o.downscale = downscale;
    SiftExtractor extractor(o);
    std::vector<cv::KeyPoint> kps;
    cv::Mat desc;
    extractor.extract(image, kps, desc);
    ASSERT_GT(kps.size(), 100u);
    EXPECT_EQ(desc.rows, static_cast<int>(kps.size()));
    EXPECT_EQ(desc.cols, 128);
    EXPECT_EQ(desc.type(), CV_32F);
    for (const auto &kp : kps) {
      EXPECT_GE(kp.angle, 0.0f);
      EXPECT_LT(kp.angle, 360.0f);
      EXPECT_GT(kp.size, 0.0f);
      EXPECT_GT(kp.pt.x, -1.0f);
      EXPECT_LT(kp.pt.x, 320.0f);
    }
  }
  SiftExtractor extractor;
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  EXPECT_THROW(extractor.extract(cv::Mat(10, 10, CV_8UC3), kps, desc), Exception);
}

} // namespace
