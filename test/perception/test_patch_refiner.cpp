// PatchRefiner: photometric alignment of reference patches into warped, re-lit and noisy current images; its
// guesses and conventions, its rejections and options, and the refinement inside SiftMatcher.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include <siftvs/Exception.h>
#include <siftvs/perception/SiftMatcher.h>

#include "KeyPointConversion.h"
#include "PatchRefiner.h"
#include "Reference.h"
#include "SiftMatcherInternals.h"

#include "SyntheticImages.h"
#include "UnrefinedMatching.h"

namespace
{

using siftvs::Correspondences;
using siftvs::Exception;
using siftvs::SiftPoint;
using namespace siftvs::perception;
using namespace siftvs::perception::test;

// --- tolerances ------------------------------------------------------------------------------------
const cv::Size kImage(320, 240);
const cv::Size kLargeImage(640, 480);
constexpr double kDeg = M_PI / 180.0;
// noise-free affine warps, accepted patches against the true image of x_r and the true local map: 90 % within these,
// medians within a quarter of them. The rest (measured: worst 0.17 px, 2.1 %, 1.5°) are patches whose affine part is
// weakly determined (blob-like: the rotation; texture off the centre: the position through A), where the residual
// resampling differences between the two images (Lanczos-4 warp, bicubic sampling: median 0.017 px on a pure
// sub-pixel translation) move A
constexpr double kMaxPositionErrorPx = 0.05;
constexpr double kMaxScaleError = 0.005;  // relative, sqrt(det A) against the warp's
constexpr double kMaxAngleErrorDeg = 0.3; // rotation of A against the warp's
constexpr double kFractionWithin = 0.9;
constexpr double kWorstPositionErrorPx = 0.25; // every accepted patch
constexpr double kWorstScaleError = 0.03;
constexpr double kWorstAngleErrorDeg = 2.0;
constexpr double kMaxGainError = 0.01;      // median, relative
constexpr double kMaxBiasError = 1.0;       // median, grey levels
constexpr double kMinRefinedFraction = 0.8; // of the SIFT keypoints (some are flat, or blobs without structure)
constexpr double kGuessOffsetPx = 1.5;      // initial guess errors: position, relative scale, rotation
constexpr double kGuessScale = 1.05;
constexpr double kGuessAngleDeg = 5.0;
// static Gaussian noise on the current image
constexpr double kNoiseSigma = 12.0;          // grey levels
constexpr double kNoiseMaxSigmaPx = 0.06;     // RefineOptions::maxPositionSigmaPx of the test: each error < 5σ
constexpr double kMaxNoiseMeanErrorPx = 0.02; // |mean error vector| over the patches (no bias)
constexpr double kMaxNoiseErrorPx = 0.3;      // every accepted patch
constexpr std::size_t kMinNoisePatches = 200;
constexpr double kExactTolPx = 1e-6; // exact copy: c == x_r, A == I
// SIFT keypoint angles against a cv::warpAffine rotation (median over matched keypoints)
constexpr double kMaxKeypointGuessAngleErrDeg = 2.0;
constexpr double kMaxMatcherMedianPx = 0.05; // refined correspondences through SiftMatcher
// relit noisy pair through SiftMatcher: refined median error against SIFT's, |mean of (current − H·desired)|
constexpr double kMaxRefinedMedianRatio = 0.3;
constexpr double kMaxRefinedMeanOffsetPx = 0.03;
constexpr std::size_t kMinRefinedNoisy = 25;
constexpr double kMaxMeanIterations = 5.0; // Gauss–Newton iterations per patch from 0.2 px guesses; measured 3.38

// makeTexture() blurred once more (σ = 1 px), so that its resampled copies are nearly free of resampling error
cv::Mat smoothTexture(const cv::Size &size, std::uint64_t seed)
{
  cv::Mat t = makeTexture(size, seed);
  cv::GaussianBlur(t, t, cv::Size(0, 0), 1.0);
  return t;
}

// the smooth texture in [50, 150] grey levels, so that a gain of 1.4 and a bias of ±30 do not saturate
cv::Mat compressedTexture(const cv::Size &size, std::uint64_t seed)
{
  cv::Mat out;
  smoothTexture(size, seed).convertTo(out, CV_8U, 100.0 / 255.0, 50.0);
  return out;
}

// the f-quantile (0 ≤ f ≤ 1) of a copy of \p values (nearest rank)
double quantile(std::vector<double> values, double f)
{
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(f * static_cast<double>(values.size() - 1))];
}

// M's image of a pixel
cv::Point2d applyAffine(const cv::Matx23d &M, const cv::Point2d &p)
{
  return {M(0, 0) * p.x + M(0, 1) * p.y + M(0, 2), M(1, 0) * p.x + M(1, 1) * p.y + M(1, 2)};
}

// linear part of M
cv::Matx22d linearPart(const cv::Matx23d &M) { return cv::Matx22d(M(0, 0), M(0, 1), M(1, 0), M(1, 1)); }

// inverse of M's linear part
cv::Matx22d linearPartInv(const cv::Matx23d &M) { return linearPart(M).inv(); }

// Lanczos-4 weight of a tap at distance x (8 taps)
double lanczos4(double x)
{
  if (std::abs(x) < 1e-12) {
    return 1.0;
  }
  if (std::abs(x) >= 4.0) {
    return 0.0;
  }
  const double px = M_PI * x;
  return 4.0 * std::sin(px) * std::sin(px / 4.0) / (px * px);
}

// dst(q) = src(M⁻¹ q) by Lanczos-4 at the exact coordinates (cv::warpAffine rounds them to 1/32 px, which would
// move the truth by up to 0.02 px), normalised weights, reflected borders; CV_32F
cv::Mat warpExact(const cv::Mat &src8, const cv::Matx23d &M, cv::Size dstSize = cv::Size())
{
  cv::Mat src;
  src8.convertTo(src, CV_32F);
  cv::Mat padded;
  const int pad = 8;
  cv::copyMakeBorder(src, padded, pad, pad, pad, pad, cv::BORDER_REFLECT);
  const cv::Matx22d Li = linearPartInv(M);
  cv::Mat dst(dstSize.area() > 0 ? dstSize : src.size(), CV_32F);
  for (int v = 0; v < dst.rows; ++v) {
    for (int u = 0; u < dst.cols; ++u) {
      const cv::Vec2d p = Li * cv::Vec2d(u - M(0, 2), v - M(1, 2));
      const double x = std::clamp(p[0], -4.0, src.cols + 3.0);
      const double y = std::clamp(p[1], -4.0, src.rows + 3.0);
      const int x0 = static_cast<int>(std::floor(x));
      const int y0 = static_cast<int>(std::floor(y));
      double wx[8];
      double wy[8];
      double sx = 0.0;
      double sy = 0.0;
      for (int k = 0; k < 8; ++k) {
        wx[k] = lanczos4(x - (x0 - 3 + k));
        wy[k] = lanczos4(y - (y0 - 3 + k));
        sx += wx[k];
        sy += wy[k];
      }
      double value = 0.0;
      for (int j = 0; j < 8; ++j) {
        const float *row = padded.ptr<float>(y0 - 3 + j + pad) + (x0 - 3 + pad);
        double acc = 0.0;
        for (int k = 0; k < 8; ++k) {
          acc += wx[k] * row[k];
        }
        value += wy[j] * acc;
      }
      dst.at<float>(v, u) = static_cast<float>(value / (sx * sy));
    }
  }
  return dst;
}

