// Whole-image methods: MinWarping per pair at 288 x 48 and 720 x 150 (the sizes its authors
// and BoB's databases use), beside the RIDF and one plain image difference (the floor: every
// method reads both images at least once). Run: ./hominglab_bench_holistic
#include <benchmark/benchmark.h>

#include "holistic/image_difference.h"
#include "holistic/min_warping.h"
#include "sim/render.h"
#include "sim/views.h"
#include "sim/world.h"

namespace {

struct Pair {
  hl::HolisticImage home, current;
};

Pair pairOf(int width, int height) {
  const hl::World w = hl::makeWorld("room-grid");
  const hl::ViewSpec spec = hl::simPanoramaSpec(width, height);
  return {hl::preparePanorama(hl::render(w, spec, {.x = 0.2, .y = 0.1})),
          hl::preparePanorama(hl::render(w, spec, {.x = -0.4, .y = 0.6, .heading = 1.0}))};
}

const Pair& pair(int width) {
  static const Pair small = pairOf(288, 48), large = pairOf(720, 150);
  return width == 288 ? small : large;
}

// args: width, search steps (both parameters), threads
void BM_MinWarping(benchmark::State& state) {
  const Pair& p = pair(static_cast<int>(state.range(0)));
  const int steps = static_cast<int>(state.range(1));
  const hl::MinWarpingSearch s{
      .direction_steps = steps, .compass_steps = steps, .threads = static_cast<int>(state.range(2))};
  for (auto _ : state) benchmark::DoNotOptimize(hl::minWarping(p.home, p.current, s));
}
BENCHMARK(BM_MinWarping)
    ->Args({288, 96, 1})
    ->Args({288, 96, 2})
    ->Args({288, 288, 2})
    ->Args({720, 120, 1})
    ->Args({720, 120, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_Ridf(benchmark::State& state) {
  const Pair& p = pair(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(hl::rotationalIdf(p.home, p.current, hl::IdfMetric::Rms));
}
BENCHMARK(BM_Ridf)->Arg(288)->Arg(720)->Unit(benchmark::kMillisecond);

void BM_ImageDifferenceFloor(benchmark::State& state) {
  const Pair& p = pair(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(hl::imageDifference(p.home.pixels, p.current.pixels, hl::IdfMetric::Rms));
}
BENCHMARK(BM_ImageDifferenceFloor)->Arg(288)->Arg(720)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
