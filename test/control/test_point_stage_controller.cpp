// PointStageController (ControllerConfig::finalStage = FinalStage::Points): the moment servo drives until the
// correspondences' median distance to their desired positions falls below the threshold, point IBVS from then
// until the next run, bit for bit each stage's own twist; and the reason for it, measured: on correspondences
// whose reference positions carry a fixed localization error, the loop ends nearer the goal than the moments
// alone.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <visp3/core/vpExponentialMap.h>

#include <siftvs/Exception.h>
#include <siftvs/control/ControllerFactory.h>
#include <siftvs/synthetic/SyntheticScene.h>

#include "PointStageController.h"

namespace siftvs::control
{
namespace
{

using namespace siftvs::synthetic;

constexpr double kDeg = M_PI / 180.0;
constexpr double kZstar = 0.5;           // m, the tabletop's reference distance
constexpr double kReferenceError = 4e-4; // std of each reference point's fixed error, normalized (0.2 px at 500 px)
constexpr double kNearerRatio = 0.8;     // the stage's median final error at most this share of the moments' alone

ControllerConfig configOf(FinalStage stage)
{
  ControllerConfig config;
  config.method = Method::parse("decoupled:full");
  config.dof = 6;
  config.desiredDepth = kZstar;
  config.finalStage = stage;
  return config;
}

// the twists of two controllers fed the same correspondences are equal element by element
void expectSameTwist(const vpColVector &a, const vpColVector &b, const char *what)
{
  ASSERT_EQ(a.size(), 6u);
  ASSERT_EQ(b.size(), 6u);
  for (unsigned int k = 0; k < 6; ++k) {
    EXPECT_EQ(a[k], b[k]) << what << ", component " << k;
  }
}

struct Stages
{
  SyntheticScene scene{SceneOptions{}};
  vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  // 3 cm and 8 deg off: the points some 30 px from where they belong
  Correspondences far =
      scene.correspondences(displacedPose(cdMo, 0.03, -0.01, 0.02, 4 * kDeg, -3 * kDeg, 8 * kDeg), cdMo);
  // 0.5 mm and 0.05 deg off: under a pixel
  Correspondences near = scene.correspondences(displacedPose(cdMo, 5e-4, 0, 0, 0, 0.05 * kDeg, 0), cdMo);
};

TEST(PointStageController, TheMomentServoDrivesUntilThePointsAreNear)
{
  Stages s;
  const auto staged = makeController(configOf(FinalStage::Points));
  const auto moments = makeController(configOf(FinalStage::None));
  auto points = configOf(FinalStage::None);
  points.method = Method::parse("points");
  const auto ibvs = makeController(points);
  auto &stage = dynamic_cast<PointStageController &>(*staged);

  expectSameTwist(staged->computeControlLaw(s.far), moments->computeControlLaw(s.far), "far");
  EXPECT_FALSE(stage.onPoints());
  EXPECT_DOUBLE_EQ(staged->gain(), moments->gain());

  expectSameTwist(staged->computeControlLaw(s.near), ibvs->computeControlLaw(s.near), "near");
  EXPECT_TRUE(stage.onPoints());
  // error() and the names stay the moment features', whichever stage drives: logs keep their columns
  moments->computeControlLaw(s.near);
  EXPECT_EQ(staged->featureNames(), moments->featureNames());
  ASSERT_EQ(staged->error().size(), 6u);
  for (unsigned int k = 0; k < 6; ++k) {
    EXPECT_EQ(staged->error()[k], moments->error()[k]);
  }

  // once handed over, point IBVS drives to the end of the run, even if the points move away again
  expectSameTwist(staged->computeControlLaw(s.far), ibvs->computeControlLaw(s.far), "far after near");
  staged->startRun();
  EXPECT_FALSE(stage.onPoints());
  expectSameTwist(staged->computeControlLaw(s.far), moments->computeControlLaw(s.far), "far in a new run");
}

TEST(PointStageController, TheThresholdIsTheMedianDistance)
{
  Stages s;
  // the near set, its first half moved 0.1 off: the median distance is still small, the hand-over happens
  Correspondences half = s.near;
  for (std::size_t i = 0; i < half.size() / 2 - 1; ++i) {
    half[i].current.x += 0.1;
  }
  PointStageController stage(makeController(configOf(FinalStage::None)), kDefaultFinalStageError, makeController([] {
                               auto c = configOf(FinalStage::None);
                               c.method = Method::parse("points");
                               return c;
                             }()));
  stage.computeControlLaw(half);
  EXPECT_TRUE(stage.onPoints());
  stage.startRun();
  for (std::size_t i = 0; i < half.size() / 2 + 1; ++i) { // now more than half are far
    half[i].current.x += 0.1;
  }
  stage.computeControlLaw(half);
  EXPECT_FALSE(stage.onPoints());
}

TEST(PointStageController, RefusesWhatItCannotRun)
{
  auto moments = [] { return makeController(configOf(FinalStage::None)); };
  EXPECT_THROW(PointStageController(nullptr, 0.01, moments()), Exception);
  EXPECT_THROW(PointStageController(moments(), 0.01, nullptr), Exception);
  for (double threshold : {0.0, -1.0, std::nan("")}) {
    EXPECT_THROW(PointStageController(moments(), threshold, moments()), Exception) << threshold;
  }
  // too few correspondences: the moment servo's own refusal, the last good state kept
  Stages s;
  const auto staged = makeController(configOf(FinalStage::Points));
  Correspondences three(s.far.begin(), s.far.begin() + 3);
  try {
    staged->computeControlLaw(three);
    ADD_FAILURE() << "no exception";
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::TooFewCorrespondences);
  }
}

// the final pose error of a closed loop whose reference positions carry a fixed error per point
double finalErrorWithBiasedReference(TwistController &controller, const SyntheticScene &scene, unsigned int seed)
{
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  std::mt19937 rng(seed);
  std::normal_distribution<double> bias(0.0, kReferenceError);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> bx(scene.size()), by(scene.size());
  for (std::size_t i = 0; i < scene.size(); ++i) {
    bx[i] = bias(rng);
    by[i] = bias(rng);
  }
  vpHomogeneousMatrix cMo = displacedPose(cdMo, 0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng), 10 * kDeg * u(rng),
                                          10 * kDeg * u(rng), 30 * kDeg * u(rng));
  controller.startRun();
  constexpr double kPeriod = 0.04;
  for (int k = 0; k < 250; ++k) {                         // about 75 are needed at 0.3 per iteration
    Correspondences c = scene.correspondences(cMo, cdMo); // keypoint i first, in the scene's order
    for (std::size_t i = 0; i < c.size(); ++i) {
      c[i].desired.x += bx[i];
      c[i].desired.y += by[i];
    }
    const vpColVector v = controller.computeControlLaw(c);
    cMo = vpExponentialMap::direct(v, kPeriod).inverse() * cMo;
  }
  const vpHomogeneousMatrix cdMc = cdMo * cMo.inverse();
  return cdMc.getTranslationVector().frobeniusNorm();
}