// current = gain · (reference warped by M) + bias (+ static noise of σ grey levels), rounded to 8 bits; the warp is
// Lanczos-4 at exact coordinates (a bilinear warp blurs by a kernel that depends on each pixel's phase, which no
// camera does, and the refiner's affine map would absorb that blur as a scale change)
cv::Mat warpRelit(const cv::Mat &reference, const cv::Matx23d &M, double gain, double bias, double noiseSigma,
                  std::uint64_t seed)
{
  cv::Mat warped = warpExact(reference, M) * gain + bias;
  if (noiseSigma > 0.0) {
    cv::Mat noise(warped.size(), CV_32F);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, noiseSigma);
    warped += noise;
  }
  cv::Mat out;
  warped.convertTo(out, CV_8U);
  return out;
}


// R(θ) = [[cos, −sin], [sin, cos]] acting on (du, dv)
cv::Matx22d rotation(double theta)
{
  return cv::Matx22d(std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta));
}

// rotation of the similarity closest to A (the angle refinedSiftPoint adds)
double rotationOf(const cv::Matx22d &A) { return std::atan2(A(1, 0) - A(0, 1), A(0, 0) + A(1, 1)); }

// sqrt(det A)
double scaleOf(const cv::Matx22d &A) { return std::sqrt(A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0)); }

// affine map about the image centre: rotation (counter-clockwise on screen for > 0), zoom, shear, then a shift
cv::Matx23d affineAbout(const cv::Size &size, double degrees, double zoom, double shear, const cv::Point2d &shift)
{
  const cv::Point2d centre(0.5 * (size.width - 1), 0.5 * (size.height - 1));
  const cv::Matx22d L = rotation(-degrees * kDeg) * cv::Matx22d(1.0, shear, 0.0, 1.0) * zoom; // v down: CCW is −θ
  const cv::Vec2d t = cv::Vec2d(centre.x, centre.y) - L * cv::Vec2d(centre.x, centre.y) + cv::Vec2d(shift.x, shift.y);
  return cv::Matx23d(L(0, 0), L(0, 1), t[0], L(1, 0), L(1, 1), t[1]);
}

// every SIFT keypoint of an image (OpenCV, full resolution)
std::vector<cv::KeyPoint> siftKeypoints(const cv::Mat &image)
{
  std::vector<cv::KeyPoint> kps;
  cv::SIFT::create()->detect(image, kps);
  return kps;
}

// reference keypoint positions whose true current position is also \p margin px inside the image
std::vector<cv::Point2d> pointsInside(const std::vector<cv::KeyPoint> &kps, const cv::Matx23d &M, const cv::Size &size,
                                      double margin)
{
  const auto in = [&](const cv::Point2d &p) {
    return p.x > margin && p.y > margin && p.x < size.width - margin && p.y < size.height - margin;
  };
  std::vector<cv::Point2d> out;
  for (const cv::KeyPoint &kp : kps) {
    const cv::Point2d xr(kp.pt.x, kp.pt.y);
    if (in(xr) && in(applyAffine(M, xr))) {
      out.push_back(xr);
    }
  }
  return out;
}

// as makePair() (the reference an exact crop of a texture twice the size, current ~ H · reference), but the current
// image resampled by warpExact() instead of a bilinear warp; \p H must be affine
WarpedPair makeExactPair(const cv::Size &size, const cv::Matx33d &H, std::uint64_t seed)
{
  const cv::Mat texture = makeTexture(cv::Size(2 * size.width, 2 * size.height), seed);
  const int ox = size.width / 2;
  const int oy = size.height / 2;
  WarpedPair pair;
  pair.reference = texture(cv::Rect(ox, oy, size.width, size.height)).clone();
  const cv::Matx33d T = H * cv::Matx33d(1, 0, -ox, 0, 1, -oy, 0, 0, 1);
  const cv::Mat cur = warpExact(texture, cv::Matx23d(T(0, 0), T(0, 1), T(0, 2), T(1, 0), T(1, 1), T(1, 2)), size);
  cur.convertTo(pair.current, CV_8U);
  pair.H = H;
  return pair;
}

// a guess off the truth by offsetPx in a random direction, the scale by ×/÷ scale, the rotation by ±degrees
PatchGuess offGuess(const cv::Matx23d &M, const cv::Point2d &xr, double offsetPx, double scale, double degrees,
                    cv::RNG &rng)
{
  const double phi = rng.uniform(0.0, 2.0 * M_PI);
  PatchGuess g;
  g.c = applyAffine(M, xr) + offsetPx * cv::Point2d(std::cos(phi), std::sin(phi));
  const double s = rng.uniform(0, 2) != 0 ? scale : 1.0 / scale;
  const double a = (rng.uniform(0, 2) != 0 ? degrees : -degrees) * kDeg;
  g.A = rotation(a) * linearPart(M) * s;
  return g;
}

// --- gradients, guesses, conversion ----------------------------------------------------------------

// the reference planes hold T and its five-tap derivative (−1, 8, 0, −8, 1)/12 per axis (v down), 0 on the border
TEST(PatchRefiner, ReferenceGradientIsTheFiveTapDerivative)
{
  cv::Mat impulse(20, 20, CV_8UC1, cv::Scalar(0));
  impulse.at<unsigned char>(10, 10) = 120;
  PatchRefiner refiner;
  refiner.setReference(impulse);
  const cv::Mat &P = refiner.referencePlanes();
  ASSERT_EQ(P.type(), CV_32FC3);
  const auto at = [&](int v, int u) { return P.at<cv::Vec3f>(v, u); };
  EXPECT_FLOAT_EQ(at(10, 10)[0], 120.0f);
  EXPECT_FLOAT_EQ(at(10, 9)[1], 80.0f); // ∂/∂u just left of the impulse: +8·120/12
  EXPECT_FLOAT_EQ(at(10, 11)[1], -80.0f);
  EXPECT_FLOAT_EQ(at(10, 8)[1], -10.0f); // two left: −120/12
  EXPECT_FLOAT_EQ(at(10, 12)[1], 10.0f);
  EXPECT_FLOAT_EQ(at(9, 10)[2], 80.0f); // ∂/∂v just above (v down)
  EXPECT_FLOAT_EQ(at(11, 10)[2], -80.0f);
  EXPECT_FLOAT_EQ(at(9, 9)[1], 0.0f); // no smoothing across the derivative's axis (not Scharr/Sobel)
  EXPECT_FLOAT_EQ(at(9, 9)[2], 0.0f);
  // a ramp 3u + 2v: exact slopes inside, 0 on the two-pixel border
  cv::Mat ramp(20, 30, CV_32FC1);
  for (int v = 0; v < ramp.rows; ++v) {
    for (int u = 0; u < ramp.cols; ++u) {
      ramp.at<float>(v, u) = static_cast<float>(3 * u + 2 * v);
    }
  }
  refiner.setReference(ramp);
  EXPECT_FLOAT_EQ(refiner.referencePlanes().at<cv::Vec3f>(7, 13)[1], 3.0f);
  EXPECT_FLOAT_EQ(refiner.referencePlanes().at<cv::Vec3f>(7, 13)[2], 2.0f);
  EXPECT_FLOAT_EQ(refiner.referencePlanes().at<cv::Vec3f>(1, 13)[2], 0.0f);
}

