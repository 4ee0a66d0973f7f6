// What the number of pairs per keypoint k costs: the noise of f_alpha, f_beta over repeated noisy
// observations of one pose for k = 4, 8, 16, 32 and all pairs (n = 300, 1000), and the 6DOF closed
// loops of MomentServo (which uses the default k) on ideal keypoints.
#include <siftvs/FeatureLineDistortion.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <siftvs/MomentServo.h>
#include <siftvs/synthetic/SyntheticServoLoop.h>

#include "FeatureAccess.h"

namespace siftvs
{
using namespace siftvs::synthetic;
namespace
{

constexpr double kDeg = M_PI / 180.0;
constexpr double kFocalPx = 600.0;                   // 640x480 camera at f = 600 px
constexpr double kPositionNoisePx = 0.5;             // keypoint noise: 0.5 px ...
constexpr double kScaleNoise = 0.05;                 // ... 5 % scale ...
constexpr double kAngleNoise = 0.05;                 // ... 0.05 rad
constexpr int kObservations = 200;                   // noisy observations of the same pose
constexpr double kMaxNoiseRatioDefault = 1.25;       // noise of the default k against all pairs' (at most)
constexpr double kDropFraction = 0.1;                // matches lost per observation
constexpr double kMaxDropoutRatioDefault = 1.25;     // its error std against all pairs' (at most)
constexpr double kZstar = 0.3;                       // desired depth (m)
constexpr double kGain = 7.5;                        // 1/s, as test_moment_servo
constexpr int kMaxLoopIterations = 40;               // as test_moment_servo's 6DOF starts
constexpr int kNoisyIterations = 120;                // noisy loop length
constexpr unsigned int kNoiseSeeds[] = {23, 24, 25}; // noisy loops pooled
constexpr int kSettledAfter = 40;                    // iterations before the steady state
constexpr double kMaxNoisyTranslation = 2e-3;        // m, RMS: docs/features.md's noisy loops stay within 1.9 mm
constexpr double kMaxNoisyRotation = 0.3 * kDeg;     // rad, RMS: ... and 0.28 deg
constexpr double kFovHalfX = 0.53;                   // 640x480 at f = 600 px
constexpr double kFovHalfY = 0.40;

// standard deviation of the samples
double standardDeviation(const std::vector<double> &v)
{
  double mean = 0.0;
  for (double x : v) {
    mean += x;
  }
  mean /= static_cast<double>(v.size());
  double var = 0.0;
  for (double x : v) {
    var += (x - mean) * (x - mean);
  }
  return std::sqrt(var / static_cast<double>(v.size() - 1));
}

// a 0.2 x 0.15 m scene of n keypoints, 3 cm off the axis
SyntheticScene scene(std::size_t n)
{
  SceneOptions options;
  options.count = n;
  options.centreX = 0.03;
  options.seed = 2;
  return SyntheticScene(options);
}

TEST(LineDistortionPairCount, NoiseAgainstAllPairs)
{
  KeypointNoise noise;
  noise.position = kPositionNoisePx / kFocalPx;
  noise.relativeScale = kScaleNoise;
  noise.angle = kAngleNoise;
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  const vpHomogeneousMatrix cMo = displacedPose(cdMo, 0.02, -0.01, 0.03, 0.1, -0.05, 0.4);
  const std::size_t ks[] = {4, 8, 16, 32, FeatureLineDistortion::kAllPairs};
  std::cout << "[ pair count ] std over " << kObservations
            << " noisy observations (0.5 px, 5 % scale, 0.05 rad), and as an angle std/|L_ii| (deg):\n"
            << "       n      k   pairs      std f_alpha   std f_beta   f_alpha/L (deg)  f_beta/L (deg)" << std::endl;
  for (std::size_t n : {300u, 1000u}) {
    const SyntheticScene s = scene(n);
    double allAlpha = 0.0, allBeta = 0.0;
    std::vector<double> stdAlpha, stdBeta;
    for (std::size_t k : ks) {
      std::mt19937 rng(17); // the same observations for every k
      std::vector<double> alpha, beta;
      FeatureLineDistortion f, fStar;
      f.setPairsPerKeypoint(k);
      double Laa = 0.0, Lbb = 0.0;
      for (int o = 0; o < kObservations; ++o) {
        f.buildFrom(s.correspondences(cMo, cdMo, noise, &rng), SyntheticScene::planeInCamera(cMo), fStar);
        alpha.push_back(f.get_alpha());
        beta.push_back(f.get_beta());
        Laa += std::abs(f.errorInteractionRow(0)[3]) / kObservations;
        Lbb += std::abs(f.errorInteractionRow(1)[4]) / kObservations;
      }
      const double sa = standardDeviation(alpha), sb = standardDeviation(beta);
      stdAlpha.push_back(sa);
      stdBeta.push_back(sb);
      if (k == FeatureLineDistortion::kAllPairs) {
        allAlpha = sa;
        allBeta = sb;
      }
      std::cout << std::setw(8) << n << std::setw(7) << (k == FeatureLineDistortion::kAllPairs ? 0 : k) << std::setw(8)
                << lineDistortionPairs(f).pairCount() << std::setw(16) << std::setprecision(3) << sa << std::setw(13)
                << sb << std::setw(17) << sa / Laa / kDeg << std::setw(16) << sb / Lbb / kDeg << std::endl;
    }
    for (std::size_t i = 0; i < stdAlpha.size(); ++i) {
      if (ks[i] == FeatureLineDistortion::kDefaultPairsPerKeypoint) {
        EXPECT_LT(stdAlpha[i], kMaxNoiseRatioDefault * allAlpha) << "n " << n;
        EXPECT_LT(stdBeta[i], kMaxNoiseRatioDefault * allBeta) << "n " << n;
      }
    }
  }
}

TEST(LineDistortionPairCount, ChangingMatchSetAgainstAllPairs)
{
  // ideal keypoints, but every observation loses a different random 10 % of its matches: the
  // pairs change (some leave, some join) and so does f; all pairs change too (the removed
  // keypoints' lines go)
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  const vpHomogeneousMatrix cMo = displacedPose(cdMo, 0.02, -0.01, 0.03, 0.1, -0.05, 0.4);
  const std::size_t ks[] = {4, 8, 16, 32, FeatureLineDistortion::kAllPairs};
  std::cout << "[ pair count ] std over " << kObservations
            << " observations that each lose a random 10 % of the matches (ideal keypoints), and std/|L_ii| (deg):\n"
            << "       n      k      std f_alpha   std f_beta   f_alpha/L (deg)  f_beta/L (deg)" << std::endl;
  for (std::size_t n : {300u, 1000u}) {
    const SyntheticScene s = scene(n);
    const Correspondences all = s.correspondences(cMo, cdMo);
    double allAlpha = 0.0, allBeta = 0.0;
    std::vector<double> stdAlpha, stdBeta;
    for (std::size_t k : ks) {
      std::mt19937 rng(19); // the same subsets for every k
      std::bernoulli_distribution keep(1.0 - kDropFraction);
      std::vector<double> alpha, beta;
      FeatureLineDistortion f, fStar;
      f.setPairsPerKeypoint(k);
      double Laa = 0.0, Lbb = 0.0;
      Correspondences subset;
      for (int o = 0; o < kObservations; ++o) {
        subset.clear();
        for (const Correspondence &c : all) {
          if (keep(rng)) {
            subset.push_back(c);
          }
        }
        f.buildFrom(subset, SyntheticScene::planeInCamera(cMo), fStar);
        alpha.push_back(f.get_alpha() - fStar.get_alpha()); // the error: s* changes with the set too
        beta.push_back(f.get_beta() - fStar.get_beta());
        Laa += std::abs(f.errorInteractionRow(0)[3]) / kObservations;
        Lbb += std::abs(f.errorInteractionRow(1)[4]) / kObservations;
      }
      const double sa = standardDeviation(alpha), sb = standardDeviation(beta);
      stdAlpha.push_back(sa);
      stdBeta.push_back(sb);
      if (k == FeatureLineDistortion::kAllPairs) {
        allAlpha = sa;
        allBeta = sb;
      }
      std::cout << std::setw(8) << n << std::setw(7) << (k == FeatureLineDistortion::kAllPairs ? 0 : k) << std::setw(16)
                << std::setprecision(3) << sa << std::setw(13) << sb << std::setw(17) << sa / Laa / kDeg
                << std::setw(16) << sb / Lbb / kDeg << std::endl;
    }
    for (std::size_t i = 0; i < stdAlpha.size(); ++i) {
      if (ks[i] == FeatureLineDistortion::kDefaultPairsPerKeypoint) {
        EXPECT_LT(stdAlpha[i], kMaxDropoutRatioDefault * allAlpha) << "n " << n;
        EXPECT_LT(stdBeta[i], kMaxDropoutRatioDefault * allBeta) << "n " << n;
      }
    }
  }
}

TEST(LineDistortionPairCount, SixDofLoopsWithTheDefaultK)
{
  // the six 6DOF starts of test_moment_servo, Decoupled6Dof with the full L, on sets where the
  // subset is used; keypoints leave the field of view on the way, so the pairs change
  const double starts[][6] = {{0.05, 0.03, -0.05, 10, -10, 30}, {-0.04, 0.05, 0.06, -15, 5, -40},
                              {0.0, 0.0, 0.0, 15, 0, 0},        {0.0, 0.0, 0.0, 0, 15, 0},
                              {0.02, 0.0, 0.04, 0, 0, 25},      {0.03, -0.02, 0.02, 8, 8, -60}};
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  std::cout << "[ pair count ] k = " << FeatureLineDistortion::kDefaultPairsPerKeypoint
            << ": iterations to 0.5 mm / 0.5 deg; residual |t| (mm), |theta u| (deg) after 60 iterations" << std::endl;
  for (std::size_t n : {80u, 300u, 1000u}) {
    const SyntheticScene s = scene(n);
    for (const auto &st : starts) {
      const vpHomogeneousMatrix start =
          displacedPose(cdMo, st[0], st[1], st[2], st[3] * kDeg, st[4] * kDeg, st[5] * kDeg);
      SyntheticLoopOptions options;
      options.fieldOfViewHalfX = kFovHalfX;
      options.fieldOfViewHalfY = kFovHalfY;
      MomentServo servo(Scheme::Decoupled6Dof);
      servo.setLambda(kGain);
      servo.setDesiredDepth(kZstar);
      servo.setVelocityLimits(2.0, 10.0);
      const SyntheticLoopResult r = runSyntheticServo(s, servo, cdMo, start, options);
      EXPECT_TRUE(r.converged) << "n " << n << ": " << r.stopReason;
      EXPECT_GT(r.iterationsToConverge, 0) << "n " << n;
      EXPECT_LE(r.iterationsToConverge, kMaxLoopIterations) << "n " << n;
      // the floor: run on to 60 iterations
      options.settle.iterations = 0; // never settles
      options.maxIterations = 60;
      MomentServo longer(Scheme::Decoupled6Dof);
      longer.setLambda(kGain);
      longer.setDesiredDepth(kZstar);
      longer.setVelocityLimits(2.0, 10.0);
      const SyntheticLoopResult f = runSyntheticServo(s, longer, cdMo, start, options);
      const SyntheticLoopSample &last = f.history.back();
      std::cout << "  n " << std::setw(4) << n << " start (" << st[0] << ", " << st[1] << ", " << st[2] << " m; "
                << st[3] << ", " << st[4] << ", " << st[5] << " deg): " << r.iterationsToConverge
                << " iterations; residual " << std::setprecision(2) << last.translation.frobeniusNorm() * 1e3 << " mm, "
                << last.thetaU.frobeniusNorm() / kDeg << " deg" << std::setprecision(6) << std::endl;
      EXPECT_EQ(f.reason, control::StopReason::IterationLimit) << f.stopReason;
    }
  }
}

TEST(LineDistortionPairCount, SixDofLoopUnderNoiseWithTheDefaultK)
{
  // Decoupled6Dof from (20, 0, 40 mm; 25 deg roll) with the keypoint noise above redrawn every
  // iteration: the steady state (RMS over iterations 40..119 of 3 runs of the camera's distance to
  // the goal)
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  std::cout << "[ pair count ] k = " << FeatureLineDistortion::kDefaultPairsPerKeypoint
            << ", noisy loop: RMS |t| (mm), |theta u| (deg), |theta_x, theta_y| (deg) over iterations 40..119 of 3 runs"
            << std::endl;
  for (std::size_t n : {300u, 1000u}) {
    const SyntheticScene s = scene(n);
    SyntheticLoopOptions options;
    options.fieldOfViewHalfX = kFovHalfX;
    options.fieldOfViewHalfY = kFovHalfY;
    options.noise.position = kPositionNoisePx / kFocalPx;
    options.noise.relativeScale = kScaleNoise;
    options.noise.angle = kAngleNoise;
    options.maxIterations = kNoisyIterations;
    options.settle.iterations = 0; // never settles: run to the limit
    double t2 = 0.0, r2 = 0.0, tilt2 = 0.0;
    int count = 0;
    for (unsigned int seed : kNoiseSeeds) {
      options.seed = seed;
      MomentServo servo(Scheme::Decoupled6Dof);
      servo.setLambda(kGain);
      servo.setDesiredDepth(kZstar);
      servo.setVelocityLimits(2.0, 10.0);
      const SyntheticLoopResult r =
          runSyntheticServo(s, servo, cdMo, displacedPose(cdMo, 0.02, 0.0, 0.04, 0.0, 0.0, 25 * kDeg), options);
      ASSERT_EQ(r.reason, control::StopReason::IterationLimit) << r.stopReason;
      for (const SyntheticLoopSample &h : r.history) {
        if (h.iteration >= kSettledAfter) {
          t2 += h.translation.sumSquare();
          r2 += h.thetaU.sumSquare();
          tilt2 += h.thetaU[0] * h.thetaU[0] + h.thetaU[1] * h.thetaU[1];
          ++count;
        }
      }
    }
    const double rmsT = std::sqrt(t2 / count), rmsR = std::sqrt(r2 / count), rmsTilt = std::sqrt(tilt2 / count);
    std::cout << "  n " << std::setw(4) << n << ": " << std::setprecision(3) << rmsT * 1e3 << " mm, " << rmsR / kDeg
              << " deg, tilt " << rmsTilt / kDeg << " deg" << std::setprecision(6) << std::endl;
    EXPECT_LT(rmsT, kMaxNoisyTranslation) << "n " << n;
    EXPECT_LT(rmsR, kMaxNoisyRotation) << "n " << n;
  }
}

} // namespace
} // namespace siftvs
