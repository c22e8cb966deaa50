// Time per call of every homing method, and the PredSearchEDA-to-gradient time ratio that
// Schroeter & Newman 2008 reports as "more than factor 250".
//   ./hominglab_bench_homing
//   ./hominglab_bench_homing --benchmark_filter=Ratio
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "homing/dense_update.h"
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
  hl::GoedemeTracker t = tracker;
  for (auto _ : state) {
    state.PauseTiming();
    t = tracker;  // the same cycle every time, into the same storage (no fresh pages timed)
    state.ResumeTiming();
    t.step(frame);
    benchmark::DoNotOptimize(t.current().direction);
  }
  state.counters["mapped"] = static_cast<double>(tracker.map().ids().size());
}
BENCHMARK(BM_GoedemeTrackerStep)->Arg(25)->Arg(100)->Arg(600)->ArgName("n")->Unit(benchmark::kMicrosecond);

// The EKF's dense update at the size of the omni-structure experiment (305 bearings, state
// 614): factor, gain and covariance downdate, each build (arg 0: Eigen's default, 1: AVX2).
void BM_EkfDenseUpdate(benchmark::State& state) {
  const long m = 305, n = 614;
  hl::SplitMixRng rng(3);
  Eigen::MatrixXd A(n, n), PHt(n, m);
  for (long i = 0; i < A.size(); ++i) A.data()[i] = rng.uniform(-1, 1);
  for (long i = 0; i < PHt.size(); ++i) PHt.data()[i] = rng.uniform(-1, 1);
  const Eigen::MatrixXd P0 = A * A.transpose() + Eigen::MatrixXd::Identity(n, n) * n;
  const Eigen::MatrixXd S0 = PHt.transpose() * PHt + Eigen::MatrixXd::Identity(m, m);
  const Eigen::VectorXd nu = Eigen::VectorXd::Ones(m);
  const auto u =
      hl::detail::denseUpdate(state.range(0) ? hl::detail::DenseKernel::Best : hl::detail::DenseKernel::Portable);
  Eigen::VectorXd out(n);
  double factor_ms = 0, gain_ms = 0, downdate_ms = 0;
  Eigen::MatrixXd S, P, W;
  for (auto _ : state) {
    state.PauseTiming();
    S = S0;  // into the same storage every time; downdate overwrites its P H^T
    P = P0;
    W = PHt;
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    u.factor(S.data(), m);
    const auto t1 = std::chrono::steady_clock::now();
    u.gain(S.data(), m, PHt.data(), n, nu.data(), out.data());
    const auto t2 = std::chrono::steady_clock::now();
    u.downdate(S.data(), m, W.data(), n, P.data());
    const auto t3 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(P.data());
    factor_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
    gain_ms += std::chrono::duration<double, std::milli>(t2 - t1).count();
    downdate_ms += std::chrono::duration<double, std::milli>(t3 - t2).count();
  }
  const auto iters = static_cast<double>(state.iterations());
  state.counters["factor_ms"] = factor_ms / iters;
  state.counters["gain_ms"] = gain_ms / iters;
  state.counters["downdate_ms"] = downdate_ms / iters;
  state.SetLabel(u.name);
}
BENCHMARK(BM_EkfDenseUpdate)->Arg(0)->Arg(1)->ArgName("best")->Unit(benchmark::kMillisecond);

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
