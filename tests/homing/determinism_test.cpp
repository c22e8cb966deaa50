// Same input, same output: fixed seeds, no global state, any number of threads.
#include <gtest/gtest.h>

#include <thread>

#include "homing/registry.h"
#include "homing_test_util.h"

namespace hl {
namespace {

TEST(Determinism, ConcurrentCallsGiveTheSameResultsAsSequentialOnes) {
  const auto lm = randomLandmarks(80, {0, 0}, 3, 15, 0, 3, 12);
  SyntheticOptions o;
  o.view.kind = SyntheticView::Panorama;
  o.view.bearing_sigma = o.view.elevation_sigma = deg2rad(0.5);
  o.view.range_sigma_rel = 0.02;
  o.wrong_fraction = 0.25;
  o.compass_sigma = deg2rad(3);
  std::vector<HomingInput> inputs;
  for (int k = 0; k < 6; ++k) {
    o.seed = static_cast<std::uint64_t>(k + 1);
    inputs.push_back(makeSyntheticPair(lm, test::pose(0, 0, 0), test::pose(-2 + k, 1.5 - 0.5 * k, 30.0 * k), o).input);
  }
  HomingOptions opts;
  opts.hsv.outlier_rejection = OutlierRejection::Ransac;
  opts.argyros.max_pairs = 500;  // force pair sampling
  for (const auto& name : methodNames()) {
    const auto m = makeMethod(name, opts);
    std::vector<HomingVector> seq;
    for (const auto& in : inputs) seq.push_back(m->compute(in));
    std::vector<HomingVector> par(inputs.size());
    std::vector<std::thread> threads;
    for (size_t k = 0; k < inputs.size(); ++k) threads.emplace_back([&, k] { par[k] = m->compute(inputs[k]); });
    for (auto& t : threads) t.join();
    for (size_t k = 0; k < inputs.size(); ++k) {
      EXPECT_EQ(seq[k].status, par[k].status) << name;
      EXPECT_EQ(seq[k].direction, par[k].direction) << name;  // bit-identical
      EXPECT_EQ(seq[k].distance, par[k].distance) << name;
      EXPECT_EQ(seq[k].heading_change, par[k].heading_change) << name;
      EXPECT_EQ(seq[k].flags, par[k].flags) << name;
    }
  }
}

}  // namespace
}  // namespace hl