// the homography guess: c0 = H(x_r), A0 = its Jacobian (central finite differences of H)
TEST(PatchRefiner, GuessFromHomographyIsItsJacobian)
{
  const cv::Matx33d H(1.1, 0.2, 5.0, -0.15, 0.95, -3.0, 2e-4, -1e-4, 1.0);
  const cv::Point2d xr(120.3, 77.8);
  const PatchGuess g = guessFromHomography(H, xr);
  const cv::Point2d c = apply(H, xr);
  EXPECT_NEAR(g.c.x, c.x, 1e-9);
  EXPECT_NEAR(g.c.y, c.y, 1e-9);
  const double e = 1e-4;
  const cv::Point2d du = (apply(H, xr + cv::Point2d(e, 0)) - apply(H, xr - cv::Point2d(e, 0))) * (0.5 / e);
  const cv::Point2d dv = (apply(H, xr + cv::Point2d(0, e)) - apply(H, xr - cv::Point2d(0, e))) * (0.5 / e);
  EXPECT_NEAR(g.A(0, 0), du.x, 1e-7);
  EXPECT_NEAR(g.A(1, 0), du.y, 1e-7);
  EXPECT_NEAR(g.A(0, 1), dv.x, 1e-7);
  EXPECT_NEAR(g.A(1, 1), dv.y, 1e-7);
}

// the keypoint-pair guess on real SIFT keypoints of an image turned by cv::warpAffine: A0 = s R(angle_cur −
// angle_ref) is the warp's linear part; the other sign convention would be 2 × 30° off
TEST(PatchRefiner, GuessFromKeypointsFollowsOpenCvAngles)
{
  const cv::Mat ref = makeTexture(kImage, 3);
  const double phi = 30.0; // counter-clockwise on screen
  const cv::Point2f centre(0.5f * static_cast<float>(kImage.width - 1), 0.5f * static_cast<float>(kImage.height - 1));
  const cv::Mat Mm = cv::getRotationMatrix2D(centre, phi, 1.1);
  const cv::Matx23d M(Mm);
  cv::Mat cur;
  cv::warpAffine(ref, cur, Mm, kImage, cv::INTER_LANCZOS4, cv::BORDER_REFLECT);
  const std::vector<cv::KeyPoint> kr = siftKeypoints(ref);
  const std::vector<cv::KeyPoint> kc = siftKeypoints(cur);
  const cv::Matx22d L = linearPart(M);
  std::vector<double> angleErr, flippedErr, scaleRatio, dTheta;
  for (const cv::KeyPoint &r : kr) {
    const cv::Point2d c = applyAffine(M, cv::Point2d(r.pt.x, r.pt.y));
    for (const cv::KeyPoint &k : kc) {
      // the same keypoint: at the true position, similar size (SIFT may give one point several orientations)
      if (std::hypot(k.pt.x - c.x, k.pt.y - c.y) < 0.5 && std::abs(k.size / r.size / 1.1 - 1.0) < 0.1 &&
          std::abs(wrapPi((k.angle - r.angle) * kDeg + phi * kDeg)) < 20.0 * kDeg) {
        const PatchGuess g = guessFromKeypoints(r, k);
        EXPECT_NEAR(g.c.x, k.pt.x, 1e-6);
        angleErr.push_back(std::abs(wrapPi(rotationOf(g.A) - rotationOf(L))) / kDeg);
        flippedErr.push_back(std::abs(wrapPi(-rotationOf(g.A) - rotationOf(L))) / kDeg);
        scaleRatio.push_back(scaleOf(g.A));
        dTheta.push_back(wrapPi((k.angle - r.angle) * kDeg) / kDeg);
      }
    }
  }
  ASSERT_GE(angleErr.size(), 30U);
  std::cout << "keypoint guess: " << angleErr.size() << " pairs, median angle_cur − angle_ref " << median(dTheta)
            << " deg (warp: " << phi << " deg CCW), median |rotation error| " << median(angleErr)
            << " deg, median scale " << median(scaleRatio) << "\n";
  EXPECT_NEAR(median(dTheta), -phi, kMaxKeypointGuessAngleErrDeg); // CCW on screen lowers OpenCV's angle
  EXPECT_LT(median(angleErr), kMaxKeypointGuessAngleErrDeg);
  EXPECT_GT(median(flippedErr), 2.0 * phi - kMaxKeypointGuessAngleErrDeg);
  EXPECT_NEAR(median(scaleRatio), 1.1, 0.05);
}

// refinedSiftPoint: normalized position, scale · sqrt(det A), angle + rotation of A, wrapped; for an unrefined
// similarity it is toSiftPoint() of the keypoint the similarity predicts
TEST(PatchRefiner, RefinedSiftPointMatchesToSiftPoint)
{
  const vpCameraParameters cam(400.0, 400.0, 160.0, 120.0);
  const cv::KeyPoint reference(cv::Point2f(100.0f, 80.0f), 6.0f, 350.0f);
  const SiftPoint desired = toSiftPoint(reference, cam);
  RefinedPatch patch;
  patch.c = cv::Point2d(131.25, 58.5);
  const double s = 1.2;
  const double theta = 25.0; // degrees, pixel axes: the keypoint's OpenCV angle grows by 25°
  patch.A = rotation(theta * kDeg) * s;
  const SiftPoint p = refinedSiftPoint(patch, desired, cam);
  const SiftPoint expected =
      toSiftPoint(cv::KeyPoint(cv::Point2f(131.25f, 58.5f), 6.0f * static_cast<float>(s), 15.0f), cam);
  EXPECT_NEAR(p.x, expected.x, 1e-12);
  EXPECT_NEAR(p.y, expected.y, 1e-12);
  EXPECT_NEAR(p.scale, expected.scale, 1e-9);
  EXPECT_NEAR(wrapPi(p.angle - expected.angle), 0.0, 1e-6); // 350° + 25° wraps to 15°
  EXPECT_GT(p.angle, -M_PI);
  EXPECT_LE(p.angle, M_PI);
}

// with px != py: a rotation by theta in normalized axes is D R D^-1 in pixels (D = diag(px, py)); the point
// must turn by theta and scale by s, whichever way the pixel/normalized conversion of A is written
TEST(PatchRefiner, RefinedSiftPointConvertsAToNormalizedAxes)
{
  const vpCameraParameters cam(400.0, 440.0, 160.0, 120.0);
  const SiftPoint desired = toSiftPoint(cv::KeyPoint(cv::Point2f(100.0f, 80.0f), 6.0f, 40.0f), cam);
  const double s = 0.9, theta = 30.0 * kDeg;
  const cv::Matx22d D(cam.get_px(), 0.0, 0.0, cam.get_py());
  RefinedPatch patch;
  patch.c = cv::Point2d(120.0, 90.0);
  patch.A = D * rotation(theta) * D.inv() * s;
  const SiftPoint p = refinedSiftPoint(patch, desired, cam);
  EXPECT_NEAR(wrapPi(p.angle - desired.angle - theta), 0.0, 1e-12);
  EXPECT_NEAR(p.scale, desired.scale * s, 1e-12);
  EXPECT_NEAR(p.x, (120.0 - 160.0) / 400.0, 1e-12);
  EXPECT_NEAR(p.y, (90.0 - 120.0) / 440.0, 1e-12);
}

// --- the alignment ---------------------------------------------------------------------------------

