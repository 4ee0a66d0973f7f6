// FeatureLineDistortion: exact interaction against finite differences (default k, the ring at
// n = 150 and 400 for k = 4, 8, 32, all pairs, duplicated reference keypoints), invariances on a
// fronto-parallel plane, sensitivity to rotations about x and y, and input errors.
#include <siftvs/FeatureLineDistortion.h>

#include <cmath>
#include <functional>
#include <initializer_list>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <siftvs/Exception.h>

#include "FeatureAccess.h"
#include "FeatureFixtures.h"

namespace siftvs
{
using namespace siftvs::synthetic;
namespace
{

constexpr double kInteractionTolerance = 1e-6; // relative to max(1, |L|)
constexpr double kInvarianceTolerance = 1e-12;
constexpr double kStructuralZero = 1e-12;     // entries of L that vanish on a fronto-parallel plane
constexpr double kSubsetCrossCoupling = 0.05; // |cross term| / |diagonal|, 15 x 11 grid, subset of pairs
constexpr double kSubsetSensitivity = 0.25;   // |diagonal - all pairs' diagonal| / |all pairs'|, same grid
constexpr int kRandomPoses = 24;
constexpr int kRingPoses = 16;          // per k in the ring checks
constexpr double kMaxRollDeg = 170.0;   // rotations about the optical axis in the ring checks
constexpr double kMaxTiltDeg = 25.0;    // tilts of both views
constexpr std::size_t kDuplicates = 12; // reference keypoints matched twice in the duplicate check

using test::checkAgainstFiniteDifferences;
using test::FeatureEvaluation;
using Kind = LineDistortionPairSelection::Kind;

// a feature with k pairs per keypoint
FeatureLineDistortion withK(std::size_t k)
{
  FeatureLineDistortion f;
  f.setPairsPerKeypoint(k);
  return f;
}

// error and analytic interaction at cMo of the correspondences scene -> (tamper) -> feature with k
struct RingEvaluation
{
  std::size_t k;
  std::function<void(Correspondences &)> tamper = [](Correspondences &) {};

  // the correspondences at cMo, tampered with
  Correspondences correspondences(const SyntheticScene &scene, const vpHomogeneousMatrix &cdMo,
                                  const vpHomogeneousMatrix &cMo) const
  {
    Correspondences c = scene.correspondences(cMo, cdMo);
    tamper(c);
    return c;
  }

