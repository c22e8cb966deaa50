// Render times of the standard simulated views in the lab world.
//   ./hominglab_bench_sim                      (all cores)
//   ./hominglab_bench_sim --benchmark_filter=Strip
#include <benchmark/benchmark.h>

#include "sim/render.h"
#include "sim/sensors.h"
#include "sim/views.h"
#include "sim/world.h"

namespace {

const hl::Pose kPose{.x = 0.3, .y = -0.4, .heading = 0.7, .tilt = {}};

void renderView(benchmark::State& state, const hl::ViewSpec& spec) {
  const hl::World lab = hl::makeWorld("lab", 1);
  hl::RenderOptions opt;
  opt.supersample = static_cast<int>(state.range(0));
  opt.threads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    hl::View v = hl::render(lab, spec, kPose, opt);
    benchmark::DoNotOptimize(v.image.data);
  }
  const cv::Size s = spec.imageSize();
  state.counters["Mpx/s"] = benchmark::Counter(
      static_cast<double>(s.area()) * static_cast<double>(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
}

void BM_RenderStrip5x320x240(benchmark::State& state) { renderView(state, hl::simStripSpec(320, 240)); }
void BM_RenderPanorama720x150(benchmark::State& state) { renderView(state, hl::simPanoramaSpec(720, 150)); }
void BM_RenderRgbd640x480(benchmark::State& state) { renderView(state, hl::simRgbdSpec(640, 480)); }

// Args: {supersample, threads}
BENCHMARK(BM_RenderStrip5x320x240)
    ->Args({2, 1})
    ->Args({2, 2})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RenderPanorama720x150)->Args({2, 1})->Args({2, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderRgbd640x480)->Args({2, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Sonar(benchmark::State& state) {
  const hl::World lab = hl::makeWorld("lab", 1);
  const hl::SonarConfig cfg = hl::SonarConfig::pioneer3at();
  hl::Rng rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(hl::simulateSonar(lab, kPose, cfg, {.sonar_sigma = 0.01}, rng));
}
BENCHMARK(BM_Sonar)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