// an exact copy from the exact guess: converged at the first step, c = x_r, A = I, gain 1, bias 0
TEST(PatchRefiner, ExactCopyConvergesAtFirstIteration)
{
  const cv::Mat ref = makeTexture(kImage, 5);
  PatchRefiner refiner;
  refiner.setReference(ref);
  refiner.setCurrent(ref);
  std::size_t n = 0;
  for (const cv::Point2d &xr : pointsInside(siftKeypoints(ref), cv::Matx23d(1, 0, 0, 0, 1, 0), kImage, 15.0)) {
    PatchGuess guess;
    guess.c = xr;
    RefinedPatch out;
    if (!refiner.refine(xr, guess, out)) {
      EXPECT_EQ(out.status, RefineStatus::FlatPatch) << xr; // nothing else may reject an exact copy
      continue;
    }
    ++n;
    EXPECT_EQ(out.iterations, 1) << xr;
    EXPECT_NEAR(out.c.x, xr.x, kExactTolPx) << xr;
    EXPECT_NEAR(out.c.y, xr.y, kExactTolPx) << xr;
    EXPECT_NEAR(out.A(0, 0), 1.0, kExactTolPx);
    EXPECT_NEAR(out.A(0, 1), 0.0, kExactTolPx);
    EXPECT_NEAR(out.A(1, 0), 0.0, kExactTolPx);
    EXPECT_NEAR(out.A(1, 1), 1.0, kExactTolPx);
    EXPECT_NEAR(out.gain, 1.0, kExactTolPx);
    EXPECT_NEAR(out.bias, 0.0, 1e-4);
    EXPECT_NEAR(out.zncc, 1.0, 1e-6);
  }
  EXPECT_GT(n, 50U);
}

// one warp of the accuracy test
struct WarpCase
{
  double degrees, zoom, shear, gain, bias;
};

// noise-free affine warps (rotations to ±30°, zooms 0.8–1.25, shear) with gain 0.6–1.4 and bias ±30 grey levels,
// from guesses off by 1.5 px, 5 % and 5°: every accepted patch on the truth, most patches accepted
TEST(PatchRefiner, RecoversAffineWarpGainAndBias)
{
  const std::vector<WarpCase> cases = {{30.0, 1.0, 0.0, 1.0, 0.0},    {-30.0, 1.25, 0.05, 1.4, -30.0},
                                       {15.0, 0.8, -0.05, 0.6, 30.0}, {-10.0, 1.1, 0.08, 0.8, 20.0},
                                       {25.0, 0.9, 0.03, 1.2, -15.0}, {0.0, 1.2, -0.08, 0.7, 10.0}};
  PatchRefiner refiner;
  cv::RNG rng(11);
  std::size_t total = 0;
  std::size_t accepted = 0;
  std::vector<double> ePos, eScale, eAngle, eGain, eBias;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const WarpCase &wc = cases[i];
    const cv::Mat ref = compressedTexture(kImage, 100 + i);
    const cv::Matx23d M = affineAbout(kImage, wc.degrees, wc.zoom, wc.shear, cv::Point2d(3.3, -2.7));
    refiner.setReference(ref);
    refiner.setCurrent(warpRelit(ref, M, wc.gain, wc.bias, 0.0, 0));
    const cv::Matx22d L = linearPart(M);
    for (const cv::Point2d &xr : pointsInside(siftKeypoints(ref), M, kImage, 20.0)) {
      RefinedPatch out;
      ++total;
      if (!refiner.refine(xr, offGuess(M, xr, kGuessOffsetPx, kGuessScale, kGuessAngleDeg, rng), out)) {
        continue;
      }
      ++accepted;
      ePos.push_back(cv::norm(out.c - applyAffine(M, xr)));
      eScale.push_back(std::abs(scaleOf(out.A) / scaleOf(L) - 1.0));
      eAngle.push_back(std::abs(wrapPi(rotationOf(out.A) - rotationOf(L))) / kDeg);
      EXPECT_LT(ePos.back(), kWorstPositionErrorPx) << "case " << i << " at " << xr;
      EXPECT_LT(eScale.back(), kWorstScaleError) << "case " << i << " at " << xr;
      EXPECT_LT(eAngle.back(), kWorstAngleErrorDeg) << "case " << i << " at " << xr;
      eGain.push_back(std::abs(out.gain / wc.gain - 1.0));
      eBias.push_back(std::abs(out.bias - wc.bias));
    }
  }
  std::cout << "affine: " << accepted << "/" << total << " refined; position median " << median(ePos) << ", 90 % "
            << quantile(ePos, 0.9) << ", max " << quantile(ePos, 1.0) << " px; scale " << median(eScale) << ", "
            << quantile(eScale, 0.9) << ", " << quantile(eScale, 1.0) << "; angle " << median(eAngle) << ", "
            << quantile(eAngle, 0.9) << ", " << quantile(eAngle, 1.0) << " deg\n";
  EXPECT_GT(total, 300U);
  EXPECT_GE(static_cast<double>(accepted), kMinRefinedFraction * static_cast<double>(total));
  EXPECT_LT(median(ePos), kMaxPositionErrorPx / 4.0);
  EXPECT_LT(median(eScale), kMaxScaleError / 4.0);
  EXPECT_LT(median(eAngle), kMaxAngleErrorDeg / 4.0);
  EXPECT_LT(quantile(ePos, kFractionWithin), kMaxPositionErrorPx);
  EXPECT_LT(quantile(eScale, kFractionWithin), kMaxScaleError);
  EXPECT_LT(quantile(eAngle, kFractionWithin), kMaxAngleErrorDeg);
  EXPECT_LT(median(eGain), kMaxGainError);
  EXPECT_LT(median(eBias), kMaxBiasError);
}

// zooms of ×2.5 and 1/2.5, within the 1:1 affine case's position tolerance (full-size current px): zoomed out, the
// reference's level 1 aligns more patches, more precisely, than the full-size reference; zoomed in, both images
// stay at full size (the current image's level 1 was measured 8× less precise: its blur is not in the reference)
TEST(PatchRefiner, ScaleLevelsAlignZoomsOf2Point5BothWays)
{
  for (const double zoom : {2.5, 1.0 / 2.5}) {
    SCOPED_TRACE("zoom " + std::to_string(zoom));
    const cv::Mat ref = smoothTexture(kLargeImage, 41); // full contrast: zooming in by 2.5 divides gradients by 2.5
    const cv::Matx23d M = affineAbout(kLargeImage, 20.0, zoom, 0.0, cv::Point2d(2.2, -1.4));
    std::vector<double> errors[2]; // with the levels (default), and without (scaleLevels 0)
    std::size_t accepted[2] = {0, 0};
    std::size_t total = 0;
    for (const int levels : {2, 0}) {
      RefineOptions options;
      options.scaleLevels = levels;
      PatchRefiner refiner(options);
      refiner.setReference(ref);
      refiner.setCurrent(warpRelit(ref, M, 1.0, 0.0, 0.0, 0));
      cv::RNG rng(5);
      total = 0;
      const int slot = levels == 0 ? 1 : 0;
      for (const cv::Point2d &xr : pointsInside(siftKeypoints(ref), M, kLargeImage, 40.0)) {
        ++total;
        RefinedPatch out;
        const PatchGuess guess = offGuess(M, xr, 0.5, 1.02, 2.0, rng);
        if (levels > 0) {
          EXPECT_EQ(refiner.levelsFor(guess.A), zoom > 1.0 ? std::make_pair(0, 0) : std::make_pair(1, 0));
        }
        if (!refiner.refine(xr, guess, out)) {
          continue;
        }
        ++accepted[slot];
        errors[slot].push_back(cv::norm(out.c - applyAffine(M, xr)));
        if (levels > 0) {
          EXPECT_EQ(out.currentLevel, 0);
          EXPECT_EQ(out.referenceLevel, zoom > 1.0 ? 0 : 1);
        }
      }
    }
    std::cout << "[measured] zoom " << zoom << ": " << total << " patches; with levels " << accepted[0]
              << " aligned, median " << median(errors[0]) << " px, 90 % " << quantile(errors[0], 0.9) << " px; without "
              << accepted[1] << " aligned, median " << median(errors[1]) << " px" << std::endl;
    EXPECT_GT(total, 20u);
    EXPECT_GE(static_cast<double>(accepted[0]), kMinRefinedFraction * static_cast<double>(total));
    EXPECT_LT(median(errors[0]), kMaxPositionErrorPx);
    if (zoom < 1.0) {
      EXPECT_GT(accepted[0], accepted[1]);
      EXPECT_LT(median(errors[0]), median(errors[1]));
    }
  }
}