// the reason for the stage, measured: with a fixed error on every reference point the six moment features settle
// where those errors, weighed by each feature, cancel, point IBVS where the points fit best. On a point set off the
// optical axis, as the tabletop's matches spread unevenly over the goal and its neighbours, the loop ends nearer the
// goal with the stage (median of 20 starts: 0.46 against 0.76 mm when measured)
TEST(PointStageController, EndsNearerThanTheMomentsAloneOnAnUnevenSetWithReferenceErrors)
{
  SceneOptions options;
  options.count = 300;
  options.halfWidth = 0.15;
  options.halfHeight = 0.11;
  options.centreX = 0.08;
  options.relief = 0.02;
  const SyntheticScene scene(options);
  const auto moments = makeController(configOf(FinalStage::None));
  const auto staged = makeController(configOf(FinalStage::Points));
  std::vector<double> alone, withStage;
  for (unsigned int seed = 1; seed <= 20; ++seed) {
    alone.push_back(finalErrorWithBiasedReference(*moments, scene, seed));
    withStage.push_back(finalErrorWithBiasedReference(*staged, scene, seed));
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  EXPECT_LT(median(withStage), kNearerRatio * median(alone))
      << "median final error: moments alone " << 1e3 * median(alone) << " mm, with the stage "
      << 1e3 * median(withStage) << " mm";
  EXPECT_TRUE(dynamic_cast<const PointStageController &>(*staged).onPoints());
}

} // namespace
} // namespace siftvs::control
