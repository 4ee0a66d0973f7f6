// OutlierRejection: keeps every correct correspondence of ideal views (tilted, rolled, moved),
// removes nearly all injected wrong ones and almost no correct one, gives the set back whole when
// most are wrong, and makes the decoupled servo converge with 20 % wrong correspondences.
#include "OutlierRejection.h"

#include <cmath>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include <siftvs/MomentServo.h>
#include <siftvs/synthetic/SyntheticServoLoop.h>

namespace siftvs
{
using namespace siftvs::synthetic;
namespace
{

constexpr double kDeg = M_PI / 180.0;
constexpr double kZstar = 0.3;
constexpr double kMinWrongRejected = 0.9;  // of the injected wrong matches
constexpr double kMaxRightRejected = 0.03; // of the correct ones

// 200 keypoints over the target
SyntheticScene scene(unsigned int seed)
{
  SceneOptions options;
  options.count = 200;
  options.halfWidth = 0.12;
  options.halfHeight = 0.09;
  options.seed = seed;
  return SyntheticScene(options);
}

// views of growing difficulty: tilts to 30 deg, rolls to 180 deg, 100 mm moves
const double kViews[][6] = {{0, 0, 0, 0, 0, 0},
                            {0.02, -0.01, 0.03, 5, -5, 20},
                            {0.1, 0.05, -0.08, 0, 0, 90},
                            {-0.05, 0.1, 0.1, 30, 0, 180},
                            {0.04, -0.08, -0.1, -20, 25, -150}};

TEST(OutlierRejection, KeepsEveryCorrectCorrespondenceOfIdealViews)
{
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  OutlierRejection rejection;
  for (const auto &v : kViews) {
    const Correspondences c =
        scene(3).correspondences(displacedPose(cdMo, v[0], v[1], v[2], v[3] * kDeg, v[4] * kDeg, v[5] * kDeg), cdMo);
    const Correspondences &kept = rejection.filter(c);
    EXPECT_EQ(kept.size(), c.size()) << "view " << v[0] << " " << v[3] << " " << v[5];
    EXPECT_EQ(rejection.rejected(), 0u);
  }
}

TEST(OutlierRejection, RemovesWrongCorrespondences)
{
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  std::mt19937 rng(11);
  OutlierRejection rejection;
  for (const auto &v : kViews) {
    const vpHomogeneousMatrix cMo = displacedPose(cdMo, v[0], v[1], v[2], v[3] * kDeg, v[4] * kDeg, v[5] * kDeg);
    Correspondences c = scene(5).correspondences(cMo, cdMo);
    // a fifth of them get another keypoint's current side (with a little noise on all)
    std::set<std::size_t> wrong;
    std::uniform_int_distribution<std::size_t> pick(0, c.size() - 1);
    const Correspondences clean = c;
    for (std::size_t i = 0; i < c.size(); i += 5) {
      std::size_t j = pick(rng);
      while (j == i) {
        j = pick(rng);
      }
      c[i].current = clean[j].current;
      wrong.insert(i);
    }
    const Correspondences &kept = rejection.filter(c);
    std::size_t wrongKept = 0, rightKept = 0;
    for (const Correspondence &k : kept) {
      bool isWrong = false;
      for (std::size_t i : wrong) {
        isWrong = isWrong || (k.desired.x == c[i].desired.x && k.desired.y == c[i].desired.y);
      }
      (isWrong ? wrongKept : rightKept) += 1;
    }
    const double right = static_cast<double>(c.size() - wrong.size());
    EXPECT_GE(1.0 - static_cast<double>(wrongKept) / static_cast<double>(wrong.size()), kMinWrongRejected)
        << "view " << v[0] << " " << v[3] << " " << v[5];
    EXPECT_LE(1.0 - static_cast<double>(rightKept) / right, kMaxRightRejected) << "view " << v[0] << " " << v[3];
  }
}

TEST(OutlierRejection, NoConsensusGivesTheSetBackWhole)
{
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  Correspondences c = scene(7).correspondences(displacedPose(cdMo, 0.01, 0, 0, 0, 0, 0.2), cdMo);
  std::mt19937 rng(2);
  std::shuffle(c.begin(), c.end(), rng);
  const Correspondences original = c;
  for (std::size_t i = 0; i < c.size(); ++i) { // every current side moved to another's: no consensus
    c[i].current = original[(i + 1) % c.size()].current;
  }
  OutlierRejection rejection;
  EXPECT_EQ(rejection.filter(c).size(), c.size());
  EXPECT_EQ(rejection.rejected(), 0u);
}

TEST(OutlierRejection, DecoupledServoConvergesWithTwentyPercentWrongMatches)
{
  // the same loop as MomentServo.TwentyPercentWrongCorrespondencesBiasTheResultMeasurably, robust
  SceneOptions options;
  options.count = 80;
  options.centreX = 0.03;
  options.seed = 2;
  const SyntheticScene s(options);
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  for (Scheme scheme : {Scheme::Decoupled4Dof, Scheme::Decoupled6Dof}) {
    MomentServo servo(scheme);
    servo.setLambda(7.5);
    servo.setDesiredDepth(kZstar);
    servo.setOutlierRejection(true);
    SyntheticLoopOptions loop;
    loop.noise.outlierFraction = 0.2;
    loop.maxIterations = 120;
    const SyntheticLoopResult r =
        runSyntheticServo(s, servo, cdMo, displacedPose(cdMo, 0.02, 0, 0.04, 0, 0, 25 * kDeg), loop);
    EXPECT_TRUE(r.converged) << static_cast<int>(scheme) << ": " << r.stopReason << ", final "
                             << 1e3 * r.score.finalTranslation << " mm";
  }
}

} // namespace
} // namespace siftvs