// the coarse alignment two levels up: a guess 7 px off is beyond the fine alignment's basin (maxShiftPx 3), within
// the coarse one's (its shift bound 4× the fine one), and lands within a fraction of a pixel
TEST(PatchRefiner, CoarseLevelsWidenTheBasin)
{
  const cv::Mat ref = compressedTexture(kLargeImage, 43);
  const cv::Matx23d M = affineAbout(kLargeImage, 5.0, 1.05, 0.0, cv::Point2d(1.0, 0.5));
  PatchRefiner refiner(RefineOptions(), 2);
  refiner.setReference(ref);
  refiner.setCurrent(warpRelit(ref, M, 1.0, 0.0, 0.0, 0));
  cv::RNG rng(9);
  std::vector<cv::Point2d> xr;
  std::vector<PatchGuess> guesses;
  for (const cv::Point2d &p : pointsInside(siftKeypoints(ref), M, kLargeImage, 60.0)) {
    xr.push_back(p);
    guesses.push_back(offGuess(M, p, 7.0, 1.0, 0.0, rng));
  }
  ASSERT_GT(xr.size(), 20u);
  RefineOptions coarse;
  coarse.maxShiftPx = 12.0;
  coarse.convergencePx = 0.02;
  coarse.maxPositionSigmaPx = 0.8;
  coarse.maxIterations = 20;
  coarse.minGradient = 0.5; // per full-size px: the fine gate per level-2 px, where the fine texture has averaged out
  std::vector<RefinedPatch> fine, wide;
  refiner.refineAll(xr, guesses, fine);
  refiner.refineAll(xr, guesses, wide, 2, coarse);
  std::size_t fineOk = 0;
  std::vector<double> errors;
  for (std::size_t k = 0; k < xr.size(); ++k) {
    fineOk += fine[k].status == RefineStatus::Refined ? 1 : 0;
    if (wide[k].status == RefineStatus::Refined) {
      EXPECT_EQ(wide[k].currentLevel, 2);
      errors.push_back(cv::norm(wide[k].c - applyAffine(M, xr[k])));
    }
  }
  std::cout << "[measured] 7 px off: fine " << fineOk << "/" << xr.size() << ", coarse " << errors.size()
            << ", median error " << median(errors) << " px, worst " << quantile(errors, 1.0) << " px" << std::endl;
  EXPECT_LT(static_cast<double>(fineOk), 0.2 * static_cast<double>(xr.size()));
  EXPECT_GT(static_cast<double>(errors.size()), 0.6 * static_cast<double>(xr.size()));
  EXPECT_LT(median(errors), 0.5); // good enough for the fine alignment's basin
  EXPECT_THROW(refiner.refineAll(xr, guesses, wide, 3, coarse), Exception); // beyond the constructor's levels
}

// static Gaussian noise on the current image: the mean error over hundreds of patches vanishes (the Jacobian comes
// from the clean reference, so the noise does not bias it), and every accepted patch stays within a bound
TEST(PatchRefiner, StaticNoiseLeavesNoBias)
{
  RefineOptions options;
  options.maxPositionSigmaPx = kNoiseMaxSigmaPx;
  PatchRefiner refiner(options);
  cv::RNG rng(17);
  cv::Point2d sum(0.0, 0.0);
  double worst = 0.0;
  std::size_t n = 0;
  std::size_t total = 0;
  for (std::uint64_t seed : {21, 22, 23}) {
    const cv::Mat ref = makeTexture(kLargeImage, seed);
    const cv::Matx23d M = affineAbout(kLargeImage, 12.0, 1.08, 0.02, cv::Point2d(-4.2, 1.7));
    refiner.setReference(ref);
    refiner.setCurrent(warpRelit(ref, M, 0.9, 10.0, kNoiseSigma, seed));
    for (const cv::Point2d &xr : pointsInside(siftKeypoints(ref), M, kLargeImage, 20.0)) {
      RefinedPatch out;
      ++total;
      if (!refiner.refine(xr, offGuess(M, xr, 0.7, 1.03, 2.0, rng), out)) {
        continue;
      }
      const cv::Point2d e = out.c - applyAffine(M, xr);
      sum += e;
      worst = std::max(worst, cv::norm(e));
      EXPECT_LT(cv::norm(e), kMaxNoiseErrorPx) << "at " << xr << ", predicted sigma " << out.positionSigmaPx;
      ++n;
    }
  }
  ASSERT_GE(n, kMinNoisePatches);
  const cv::Point2d mean = sum * (1.0 / static_cast<double>(n));
  std::cout << "noise: " << n << "/" << total << " refined, mean error (" << mean.x << ", " << mean.y << ") px, worst "
            << worst << " px\n";
  EXPECT_LT(cv::norm(mean), kMaxNoiseMeanErrorPx);
}

// the batch gives each patch exactly what refine() gives it, whatever OpenCV's thread count (the stripes
// must not share buffers); the mismatched sizes are refused
TEST(PatchRefiner, RefineAllEqualsRefineAtAnyThreadCount)
{
  const cv::Mat ref = makeTexture(kLargeImage, 33);
  const cv::Matx23d M = affineAbout(kLargeImage, 8.0, 1.04, 0.01, cv::Point2d(-1.5, 2.5));
  const std::vector<cv::Point2d> xr = pointsInside(siftKeypoints(ref), M, kLargeImage, 20.0);
  ASSERT_GE(xr.size(), 200U);
  cv::RNG rng(8);
  std::vector<PatchGuess> guesses;
  for (const cv::Point2d &p : xr) {
    guesses.push_back(offGuess(M, p, 0.5, 1.02, 1.0, rng));
  }
  PatchRefiner refiner;
  refiner.setReference(ref);
  refiner.setCurrent(warpRelit(ref, M, 0.9, 8.0, 4.0, 3));
  std::vector<RefinedPatch> one(xr.size());
  for (std::size_t k = 0; k < xr.size(); ++k) {
    refiner.refine(xr[k], guesses[k], one[k]);
  }
  const int threadsBefore = cv::getNumThreads();
  for (int threads : {1, 2, 4}) {
    cv::setNumThreads(threads);
    std::vector<RefinedPatch> all;
    refiner.refineAll(xr, guesses, all);
    ASSERT_EQ(all.size(), xr.size());
    for (std::size_t k = 0; k < xr.size(); ++k) {
      EXPECT_EQ(all[k].status, one[k].status) << threads << " threads, patch " << k;
      EXPECT_EQ(all[k].c, one[k].c) << threads << " threads, patch " << k; // bitwise: the same arithmetic
      EXPECT_EQ(all[k].iterations, one[k].iterations) << threads << " threads, patch " << k;
    }
  }
  cv::setNumThreads(threadsBefore);
  std::vector<RefinedPatch> out;
  guesses.pop_back();
  EXPECT_THROW(refiner.refineAll(xr, guesses, out), siftvs::Exception);
}

