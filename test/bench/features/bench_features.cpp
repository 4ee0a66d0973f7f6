// Cost of one servo iteration: all features + interaction matrix + control law (MomentServo),
// beside ViSP's point-feature IBVS (one vpFeaturePoint per correspondence in a vpServo task) on
// the same correspondences, n = 50, 200, 1000, 3000, 5000; the line-distortion feature alone
// for k = 4, 8, 16, 32 pairs per keypoint and all pairs; and its pair loop alone with each kernel
// (portable and, where the CPU has it, AVX2 + FMA), so one run gives their ratio.
#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpServo.h>

#include <siftvs/FeatureLineDistortion.h>
#include <siftvs/MomentServo.h>
#include <siftvs/synthetic/SyntheticScene.h>

#include "FeatureAccess.h"
#include "LineDistortionPairSelection.h"
#include "LineDistortionPairs.h"


namespace
{

// correspondences of n keypoints from a displaced 6DOF pose
siftvs::Correspondences makeCorrespondences(std::size_t n)
{
  siftvs::synthetic::SceneOptions options;
  options.count = n;
  const siftvs::synthetic::SyntheticScene scene(options);
  const vpHomogeneousMatrix cdMo = siftvs::synthetic::frontoParallelPose(0.3);
  return scene.correspondences(siftvs::synthetic::displacedPose(cdMo, 0.02, -0.01, 0.03, 0.1, -0.05, 0.4), cdMo);
}

// MomentServo for a scheme: de-rotation, weights, line distortion (6DOF), L, twist
void BM_MomentServo(benchmark::State &state, siftvs::Scheme scheme)
{
  const siftvs::Correspondences c = makeCorrespondences(static_cast<std::size_t>(state.range(0)));
  siftvs::MomentServo servo(scheme);
  servo.setDesiredDepth(0.3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(servo.computeControlLaw(c));
  }
  state.SetComplexityN(state.range(0));
}

// ViSP IBVS baseline: n point features, L of 2n x 6, pseudo-inverse, twist
void BM_VispPointIbvs(benchmark::State &state)
{
  const siftvs::Correspondences c = makeCorrespondences(static_cast<std::size_t>(state.range(0)));
  std::vector<vpFeaturePoint> s(c.size()), sStar(c.size());
  vpServo task;
  task.setServo(vpServo::EYEINHAND_CAMERA);
  task.setInteractionMatrixType(vpServo::CURRENT);
  task.setLambda(0.5);
  for (std::size_t i = 0; i < c.size(); ++i) {
    sStar[i].buildFrom(c[i].desired.x, c[i].desired.y, 0.3);
    task.addFeature(s[i], sStar[i]);
  }
  for (auto _ : state) {
    for (std::size_t i = 0; i < c.size(); ++i) { // the per-iteration update a user would do
      s[i].buildFrom(c[i].current.x, c[i].current.y, 0.3);
    }
    benchmark::DoNotOptimize(task.computeControlLaw());
  }
  state.SetComplexityN(state.range(0));
}

// FeatureLineDistortion::buildFrom alone (pair selection, pair sums, rows) on prepared
// correspondences, k pairs per keypoint (0: all pairs)
void BM_LineDistortion(benchmark::State &state)
{
  const siftvs::Correspondences c = makeCorrespondences(static_cast<std::size_t>(state.range(0)));
  siftvs::AlignedCorrespondences aligned;
  aligned.build(c, siftvs::PlaneDepth::constant(0.3));
  siftvs::FeatureLineDistortion s, sStar;
  s.setPairsPerKeypoint(static_cast<std::size_t>(state.range(1)));
  for (auto _ : state) {
    s.buildFrom(aligned, sStar);
    benchmark::DoNotOptimize(s.get_alpha());
  }
  state.counters["pairs"] = static_cast<double>(siftvs::lineDistortionPairs(s).pairCount());
  state.SetComplexityN(state.range(0));
}

// LineDistortionPairSelection::select alone (hash, sort, ring), k = 16
void BM_LineDistortionPairSelection(benchmark::State &state)
{
  const siftvs::Correspondences c = makeCorrespondences(static_cast<std::size_t>(state.range(0)));
  siftvs::LineDistortionPairSelection selection;
  for (auto _ : state) {
    selection.select(c, 16);
    benchmark::DoNotOptimize(selection.order().data());
  }
  state.SetComplexityN(state.range(0));
}

// The pair loop alone (detail::accumulatePairs*), as LineDistortionMoments runs it: a ring of n random
// points with k pairs per keypoint (the arrays extended by k wrapped copies), or all pairs (k = 0);
// the gradients are zeroed every iteration, as compute() does
void BM_LineDistortionPairs(benchmark::State &state, bool avx2)
{
  if (avx2 && !siftvs::detail::haveAvx2Fma()) {
    state.SkipWithError("no AVX2 + FMA on this CPU");
    return;
  }
  const long n = static_cast<long>(state.range(0)), k = static_cast<long>(state.range(1));
  const long count = k == 0 ? n : n + k, band = k == 0 ? n : k;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  std::vector<double> p(4 * static_cast<std::size_t>(count)), g(6 * static_cast<std::size_t>(count));
  for (long i = 0; i < 4 * n; ++i) {
    p[static_cast<std::size_t>(i)] = u(rng);
  }
  double *px = p.data(), *py = px + count, *qx = py + count, *qy = qx + count;
  for (long i = n; i < count; ++i) { // the wrapped copies
    px[i] = px[i - n];
    py[i] = py[i - n];
    qx[i] = qx[i - n];
    qy[i] = qy[i - n];
  }
  double *g0 = g.data();
  const siftvs::detail::PairGradients gradients{
      g0, g0 + count, g0 + 2 * count, g0 + 3 * count, g0 + 4 * count, g0 + 5 * count};
  const auto kernel = avx2 ? siftvs::detail::accumulatePairsAvx2 : siftvs::detail::accumulatePairsPortable;
  siftvs::detail::PairSums sums;
  for (auto _ : state) {
    std::fill(g.begin(), g.end(), 0.0);
    kernel(n, count, band, px, py, qx, qy, gradients, sums);
    benchmark::DoNotOptimize(sums);
    benchmark::ClobberMemory();
  }
  const double pairs = k == 0 ? 0.5 * static_cast<double>(n) * static_cast<double>(n - 1) : static_cast<double>(n * k);
  state.counters["pairs"] = pairs;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(pairs));
}

