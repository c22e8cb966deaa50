// Time per call of every homing method, and the PredSearchEDA-to-gradient time ratio that
// Schroeter & Newman 2008 reports as "more than factor 250".
//   ./hominglab_bench_homing
//   ./hominglab_bench_homing --benchmark_filter=Ratio
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "homing/goedeme_tracker.h"
#include "homing/registry.h"
#include "homing/synthetic.h"

namespace {

// n matches with bearings, elevations and 3D points all round (a panorama with depth),
// 20 % wrong correspondences and a little noise: every method has work to do.
hl::HomingInput benchInput(int n) {
  const auto lm = hl::randomLandmarks(n, {0, 0}, 5.0, 20.0, 0.0, 3.0, 1);
  hl::SyntheticOptions o;
  o.view.kind = hl::SyntheticView::Panorama;
  o.view.max_range = 100;
  o.view.bearing_sigma = o.view.elevation_sigma = hl::deg2rad(0.2);
  o.view.range_sigma_rel = 0.01;
  o.compass_sigma = hl::deg2rad(2);
  o.wrong_fraction = 0.2;
  const hl::Pose home{}, current{.x = -2.0, .y = 1.5, .heading = 0.6, .tilt = {}};
  return hl::makeSyntheticPair(lm, home, current, o).input;
}

void timeMethod(benchmark::State& state, const std::string& name) {
  const auto method = hl::makeMethod(name);
  const hl::HomingInput in = benchInput(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    hl::HomingVector v = method->compute(in);
    benchmark::DoNotOptimize(v.direction);
  }
  state.counters["matches"] = static_cast<double>(in.matches.size());
}

// Both methods on the same 25-landmark input (Schroeter & Newman's setting), alternated in one run.
void BM_PredSearchToGradientRatio(benchmark::State& state) {
  const auto pred = hl::makeMethod("predsearch");
  const auto grad = hl::makeMethod(state.range(0) == 0 ? "grad-aw" : "grad-nw");
  const hl::HomingInput in = benchInput(25);
  using Clock = std::chrono::steady_clock;
  double t_pred = 0, t_grad = 0;
  for (auto _ : state) {
    auto t0 = Clock::now();
    for (int k = 0; k < 10; ++k) benchmark::DoNotOptimize(grad->compute(in).direction);
    auto t1 = Clock::now();
    benchmark::DoNotOptimize(pred->compute(in).direction);
    auto t2 = Clock::now();
    t_grad += std::chrono::duration<double>(t1 - t0).count() / 10;
    t_pred += std::chrono::duration<double>(t2 - t1).count();
  }
  state.counters["predsearch_us"] = 1e6 * t_pred / static_cast<double>(state.iterations());
  state.counters["gradient_us"] = 1e6 * t_grad / static_cast<double>(state.iterations());
  state.counters["ratio"] = t_pred / t_grad;
}
BENCHMARK(BM_PredSearchToGradientRatio)->Arg(0)->Arg(1)->ArgName("nw")->Unit(benchmark::kMicrosecond);

// One update cycle of Goedemé et al.'s tracker (local map EKF + goal EKF) with n tracked features;
// Goedemé et al. 2005 reports 71 ms per cycle (and 0.44 ms for the structureless method) on 800 MHz.
void BM_GoedemeTrackerStep(benchmark::State& state) {
  const auto lm = hl::randomLandmarks(static_cast<int>(state.range(0)), {0, 0}, 5.0, 20.0, 0.0, 3.0, 1);
  hl::SyntheticOptions o;
  o.view.kind = hl::SyntheticView::Panorama;
  o.view.max_range = 100;
  o.view.points = false;
  o.view.bearing_sigma = o.view.elevation_sigma = hl::deg2rad(0.2);
  const hl::Pose home{}, start{.x = -2.0, .y = 1.5, .heading = 0.6, .tilt = {}};
  const hl::SyntheticPair pair = hl::makeSyntheticPair(lm, home, start, o);
  hl::SplitMixRng rng(2);
  const hl::Pose next{.x = -1.97, .y = 1.48, .heading = 0.6, .tilt = {}};
  const hl::TrackedFrame frame = hl::makeTrackedFrame(pair, lm, next, 0.1, 0.0, o.view, rng);
  hl::GoedemeTracker tracker;
  tracker.start(pair.input);
  for (auto _ : state) {
    state.PauseTiming();
    hl::GoedemeTracker t = tracker;  // the same cycle every time
    state.ResumeTiming();
    t.step(frame);
    benchmark::DoNotOptimize(t.current().direction);
  }
  state.counters["mapped"] = static_cast<double>(tracker.map().ids().size());
}
BENCHMARK(BM_GoedemeTrackerStep)->Arg(25)->Arg(100)->Arg(600)->ArgName("n")->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  for (const std::string& name : hl::methodNames())
    benchmark::RegisterBenchmark(("BM_Homing/" + name).c_str(), timeMethod, name)
        ->Arg(25)
        ->Arg(100)
        ->Arg(1000)
        ->ArgName("n")
        ->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