// --- rejections ------------------------------------------------------------------------------------

// a refiner on a pair, for the rejection tests
struct Fixture
{
  cv::Mat ref = smoothTexture(kImage, 41);
  cv::Matx23d M = affineAbout(kImage, 10.0, 1.05, 0.0, cv::Point2d(2.0, -1.0));
  cv::Point2d xr{150.0, 110.0};

  // the refiner on ref and \p cur
  PatchRefiner make(const cv::Mat &cur, const RefineOptions &options = RefineOptions()) const
  {
    PatchRefiner r(options);
    r.setReference(ref);
    r.setCurrent(cur);
    return r;
  }
  // the true guess
  PatchGuess truth() const
  {
    PatchGuess g;
    g.c = applyAffine(M, xr);
    g.A = linearPart(M);
    return g;
  }
};

// the fixture's patch itself is accepted from the truth, so each rejection below is due to what it changes
TEST(PatchRefinerRejects, NothingOnTheFixture)
{
  const Fixture f;
  PatchRefiner r = f.make(warpRelit(f.ref, f.M, 1.0, 0.0, 0.0, 0));
  RefinedPatch out;
  EXPECT_TRUE(r.refine(f.xr, f.truth(), out)) << toString(out.status);
}

// a uniform region: no gradient to align on
TEST(PatchRefinerRejects, FlatPatch)
{
  Fixture f;
  cv::rectangle(f.ref, cv::Rect(120, 80, 60, 60), cv::Scalar(128), cv::FILLED);
  PatchRefiner r = f.make(warpRelit(f.ref, f.M, 1.0, 0.0, 0.0, 0));
  RefinedPatch out;
  EXPECT_FALSE(r.refine(f.xr, f.truth(), out));
  EXPECT_EQ(out.status, RefineStatus::FlatPatch);
  EXPECT_EQ(out.iterations, 0); // decided from the reference, before iterating
}

// the patch leaves the reference image, or its image leaves the current one
TEST(PatchRefinerRejects, OutsideImage)
{
  const Fixture f;
  PatchRefiner r = f.make(warpRelit(f.ref, f.M, 1.0, 0.0, 0.0, 0));
  RefinedPatch out;
  EXPECT_FALSE(r.refine(cv::Point2d(6.0, 100.0), f.truth(), out));
  EXPECT_EQ(out.status, RefineStatus::OutsideImage);
  PatchGuess g = f.truth();
  g.c = cv::Point2d(kImage.width - 5.0, 100.0);
  EXPECT_FALSE(r.refine(f.xr, g, out));
  EXPECT_EQ(out.status, RefineStatus::OutsideImage);
}

// a black rectangle erases the patch in the current image: nothing correlates
TEST(PatchRefinerRejects, ErasedPatchHasLowCorrelation)
{
  const Fixture f;
  cv::Mat cur = warpRelit(f.ref, f.M, 1.0, 0.0, 0.0, 0);
  const cv::Point2d c = applyAffine(f.M, f.xr);
  cv::rectangle(cur, cv::Rect(static_cast<int>(c.x) - 14, static_cast<int>(c.y) - 14, 29, 29), cv::Scalar(0),
                cv::FILLED);
  PatchRefiner r = f.make(cur);
  RefinedPatch out;
  EXPECT_FALSE(r.refine(f.xr, f.truth(), out));
  EXPECT_EQ(out.status, RefineStatus::LowCorrelation);
  EXPECT_LT(out.zncc, 0.5);
}

// the alignment converges on the truth, but that is farther from the guess than maxShiftPx
TEST(PatchRefinerRejects, ShiftBeyondMaxShift)
{
  const Fixture f;
  RefineOptions o;
  o.maxShiftPx = 1.0;
  PatchRefiner r = f.make(warpRelit(f.ref, f.M, 1.0, 0.0, 0.0, 0), o);
  PatchGuess g = f.truth();
  g.c += cv::Point2d(1.2, -0.8); // 1.44 px off
  RefinedPatch out;
  EXPECT_FALSE(r.refine(f.xr, g, out));
  EXPECT_EQ(out.status, RefineStatus::ShiftTooLarge);
  EXPECT_LT(cv::norm(out.c - applyAffine(f.M, f.xr)), 0.05); // it did find the truth
  o.maxShiftPx = 3.0;
  PatchRefiner wide = f.make(warpRelit(f.ref, f.M, 1.0, 0.0, 0.0, 0), o);
  EXPECT_TRUE(wide.refine(f.xr, g, out)) << toString(out.status);
}

// the scale found differs from the guess's by more than maxScaleChange
TEST(PatchRefinerRejects, ScaleChangeBeyondMax)
{
  const Fixture f;
  RefineOptions o;
  o.maxScaleChange = 0.05;
  PatchRefiner r = f.make(warpRelit(f.ref, f.M, 1.0, 0.0, 0.0, 0), o);
  PatchGuess g = f.truth();
  g.A = g.A * 1.1;
  RefinedPatch out;
  EXPECT_FALSE(r.refine(f.xr, g, out));
  EXPECT_EQ(out.status, RefineStatus::ScaleChangeTooLarge);
}

// inverted contrast: with minCorrelation −1 the gain check is what rejects it
TEST(PatchRefinerRejects, NonPositiveGain)
{
  const Fixture f;
  RefineOptions o;
  o.minCorrelation = -1.0;
  cv::Mat cur = warpRelit(f.ref, f.M, -1.0, 255.0, 0.0, 0);
  PatchRefiner r = f.make(cur, o);
  RefinedPatch out;
  EXPECT_FALSE(r.refine(f.xr, f.truth(), out));
  EXPECT_EQ(out.status, RefineStatus::NonPositiveGain);
  EXPECT_LT(out.gain, 0.0);
}

// no convergence in maxIterations; a bad guess; an uncertain position under heavy noise
TEST(PatchRefinerRejects, NoConvergenceBadGuessAndUncertain)
{
  const Fixture f;
  RefineOptions o;
  o.maxIterations = 1;
  PatchRefiner one = f.make(warpRelit(f.ref, f.M, 1.0, 0.0, 0.0, 0), o);
  PatchGuess g = f.truth();
  g.c += cv::Point2d(0.8, 0.3);
  RefinedPatch out;
  EXPECT_FALSE(one.refine(f.xr, g, out));
  EXPECT_EQ(out.status, RefineStatus::NoConvergence);

  PatchRefiner r = f.make(warpRelit(f.ref, f.M, 1.0, 0.0, 0.0, 0));
  g = f.truth();
  g.A = cv::Matx22d(1.0, 0.0, 0.0, -1.0); // a mirror
  EXPECT_FALSE(r.refine(f.xr, g, out));
  EXPECT_EQ(out.status, RefineStatus::BadGuess);
  g.c.x = std::nan("");
  EXPECT_FALSE(r.refine(f.xr, g, out));
  EXPECT_EQ(out.status, RefineStatus::BadGuess);

  RefineOptions strict;
  strict.maxPositionSigmaPx = 0.005;
  PatchRefiner noisy = f.make(warpRelit(f.ref, f.M, 1.0, 0.0, 8.0, 3), strict);
  EXPECT_FALSE(noisy.refine(f.xr, f.truth(), out));
  EXPECT_EQ(out.status, RefineStatus::Uncertain) << toString(out.status);
  EXPECT_GT(out.positionSigmaPx, strict.maxPositionSigmaPx);
}

