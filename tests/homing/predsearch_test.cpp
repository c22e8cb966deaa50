// PredSearchEDA's bearing prediction from atan's series (and its atan2 fall-back for large
// delta / D) against the plain form Schroeter & Newman 2008 describe: one atan2 per landmark and
// candidate direction.
#include <gtest/gtest.h>

#include <cmath>

#include "homing/compass_bearings.h"
#include "homing/predsearch.h"
#include "homing_test_util.h"

namespace hl {
namespace {

// The search as written before the series: the direction of least cost, or nullopt if flat.
double plainSearch(const CompassBearings& b, const PredSearchOptions& o) {
  const int steps = std::max(1, static_cast<int>(std::lround(kTwoPi / o.search_step)));
  const double step = kTwoPi / steps;
  double best_cost = 0, best_phi = 0;
  for (int k = 0; k < steps; ++k) {
    const double phi = k * step, dx = o.delta * std::cos(phi), dy = o.delta * std::sin(phi);
    double cost = 0;
    for (size_t i = 0; i < b.target.size(); ++i) {
      const double lx = o.distance * std::cos(b.current[i]), ly = o.distance * std::sin(b.current[i]);
      const double e = wrap(std::atan2(ly - dy, lx - dx) - b.target[i]);
      cost += o.cost == PredSearchCost::Squared ? e * e : std::abs(e);
    }
    if (k == 0 || cost < best_cost) {
      best_cost = cost;
      best_phi = phi;
    }
  }
  return best_phi;
}

TEST(PredSearch, SeriesPredictionChoosesTheDirectionOfThePlainAtan2Search) {
  // delta / D = 0.02 (the default: 6 series terms), 0.1 (12 terms) and 0.5 (atan2 again).
  int compared = 0;
  for (double delta : {0.2, 1.0, 5.0}) {
    for (PredSearchCost cost : {PredSearchCost::Squared, PredSearchCost::Absolute}) {
      PredSearchOptions o;
      o.delta = delta;
      o.cost = cost;
      const PredSearchMethod method(o);
      for (int t = 0; t < 60; ++t) {
        SplitMixRng rng(SplitMixRng::mix(16, static_cast<std::uint64_t>(t)));
        const auto lm = randomLandmarks(25, {0, 0}, 5.0, 20.0, 0.0, 3.0, rng.next());
        SyntheticOptions so;
        so.view.kind = SyntheticView::Panorama;
        so.view.points = false;
        so.compass_sigma = deg2rad(2.0);
        so.wrong_fraction = 0.2;
        so.seed = rng.next();
        const Pose cur = test::pose(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-180, 180));
        const auto p = makeSyntheticPair(lm, test::pose(0, 0, 0), cur, so);
        std::string why;
        const auto b = compassBearings(p.input, &why);
        ASSERT_TRUE(b) << why;
        const HomingVector v = method.compute(p.input);
        if (!v.ok()) continue;  // within delta of home: nothing to compare
        const HomingVector plain = compassResult(plainSearch(*b, o), *b, p.input.matches.size());
        EXPECT_EQ(v.direction, plain.direction) << "delta " << delta << ", trial " << t;
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 320);  // measured 331 of 360: the rest are degenerate (no move beats staying)
}

}  // namespace
}  // namespace hl
