// Render time at 320x240 and 640x480 (fast and quality settings, RGB and RGB + depth) and physics
// time of the Katana scene. Run: bench_sim [--benchmark_repetitions=5 ...].
#include <siftvs/sim/FreeCamera.h>
#include <siftvs/sim/KatanaArm.h>
#include <siftvs/sim/Model.h>
#include <siftvs/sim/Renderer.h>
#include <siftvs/sim/Scene.h>
#include <siftvs/sim/SceneSetup.h>

#include <benchmark/benchmark.h>

#include <vector>

namespace
{

using namespace siftvs::sim;

// Renders the Katana eye-in-hand view at the reference pose; args: width, height, quality, depth.
void BM_Render(benchmark::State &state)
{
  Model model(resolveScenePath("katana"));
  model.resetToKeyframe(names::kReferenceKey);
  RenderOptions options;
  options.width = static_cast<int>(state.range(0));
  options.height = static_cast<int>(state.range(1));
  options.quality = state.range(2) != 0;
  const bool withDepth = state.range(3) != 0;
  Renderer renderer(model.model(), options);
  const int cam = servoCameraId(model);
  std::vector<unsigned char> rgb(3 * static_cast<std::size_t>(options.width) * options.height);
  std::vector<float> depth(static_cast<std::size_t>(options.width) * options.height);
  for (auto _ : state) {
    renderer.render(model.data(), cam, rgb.data(), withDepth ? depth.data() : nullptr);
    benchmark::DoNotOptimize(rgb.data());
  }
  state.SetLabel(std::string(options.quality ? "quality" : "fast") + (withDepth ? ", rgb+depth" : ", rgb"));
}
BENCHMARK(BM_Render)
    ->ArgNames({"w", "h", "quality", "depth"})
    ->Args({320, 240, 0, 0})
    ->Args({320, 240, 0, 1})
    ->Args({320, 240, 1, 0})
    ->Args({640, 480, 0, 0})
    ->Args({640, 480, 0, 1})
    ->Args({640, 480, 1, 0})
    ->Unit(benchmark::kMillisecond);

// Creating a renderer (OSMesa context, mjr_makeContext with texture upload and mipmaps).
void BM_RendererCreate(benchmark::State &state)
{
  Model model(resolveScenePath("katana"));
  RenderOptions options;
  options.width = 320;
  options.height = 240;
  for (auto _ : state) {
    Renderer renderer(model.model(), options);
    benchmark::DoNotOptimize(&renderer);
  }
}
BENCHMARK(BM_RendererCreate)->Unit(benchmark::kMillisecond)->Iterations(5);

// One mj_step of the Katana scene (1 ms timestep, implicit integrator).
void BM_PhysicsStep(benchmark::State &state)
{
  Model model(resolveScenePath("katana"));
  model.resetToKeyframe(names::kReferenceKey);
  for (auto _ : state) {
    model.step(1);
  }
}
BENCHMARK(BM_PhysicsStep)->Unit(benchmark::kMicrosecond);

// One 40 ms Katana control period: Jacobian, damped least squares, 40 servo steps, mj_forward.
void BM_KatanaControlPeriod(benchmark::State &state)
{
  Model model(resolveScenePath("katana"));
  KatanaArm arm(model);
  arm.reset(names::kReferenceKey);
  vpColVector v(6);
  TwistResult result;
  int k = 0;
  for (auto _ : state) {
    // Small back-and-forth motion so that the arm stays near the reference.
    v[0] = (k++ / 25) % 2 == 0 ? 0.01 : -0.01;
    arm.applyCameraTwist(v, 0.04, result);
  }
}
BENCHMARK(BM_KatanaControlPeriod)->Unit(benchmark::kMicrosecond);

// One free-camera twist (exponential map, mocap update, mj_forward).
void BM_FreeCameraTwist(benchmark::State &state)
{
  Model model(resolveScenePath("free"));
  FreeCamera camera(model);
  vpColVector v(6);
  v[5] = 0.01;
  for (auto _ : state) {
    camera.applyTwist(v, 0.04);
  }
}
BENCHMARK(BM_FreeCameraTwist)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
