// The per-iteration paths allocate nothing once warm: AlignedCorrespondences::build, every
// feature's buildFrom and MomentServo::computeControlLaw (apart from the vpColVector it returns,
// which ViSP allocates with malloc, not operator new), for a set of the same or a smaller size.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include <siftvs/MomentServo.h>
#include <siftvs/SyntheticScene.h>

namespace
{

std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

} // namespace

// counting replacements of the global allocation functions (this test binary only)
void *operator new(std::size_t size)
{
  if (g_counting) {
    ++g_allocations;
  }
  if (void *p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}
void operator delete(void *p) noexcept { std::free(p); }
void operator delete(void *p, std::size_t) noexcept { std::free(p); }

namespace siftvs
{
namespace
{

// operator-new calls made by f
template <typename F>
long allocationsOf(F &&f)
{
  g_allocations = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_allocations;
}

TEST(Allocations, WarmIterationsAllocateNothing)
{
  SceneOptions options;
  options.count = 300;
  const SyntheticScene scene(options);
  const vpHomogeneousMatrix cdMo = frontoParallelPose(0.3);
  const Correspondences big = scene.correspondences(displacedPose(cdMo, 0.02, -0.01, 0.03, 0.05, -0.05, 0.3), cdMo);
  const Correspondences small(big.begin(), big.begin() + 120);
  for (Scheme scheme : {Scheme::Decoupled4Dof, Scheme::Decoupled6Dof, Scheme::Coupled6Dof}) {
    MomentServo servo(scheme);
    for (int k = 0; k < 4; ++k) { // warm-up: two feature sets, each with a scratch centroid to swap with
      servo.computeControlLaw(big);
    }
    EXPECT_EQ(allocationsOf([&] { servo.computeControlLaw(big); }), 0) << "scheme " << static_cast<int>(scheme);
    EXPECT_EQ(allocationsOf([&] { servo.computeControlLaw(small); }), 0) << "scheme " << static_cast<int>(scheme);
  }
  AlignedCorrespondences aligned;
  aligned.build(big, PlaneDepth::constant(0.3));
  EXPECT_EQ(allocationsOf([&] { aligned.build(small, PlaneDepth::constant(0.3)); }), 0);
  FeatureWeightedCentroid c(Weighting::Decoupled6Dof), cStar(Weighting::Decoupled6Dof);
  FeatureLineDistortion d, dStar;
  FeatureMeanScale z, zStar;
  FeatureMeanOrientation g, gStar;
  for (int k = 0; k < 2; ++k) {
    c.buildFrom(aligned, cStar);
    d.buildFrom(aligned, dStar);
    z.buildFrom(aligned, zStar);
    g.buildFrom(aligned, gStar);
  }
  EXPECT_EQ(allocationsOf([&] { c.buildFrom(aligned, cStar); }), 0);
  EXPECT_EQ(allocationsOf([&] { d.buildFrom(aligned, dStar); }), 0);
  EXPECT_EQ(allocationsOf([&] { z.buildFrom(aligned, zStar); }), 0);
  EXPECT_EQ(allocationsOf([&] { g.buildFrom(aligned, gStar); }), 0);
  // the counter works: a vector allocates
  EXPECT_GT(allocationsOf([] { std::vector<int> v(10); }), 0);
}

} // namespace
} // namespace siftvs
