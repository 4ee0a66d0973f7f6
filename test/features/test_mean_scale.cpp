// FeatureMeanScale: interaction against finite differences (mean, log and spread modes), depth-only
// sensitivity on a fronto-parallel plane, exact value of the log and spread modes under a depth change,
// coincident points refused by the spread mode.
#include <siftvs/Exception.h>
#include <siftvs/FeatureMeanScale.h>

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "FeatureFixtures.h"

namespace siftvs
{
using namespace siftvs::synthetic;
namespace
{

constexpr double kInteractionTolerance = 1e-6; // relative to max(1, |L|)
constexpr int kRandomPoses = 24;

using test::checkAgainstFiniteDifferences;
using test::FeatureEvaluation;

TEST(MeanScale, AnalyticMatchesFiniteDifferences)
{
  for (ScaleMode mode : {ScaleMode::Mean, ScaleMode::LogMean, ScaleMode::Spread}) {
    FeatureEvaluation<FeatureMeanScale> eval{[mode] { return FeatureMeanScale(mode); }};
    const double worst = checkAgainstFiniteDifferences(eval, kRandomPoses, kInteractionTolerance, 31);
    std::cout << "[ mean scale mode " << static_cast<int>(mode) << " ] max relative error " << worst << std::endl;
  }
}

TEST(MeanScale, LogAndSpreadModesMeasureTheDepthRatioExactly)
{
  SceneOptions options;
  options.count = 40;
  const SyntheticScene scene(options);
  const vpHomogeneousMatrix cdMo = frontoParallelPose(0.3);
  // 0.05 m closer (dz > 0 along the optical axis) with a lateral shift and a roll: on a parallel plane
  // every scale and every distance between keypoints grows by Z*/Z, whatever the lateral motion and roll
  const Correspondences c = scene.correspondences(displacedPose(cdMo, 0.02, -0.01, 0.05, 0, 0, 0.8), cdMo);
  for (ScaleMode mode : {ScaleMode::LogMean, ScaleMode::Spread}) {
    FeatureMeanScale s(mode), sStar(mode);
    s.buildFrom(c, PlaneDepth::constant(0.25), sStar);
    EXPECT_NEAR(s.error(sStar)[0], std::log(0.3 / 0.25), 1e-12) << static_cast<int>(mode);
    const vpMatrix L = s.interaction();
    EXPECT_NEAR(L[0][2], 1.0 / 0.25, 1e-12); // 1/Z
    EXPECT_NEAR(L[0][0], 0.0, 1e-12);        // spread: the offsets to the centroid sum to zero
    EXPECT_NEAR(L[0][1], 0.0, 1e-12);
    EXPECT_NEAR(L[0][5], 0.0, 1e-12); // a roll keeps scales and distances
  }
}

TEST(MeanScale, SpreadModeRefusesCoincidentPoints)
{
  SiftPoint a;
  a.x = 0.01;
  a.y = -0.02;
  a.scale = 0.01;
  SiftPoint b = a;
  b.x = 0.05;
  const Correspondences coincidentCurrent{{a, a}, {a, b}, {a, a}};
  const Correspondences coincidentDesired{{a, a}, {b, a}, {a, a}};
  for (const Correspondences &c : {coincidentCurrent, coincidentDesired}) {
    FeatureMeanScale s(ScaleMode::Spread), sStar(ScaleMode::Spread);
    try {
      s.buildFrom(c, PlaneDepth::constant(0.3), sStar);
      ADD_FAILURE() << "coincident points accepted";
    }
    catch (const Exception &e) {
      EXPECT_EQ(e.code(), Exception::Code::DegeneratePointSet);
      EXPECT_NE(std::string(e.what()).find("coincide"), std::string::npos) << e.what();
    }
  }
}

TEST(MeanScale, DesiredSideGivesTheInteractionAtTheDesiredPose)
{
  SceneOptions options;
  options.count = 40;
  const SyntheticScene scene(options);
  const vpHomogeneousMatrix cdMo = frontoParallelPose(0.3);
  for (ScaleMode mode : {ScaleMode::Mean, ScaleMode::LogMean, ScaleMode::Spread}) {
    FeatureMeanScale s(mode), sStar(mode);
    sStar.setDesiredDepth(PlaneDepth::constant(0.3));
    s.buildFrom(scene.correspondences(displacedPose(cdMo, 0.01, 0, 0.1, 0, 0, 0.3), cdMo), PlaneDepth::constant(0.2),
                sStar);
    FeatureMeanScale atDesired(mode), atDesiredStar(mode);
    atDesired.buildFrom(scene.correspondences(cdMo, cdMo), PlaneDepth::constant(0.3), atDesiredStar);
    EXPECT_TRUE(sStar.isDesired());
    for (unsigned int j = 0; j < 6; ++j) {
      EXPECT_NEAR(sStar.interaction()[0][j], atDesired.interaction()[0][j], 1e-12) << static_cast<int>(mode) << j;
    }
    // closer: the mean scale's sigma/Z grows like 1/Z^2, the log and spread rows' 1/Z like 1/Z
    EXPECT_GT(s.interaction()[0][2], (mode == ScaleMode::Mean ? 2.0 : 1.4) * sStar.interaction()[0][2]);
  }
}

} // namespace
} // namespace siftvs