// calls out of order and bad images
TEST(PatchRefinerRejects, UsageErrors)
{
  PatchRefiner r;
  RefinedPatch out;
  try {
    r.refine(cv::Point2d(10, 10), PatchGuess(), out);
    FAIL() << "refine() before setReference() must throw";
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::NotInitialized);
  }
  try {
    r.setCurrent(cv::Mat(10, 10, CV_32FC1, cv::Scalar(0)));
    FAIL() << "a float current image must throw";
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::InvalidArgument);
  }
  EXPECT_THROW(r.setReference(cv::Mat()), Exception);
}

// --- options ---------------------------------------------------------------------------------------

// every bad value is refused, naming the field (through MatchOptions with the "refine." prefix)
TEST(PatchRefinerOptions, BadValuesAreRefusedNamingTheField)
{
  const auto expectRefused = [](const std::function<void(RefineOptions &)> &spoil, const std::string &field) {
    RefineOptions r;
    spoil(r);
    try {
      PatchRefiner refiner(r);
      ADD_FAILURE() << field << " accepted by PatchRefiner";
    }
    catch (const Exception &e) {
      EXPECT_EQ(e.code(), Exception::Code::InvalidArgument);
      EXPECT_NE(std::string(e.what()).find("RefineOptions: " + field), std::string::npos) << e.what();
    }
    MatchOptions m;
    m.refine = r;
    try {
      validate(m);
      ADD_FAILURE() << field << " accepted by validate(MatchOptions)";
    }
    catch (const Exception &e) {
      EXPECT_EQ(e.code(), Exception::Code::InvalidArgument);
      EXPECT_NE(std::string(e.what()).find("refine." + field), std::string::npos) << e.what();
    }
    EXPECT_THROW(SiftMatcher(cameraFor(kImage), SiftOptions(), m), Exception) << field;
  };
  expectRefused([](RefineOptions &r) { r.halfSizePx = 0; }, "halfSizePx");
  expectRefused([](RefineOptions &r) { r.halfSizePx = 33; }, "halfSizePx");
  expectRefused([](RefineOptions &r) { r.maxIterations = 0; }, "maxIterations");
  expectRefused([](RefineOptions &r) { r.convergencePx = 0.0; }, "convergencePx");
  expectRefused([](RefineOptions &r) { r.convergencePx = std::nan(""); }, "convergencePx");
  expectRefused([](RefineOptions &r) { r.minCorrelation = 1.5; }, "minCorrelation");
  expectRefused([](RefineOptions &r) { r.maxShiftPx = -1.0; }, "maxShiftPx");
  expectRefused([](RefineOptions &r) { r.maxScaleChange = 1.0; }, "maxScaleChange");
  expectRefused([](RefineOptions &r) { r.maxScaleChange = 0.0; }, "maxScaleChange");
  expectRefused([](RefineOptions &r) { r.minGradient = -0.1; }, "minGradient");
  expectRefused([](RefineOptions &r) { r.maxPositionSigmaPx = 0.0; }, "maxPositionSigmaPx");
  EXPECT_NO_THROW(validate(MatchOptions()));
  EXPECT_TRUE(MatchOptions().refine.enabled) << "the default since the look-at study (docs/perception.md)";
}

// --- through SiftMatcher ---------------------------------------------------------------------------

// matcher options with the refinement on (the default, spelled out)
MatchOptions refining()
{
  MatchOptions mo;
  mo.refine.enabled = true;
  return mo;
}


// median transfer errors |H·x_ref − current| of SIFT's own detections and of the refined points on one pair
struct MatcherRun
{
  double siftMedianPx = 0.0;
  double refinedMedianPx = 0.0;
  MatchStats stats;
};

// runs a plain and a refining matcher on \p pair (full resolution camera of \p size)
MatcherRun runBoth(const WarpedPair &pair, const cv::Size &size, const char *name)
{
  const vpCameraParameters cam = cameraFor(size);
  SiftMatcher plain(cam, SiftOptions(), unrefinedMatching());
  plain.setReference(pair.reference);
  SiftMatcher matcher(cam, SiftOptions(), refining());
  matcher.setReference(pair.reference);
  MatcherRun run;
  run.siftMedianPx = median(transferErrorsPx(plain.match(pair.current), pair.H, cam));
  run.refinedMedianPx = median(transferErrorsPx(matcher.match(pair.current), pair.H, cam));
  run.stats = matcher.lastStats();
  std::cout << name << ": " << run.stats.inliers << " verified, " << run.stats.refined << " refined in "
            << run.stats.refineMs << " ms; median transfer error SIFT " << run.siftMedianPx << " px, refined "
            << run.refinedMedianPx << " px\n";
  return run;
}

// on pairs with a known homography, the refined current points lie on H(x_ref), closer than SIFT's own detections.
// makePair()'s bilinear warp blurs the current image by a kernel that changes with each pixel's phase (up to
// 2 × 2 averaging), which the local affine map partly absorbs as a scale change: there the refined points are still
// twice as close as SIFT's; with an exact resampling they are within a few hundredths of a pixel
TEST(PatchRefinerMatcher, RefinedPointsLieOnTheHomography)
{
  const cv::Matx33d H = rotationZoom(kLargeImage, 15.0, 1.1);
  const MatcherRun bilinear = runBoth(makePair(kLargeImage, H), kLargeImage, "matcher, bilinear pair");
  ASSERT_FALSE(bilinear.stats.refineFallback);
  EXPECT_LT(bilinear.refinedMedianPx, 0.6 * bilinear.siftMedianPx);
  const MatcherRun exact = runBoth(makeExactPair(kLargeImage, H, 7), kLargeImage, "matcher, exact pair");
  ASSERT_FALSE(exact.stats.refineFallback);
  EXPECT_GT(exact.stats.refined, 100U);
  EXPECT_LT(exact.refinedMedianPx, kMaxMatcherMedianPx);
  EXPECT_LT(exact.refinedMedianPx, exact.siftMedianPx);
}

// the output and the three views of the last matches agree, and the stats add up
TEST(PatchRefinerMatcher, LastMatchesDescribeTheRefinedOutput)
{
  const WarpedPair pair = makeExactPair(kLargeImage, rotationZoom(kLargeImage, 15.0, 1.1), 7);
  const vpCameraParameters cam = cameraFor(kLargeImage);
  SiftMatcher matcher(cam, SiftOptions(), refining());
  matcher.setReference(pair.reference);
  const Correspondences c = matcher.match(pair.current);
  const MatchStats &s = matcher.lastStats();
  // the bookkeeping: counts, histogram, and the three views of the last matches agree with the output
  EXPECT_EQ(s.refined + s.refineRejected, s.inliers);
  std::size_t sum = 0;
  for (std::size_t k : s.refineStatus) {
    sum += k;
  }
  EXPECT_EQ(sum, s.inliers);
  EXPECT_EQ(s.refineStatus[static_cast<std::size_t>(RefineStatus::Refined)], s.refined);
  ASSERT_EQ(c.size(), s.refined);
  ASSERT_EQ(matcher.lastMatches().size(), c.size());
  ASSERT_EQ(lastRefinedPatches(matcher).size(), c.size());
  const std::vector<PixelMatch> px = matcher.lastPixelMatches();
  ASSERT_EQ(px.size(), c.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    const cv::Point2d cur = toPixel(c[k].current, cam);
    EXPECT_NEAR(px[k].current.get_u(), cur.x, 1e-9);
    EXPECT_NEAR(px[k].current.get_v(), cur.y, 1e-9);
    const cv::KeyPoint &kr = matcher.referenceKeypoints()[static_cast<std::size_t>(matcher.lastMatches()[k].second)];
    EXPECT_NEAR(px[k].desired.get_u(), kr.pt.x, 1e-6);
    const SiftPoint d = matcher.reference()->points()[static_cast<std::size_t>(matcher.lastMatches()[k].second)];
    EXPECT_EQ(c[k].desired.x, d.x); // the desired side is the reference keypoint, unchanged
    EXPECT_EQ(c[k].desired.scale, d.scale);
  }
}

