// The per-iteration paths allocate nothing once warm, counting both operator new and malloc (ViSP's
// vectors use malloc): AlignedCorrespondences::build, every feature's buildFrom and
// MomentServo::computeControlLaw, for a set of the same or a smaller size.
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include <siftvs/MomentServo.h>
#include <siftvs/control/RunScore.h>
#include <siftvs/control/ServoLoop.h>
#include <siftvs/synthetic/SyntheticScene.h>

namespace
{

std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

} // namespace

#if !defined(__SANITIZE_ADDRESS__)
// glibc's own allocator entry points, which the replacements below forward to
extern "C" void *__libc_malloc(std::size_t size);
extern "C" void *__libc_calloc(std::size_t count, std::size_t size);
extern "C" void *__libc_realloc(void *p, std::size_t size);
extern "C" void *__libc_memalign(std::size_t alignment, std::size_t size);
extern "C" void __libc_free(void *p);

// counting replacements of the C allocation functions (this test binary only): ViSP's vectors and
// matrices allocate with malloc/realloc, the standard containers through operator new -> malloc
extern "C" void *malloc(std::size_t size)
{
  if (g_counting) {
    ++g_allocations;
  }
  return __libc_malloc(size);
}
extern "C" void *calloc(std::size_t count, std::size_t size)
{
  if (g_counting) {
    ++g_allocations;
  }
  return __libc_calloc(count, size);
}
extern "C" void *realloc(void *p, std::size_t size)
{
  if (g_counting) {
    ++g_allocations;
  }
  return __libc_realloc(p, size);
}
extern "C" int posix_memalign(void **out, std::size_t alignment, std::size_t size)
{
  if (g_counting) {
    ++g_allocations;
  }
  *out = __libc_memalign(alignment, size);
  return *out != nullptr ? 0 : ENOMEM;
}
extern "C" void *aligned_alloc(std::size_t alignment, std::size_t size)
{
  if (g_counting) {
    ++g_allocations;
  }
  return __libc_memalign(alignment, size);
}
extern "C" void free(void *p) { __libc_free(p); }
constexpr bool kCountsMalloc = true;
#else
// AddressSanitizer owns malloc: only operator new is counted there
constexpr bool kCountsMalloc = false;
#endif

// operator new through malloc (counted there), or counted here under AddressSanitizer
void *operator new(std::size_t size)
{
  if (!kCountsMalloc && g_counting) {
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
using namespace siftvs::synthetic;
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
  // the robust variants too: outlier rejection and the scale-ratio depth plane
  MomentServo robust(Scheme::Decoupled6Dof);
  robust.setOutlierRejection(true);
  robust.setDepthMode(DepthMode::ScalePlane);
  for (int k = 0; k < 4; ++k) {
    robust.computeControlLaw(big);
  }
  EXPECT_EQ(allocationsOf([&] { robust.computeControlLaw(big); }), 0);
  EXPECT_EQ(allocationsOf([&] { robust.computeControlLaw(small); }), 0);
  AlignedCorrespondences aligned;
  aligned.build(big, PlaneDepth::constant(0.3));
  EXPECT_EQ(allocationsOf([&] { aligned.build(small, PlaneDepth::constant(0.3)); }), 0);
  FeatureWeightedCentroid c(Weighting::Decoupled6Dof), cStar(Weighting::Decoupled6Dof);
  FeatureLineDistortion d, dStar;
  FeatureMeanScale z, zStar, spread(ScaleMode::Spread), spreadStar(ScaleMode::Spread);
  FeatureMeanOrientation g, gStar;
  for (int k = 0; k < 2; ++k) {
    c.buildFrom(aligned, cStar);
    d.buildFrom(aligned, dStar);
    z.buildFrom(aligned, zStar);
    spread.buildFrom(aligned, spreadStar);
    g.buildFrom(aligned, gStar);
  }
  EXPECT_EQ(allocationsOf([&] { c.buildFrom(aligned, cStar); }), 0);
  EXPECT_EQ(allocationsOf([&] { d.buildFrom(aligned, dStar); }), 0);
  EXPECT_EQ(allocationsOf([&] { z.buildFrom(aligned, zStar); }), 0);
  EXPECT_EQ(allocationsOf([&] { spread.buildFrom(aligned, spreadStar); }), 0);
  EXPECT_EQ(allocationsOf([&] { g.buildFrom(aligned, gStar); }), 0);
  // the counter works: a vector allocates, and so does a ViSP vector (malloc)
  EXPECT_GT(allocationsOf([] { std::vector<int> v(10); }), 0);
  if (kCountsMalloc) {
    EXPECT_GT(allocationsOf([] { vpColVector v(10); }), 0);
  }
}

// parts that allocate nothing per call, so that what the loop itself allocates can be counted
class QuietObserver : public control::Observer
{
public:
  void observe(Correspondences &out) override { out.assign(20, Correspondence{}); }
  const control::ObservationStats &lastStats() const override { return m_stats; }

private:
  control::ObservationStats m_stats;
};

class QuietController : public control::TwistController
{
public:
  const vpColVector &computeControlLaw(const Correspondences &) override { return m_twist; }
  const vpColVector &error() const override { return m_error; }
  std::vector<std::string> featureNames() const override { return {}; }
  control::ControllerTimings lastTimings() const override { return {}; }
  double gain() const override { return 1.0; }

private:
  vpColVector m_twist = vpColVector(6, 0.01);
  vpColVector m_error = vpColVector(4, 0.1);
};

class QuietRobot : public control::Robot
{
public:
  control::RobotStatus applyTwist(const vpColVector &, double) override { return {}; }
  vpHomogeneousMatrix pose() const override { return m_wMc; }
  control::RobotStatus moveTo(const vpHomogeneousMatrix &) override { return {}; }
  void stop() override {}

private:
  vpHomogeneousMatrix m_wMc;
};

TEST(Allocations, TheServoLoopAllocatesNothingPerIteration)
{
  // a run of 40 iterations allocates exactly as much as one of 10: set-up and reporting only
  QuietObserver observer;
  QuietController controller;
  QuietRobot robot;
  control::RunScorer scorer;
  const auto allocationsForIterations = [&](int iterations) {
    control::LoopOptions options;
    options.maxIterations = iterations;
    control::ServoLoop loop(observer, controller, robot, options);
    loop.addListener(scorer);
    return allocationsOf([&] { loop.run(); });
  };
  allocationsForIterations(40); // warm: the correspondence buffer and the scorer's storage
  EXPECT_EQ(allocationsForIterations(40), allocationsForIterations(10));
}

} // namespace
} // namespace siftvs