// the sizes of the MomentServo and ViSP benchmarks
void servoSizes(benchmark::internal::Benchmark *b)
{
  for (int n : {50, 200, 1000, 3000, 5000}) {
    b->Arg(n);
  }
  b->Unit(benchmark::kMicrosecond);
}

BENCHMARK_CAPTURE(BM_MomentServo, Decoupled4Dof, siftvs::Scheme::Decoupled4Dof)->Apply(servoSizes);
BENCHMARK_CAPTURE(BM_MomentServo, Decoupled6Dof, siftvs::Scheme::Decoupled6Dof)->Apply(servoSizes);
BENCHMARK_CAPTURE(BM_MomentServo, Coupled6Dof, siftvs::Scheme::Coupled6Dof)->Apply(servoSizes);
BENCHMARK(BM_VispPointIbvs)->Apply(servoSizes);
BENCHMARK(BM_LineDistortionPairSelection)->Arg(1000)->Arg(5000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LineDistortion)
    ->ArgsProduct({{1000, 5000}, {4, 8, 16, 32}})
    ->Args({1000, 0})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LineDistortionPairs, Portable, false)
    ->Args({1000, 16})
    ->Args({5000, 16})
    ->Args({1000, 0})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LineDistortionPairs, Avx2, true)
    ->Args({1000, 16})
    ->Args({5000, 16})
    ->Args({1000, 0})
    ->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