// the case the refinement exists for: a relit, noisy current image (gain 0.7, bias 25, static noise σ = 12 grey
// levels, exact resampling); SIFT re-detects each keypoint with its own offset, the refined points are the image of
// the reference keypoints' points (fewer: the noise makes most patches too uncertain, RefineOptions::maxPositionSigmaPx)
TEST(PatchRefinerMatcher, RelitNoisyImage)
{
  const cv::Matx33d H = rotationZoom(kLargeImage, 8.0, 1.05);
  const WarpedPair pair = makeExactPair(kLargeImage, H, 9);
  cv::Mat cur;
  pair.current.convertTo(cur, CV_32F, 0.7, 25.0);
  cv::Mat noise(cur.size(), CV_32F);
  cv::RNG(4).fill(noise, cv::RNG::NORMAL, 0.0, kNoiseSigma);
  cur += noise;
  cur.convertTo(cur, CV_8U);
  const vpCameraParameters cam = cameraFor(kLargeImage);
  // the mean of current − H·desired over all correspondences, px
  const auto meanOffset = [&](const Correspondences &c) {
    cv::Point2d sum(0.0, 0.0);
    for (const auto &k : c) {
      sum += toPixel(k.current, cam) - apply(H, toPixel(k.desired, cam));
    }
    return sum * (1.0 / static_cast<double>(c.size()));
  };
  SiftMatcher plain(cam, SiftOptions(), unrefinedMatching());
  plain.setReference(pair.reference);
  const Correspondences cs = plain.match(cur);
  SiftMatcher matcher(cam, SiftOptions(), refining());
  matcher.setReference(pair.reference);
  const Correspondences cr = matcher.match(cur);
  const cv::Point2d ms = meanOffset(cs);
  const cv::Point2d mr = meanOffset(cr);
  const double medianSift = median(transferErrorsPx(cs, H, cam));
  const double medianRefined = median(transferErrorsPx(cr, H, cam));
  const MatchStats &s = matcher.lastStats();
  std::cout << "relit+noise: SIFT " << cs.size() << " correspondences, mean offset (" << ms.x << ", " << ms.y
            << ") px, median error " << medianSift << " px; refined " << cr.size() << ", mean offset (" << mr.x << ", "
            << mr.y << ") px, median error " << medianRefined << " px; rejected:";
  for (std::size_t k = 1; k < kRefineStatusCount; ++k) {
    std::cout << " " << toString(static_cast<RefineStatus>(k)) << " " << s.refineStatus[k];
  }
  std::cout << "\n";
  ASSERT_FALSE(s.refineFallback);
  EXPECT_GE(cr.size(), kMinRefinedNoisy);
  EXPECT_LT(medianRefined, kMaxRefinedMedianRatio * medianSift);
  EXPECT_LT(cv::norm(mr), kMaxRefinedMeanOffsetPx);
}

// too few refined (here: nothing passes a perfect-correlation demand) → the unrefined correspondences, flagged
TEST(PatchRefinerMatcher, TooFewRefinedFallsBackToTheDetections)
{
  const WarpedPair pair = makePair(kImage, rotationZoom(kImage, 15.0, 1.1));
  const vpCameraParameters cam = cameraFor(kImage);
  SiftMatcher plain(cam, SiftOptions(), unrefinedMatching());
  plain.setReference(pair.reference);
  const Correspondences expected = plain.match(pair.current);
  MatchOptions mo = refining();
  mo.refine.minCorrelation = 1.0;
  SiftMatcher matcher(cam, SiftOptions(), mo);
  matcher.setReference(pair.reference);
  const Correspondences c = matcher.match(pair.current);
  const MatchStats &s = matcher.lastStats();
  EXPECT_TRUE(s.refineFallback);
  EXPECT_LT(s.refined, static_cast<std::size_t>(mo.minMatches));
  EXPECT_TRUE(lastRefinedPatches(matcher).empty());
  ASSERT_EQ(c.size(), expected.size());
  ASSERT_EQ(matcher.lastMatches(), plain.lastMatches());
  for (std::size_t k = 0; k < c.size(); ++k) {
    EXPECT_EQ(c[k].current.x, expected[k].current.x);
    EXPECT_EQ(c[k].current.scale, expected[k].current.scale);
  }
}

// refinement off (the default): the stats say so
TEST(PatchRefinerMatcher, OnByDefaultAndOffOnRequest)
{
  const WarpedPair pair = makePair(kImage, rotationZoom(kImage, 15.0, 1.1));
  SiftMatcher byDefault(cameraFor(kImage));
  byDefault.setReference(pair.reference);
  const Correspondences refined = byDefault.match(pair.current);
  EXPECT_EQ(byDefault.lastStats().refined, refined.size());
  EXPECT_EQ(lastRefinedPatches(byDefault).size(), refined.size());

  SiftMatcher off(cameraFor(kImage), SiftOptions(), unrefinedMatching());
  off.setReference(pair.reference);
  off.match(pair.current);
  const MatchStats &s = off.lastStats();
  EXPECT_EQ(s.refined, 0U);
  EXPECT_EQ(s.refineRejected, 0U);
  EXPECT_FALSE(s.refineFallback);
  EXPECT_EQ(s.refineMs, 0.0);
  EXPECT_TRUE(lastRefinedPatches(off).empty());
}

// --- cost ------------------------------------------------------------------------------------------

// 700 patches of a 640×480 pair from guesses ~0.2 px off, as a verified homography gives: the work per patch
// (Gauss–Newton iterations) stays small. Its time is bench_perception's (lever 15), not a unit test's.
TEST(PatchRefinerCost, SevenHundredPatchesAt640x480ConvergeInAFewIterations)
{
  const cv::Mat ref = makeTexture(kLargeImage, 31);
  const cv::Matx23d M = affineAbout(kLargeImage, 5.0, 1.03, 0.0, cv::Point2d(2.0, 1.0));
  const cv::Mat cur = warpRelit(ref, M, 1.0, 0.0, 3.0, 9);
  std::vector<cv::Point2d> pts = pointsInside(siftKeypoints(ref), M, kLargeImage, 20.0);
  ASSERT_GE(pts.size(), 700U);
  pts.resize(700);
  cv::RNG rng(5);
  PatchRefiner refiner;
  refiner.setReference(ref);
  refiner.setCurrent(cur);
  std::size_t refined = 0;
  double iterations = 0.0;
  RefinedPatch out;
  for (const cv::Point2d &xr : pts) {
    refined += refiner.refine(xr, offGuess(M, xr, 0.2, 1.005, 0.3, rng), out) ? 1 : 0;
    iterations += out.iterations;
  }
  EXPECT_GT(refined, 500U);
  EXPECT_LT(iterations / static_cast<double>(pts.size()), kMaxMeanIterations);
}

} // namespace