  // error s - s* at cMo
  Eigen::VectorXd error(const SyntheticScene &scene, const vpHomogeneousMatrix &cdMo,
                        const vpHomogeneousMatrix &cMo) const
  {
    FeatureLineDistortion s = withK(k), sStar;
    s.buildFrom(correspondences(scene, cdMo, cMo), SyntheticScene::planeInCamera(cMo), sStar);
    return test::toEigen(s.error(sStar));
  }
};

/*
  Analytic against central finite differences at `poses` random pose pairs (tilts to 25 deg, rolls to
  170 deg) over random scenes of `counts` keypoints, half of them off centre by (4, -3) cm; asserts the
  pairs are of kind `expected`, so that the subset (or the list) is what was checked. Returns the
  worst relative error.
*/
double checkRing(const RingEvaluation &eval, std::initializer_list<std::size_t> counts, Kind expected, int poses,
                 unsigned int seed)
{
  std::mt19937 rng(seed);
  const std::vector<std::size_t> sizes(counts);
  double worst = 0.0;
  for (int p = 0; p < poses; ++p) {
    SceneOptions options;
    options.count = sizes[static_cast<std::size_t>(p) % sizes.size()];
    options.seed = seed * 1000 + static_cast<unsigned int>(p);
    if (p % 2 == 0) {
      options.centreX = 0.04;
      options.centreY = -0.03;
    }
    const SyntheticScene scene(options);
    const vpHomogeneousMatrix cdMo = test::randomPose(rng, kMaxTiltDeg, 10.0);
    const vpHomogeneousMatrix cMo = test::randomPose(rng, kMaxTiltDeg, kMaxRollDeg);
    FeatureLineDistortion s = withK(eval.k), sStar;
    s.buildFrom(eval.correspondences(scene, cdMo, cMo), SyntheticScene::planeInCamera(cMo), sStar);
    EXPECT_EQ(lineDistortionPairs(s).kind(), expected) << "pose " << p << " (n = " << options.count << ")";
    const Eigen::MatrixXd analytic = test::toEigen(s.interaction());
    const Eigen::MatrixXd numeric = test::finiteDifferenceInteraction(
        [&](const vpHomogeneousMatrix &M) { return eval.error(scene, cdMo, M); }, cMo);
    std::string where;
    const double err = test::maxRelativeError(analytic, numeric, &where);
    worst = std::max(worst, err);
    EXPECT_LT(err, kInteractionTolerance)
        << "k " << eval.k << " pose " << p << " (n = " << options.count << "): " << where;
    EXPECT_FALSE(analytic.isApprox(numeric, 1e-15)) << "analytic and FD bit-identical: testing itself?";
  }
  return worst;
}

TEST(LineDistortion, AnalyticMatchesFiniteDifferences)
{
  // the shared check (n = 6, 12, 40, 150) with the default k: all pairs at 6 and 12, the ring above
  FeatureEvaluation<FeatureLineDistortion> eval{[] { return FeatureLineDistortion(); }};
  const double worst = checkAgainstFiniteDifferences(eval, kRandomPoses, kInteractionTolerance, 21);
  std::cout << "[ line distortion ] default k = " << FeatureLineDistortion::kDefaultPairsPerKeypoint
            << ": max relative error " << worst << std::endl;
}

TEST(LineDistortion, AnalyticMatchesFiniteDifferencesOnTheRing)
{
  for (std::size_t k : {std::size_t{4}, std::size_t{8}, std::size_t{32}}) {
    const double worst = checkRing(RingEvaluation{k}, {150, 400}, Kind::Ring, kRingPoses, 31);
    std::cout << "[ line distortion ] ring k = " << k << ", n = 150 and 400: max relative error " << worst << std::endl;
  }
  const double worst =
      checkRing(RingEvaluation{FeatureLineDistortion::kAllPairs}, {150, 400}, Kind::AllPairs, kRingPoses / 2, 32);
  std::cout << "[ line distortion ] all pairs, n = 150 and 400: max relative error " << worst << std::endl;
}

TEST(LineDistortion, AnalyticMatchesFiniteDifferencesWithDuplicatedReferenceKeypoints)
{
  // wrong matches that reuse a reference keypoint: correspondence n + i has the desired keypoint of
  // 3i and the current keypoint of 3i + 1 (a real point, so it moves consistently with the camera)
  RingEvaluation eval{8};
  eval.tamper = [](Correspondences &c) {
    for (std::size_t i = 0; i < kDuplicates; ++i) {
      Correspondence dup = c[3 * i];
      dup.current = c[3 * i + 1].current;
      c.push_back(dup);
    }
  };
  const double worst = checkRing(eval, {150, 400}, Kind::List, kRingPoses / 2, 33);
  std::cout << "[ line distortion ] duplicated reference keypoints (pair list), k = 8: max relative error " << worst
            << std::endl;
}

TEST(LineDistortion, InvariantToDepthRollAndLateralMotionOnAFrontoParallelPlane)
{
  SceneOptions options;
  options.count = 50;
  const SyntheticScene scene(options);
  const vpHomogeneousMatrix cdMo = frontoParallelPose(0.3);
  for (const auto &d : {std::array<double, 3>{0.0, 0.0, 0.07}, std::array<double, 3>{0.02, -0.03, 0.0},
                        std::array<double, 3>{0.0, 0.0, 0.0}}) {
    FeatureLineDistortion s, sStar;
    s.buildFrom(scene.correspondences(displacedPose(cdMo, d[0], d[1], d[2], 0, 0, 1.1), cdMo),
                PlaneDepth::constant(0.3), sStar);
    const vpColVector e = s.error(sStar);
    EXPECT_NEAR(e[0], 0.0, kInvarianceTolerance);
    EXPECT_NEAR(e[1], 0.0, kInvarianceTolerance);
  }
}

TEST(LineDistortion, RespondsToRotationsAboutXAndY)
{
  // on a grid symmetric about both image axes the cross terms cancel by symmetry: f_alpha feels
  // omega_x only and f_beta omega_y only (random sets add the K_alpha_beta coupling of eq. 9)
  std::vector<vpColVector> grid;
  for (int i = -3; i <= 3; ++i) {
    for (int j = -2; j <= 2; ++j) {
      vpColVector P(3, 0.0);
      P[0] = 0.02 * i;
      P[1] = 0.02 * j;
      grid.push_back(P);
    }
  }
  const SyntheticScene scene(grid, std::vector<double>(grid.size(), 0.005), std::vector<double>(grid.size(), 0.2));
  const vpHomogeneousMatrix cdMo = frontoParallelPose(0.3);
  FeatureLineDistortion s = withK(FeatureLineDistortion::kAllPairs), sStar;
  s.buildFrom(scene.correspondences(cdMo, cdMo), PlaneDepth::constant(0.3), sStar);
  const vpMatrix L = s.interaction();
  EXPECT_GT(std::abs(L[0][3]), 1e-3); // small (second-order perspective) but present
  EXPECT_GT(std::abs(L[1][4]), 1e-3);
  EXPECT_LT(std::abs(L[0][3]), 0.5);
  for (int j : {0, 1, 2, 4, 5}) {
    EXPECT_NEAR(L[0][j], 0.0, kStructuralZero) << "f_alpha column " << j;
  }
  for (int j : {0, 1, 2, 3, 5}) {
    EXPECT_NEAR(L[1][j], 0.0, kStructuralZero) << "f_beta column " << j;
  }

  // a subset of the pairs is not symmetric: the cross terms no longer cancel exactly, by an amount
  // that falls with the number of pairs (on this 35-point grid k = 8 keeps 280 of 595 pairs and its
  // cross terms reach 10 % of the diagonal), so the check uses a denser grid over the same area,
  // 15 x 11 points; translations and the roll still leave every line length ratio unchanged on a
  // fronto-parallel plane, whatever the pairs
  std::vector<vpColVector> dense;
  for (int i = -7; i <= 7; ++i) {
    for (int j = -5; j <= 5; ++j) {
      vpColVector P(3, 0.0);
      P[0] = 0.06 / 7.0 * i;
      P[1] = 0.04 / 5.0 * j;
      dense.push_back(P);
    }
  }
  const SyntheticScene denseScene(dense, std::vector<double>(dense.size(), 0.005),
                                  std::vector<double>(dense.size(), 0.2));
  FeatureLineDistortion d = withK(FeatureLineDistortion::kAllPairs), dStar;
  d.buildFrom(denseScene.correspondences(cdMo, cdMo), PlaneDepth::constant(0.3), dStar);
  const vpMatrix Ld = d.interaction();
  for (std::size_t k : {std::size_t{4}, std::size_t{8}, FeatureLineDistortion::kDefaultPairsPerKeypoint}) {
    FeatureLineDistortion r = withK(k), rStar;
    r.buildFrom(denseScene.correspondences(cdMo, cdMo), PlaneDepth::constant(0.3), rStar);
    ASSERT_EQ(lineDistortionPairs(r).kind(), Kind::Ring) << "k " << k;
    const vpMatrix Lr = r.interaction();
    EXPECT_LT(std::abs(Lr[0][4]), kSubsetCrossCoupling * std::abs(Lr[0][3])) << "k " << k;
    EXPECT_LT(std::abs(Lr[1][3]), kSubsetCrossCoupling * std::abs(Lr[1][4])) << "k " << k;
    EXPECT_NEAR(Lr[0][3], Ld[0][3], kSubsetSensitivity * std::abs(Ld[0][3])) << "k " << k;
    EXPECT_NEAR(Lr[1][4], Ld[1][4], kSubsetSensitivity * std::abs(Ld[1][4])) << "k " << k;
    for (int j : {0, 1, 2, 5}) {
      EXPECT_NEAR(Lr[0][j], 0.0, kStructuralZero) << "k " << k << " f_alpha column " << j;
      EXPECT_NEAR(Lr[1][j], 0.0, kStructuralZero) << "k " << k << " f_beta column " << j;
    }
    std::cout << "[ line distortion ] 15 x 11 grid, k = " << k << ": L_alpha = (" << Lr[0][3] << ", " << Lr[0][4]
              << "), L_beta = (" << Lr[1][3] << ", " << Lr[1][4] << "); all pairs (" << Ld[0][3] << ", " << Ld[1][4]
              << ")" << std::endl;
  }
}

TEST(LineDistortion, RejectsCollinearCoincidentAndTooFewPoints)
{
  const vpHomogeneousMatrix cdMo = frontoParallelPose(0.3);
  std::vector<vpColVector> line, same;
  for (int i = 0; i < 10; ++i) {
    vpColVector P(3, 0.0);
    P[0] = 0.01 * i - 0.05;
    P[1] = 0.5 * P[0] + 0.01;
    line.push_back(P);
    vpColVector Q(3, 0.0);
    Q[0] = 0.02;
    same.push_back(Q);
  }
  const std::vector<double> sizes(10, 0.005), angles(10, 0.3);
  for (const auto &pts : {line, same}) {
    FeatureLineDistortion s, sStar;
    try {
      s.buildFrom(SyntheticScene(pts, sizes, angles).correspondences(cdMo, cdMo), PlaneDepth::constant(0.3), sStar);
      FAIL() << "expected DegeneratePointSet";
    }
    catch (const Exception &e) {
      EXPECT_EQ(e.code(), Exception::Code::DegeneratePointSet) << e.what();
    }
  }
  Correspondences two(2);
  two[0].current = two[0].desired = SiftPoint{0.1, 0.0, 0.01, 0.0};
  two[1].current = two[1].desired = SiftPoint{0.0, 0.1, 0.01, 0.0};
  FeatureLineDistortion s, sStar;
  EXPECT_THROW(s.buildFrom(two, PlaneDepth::constant(0.3), sStar), Exception);
}

} // namespace
} // namespace siftvs
