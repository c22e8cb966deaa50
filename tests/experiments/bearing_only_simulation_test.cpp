// the Schroeter & Newman landmark simulation: scenario layout, current inputs, and the fields of the
// methods with perfect data.
#include <gtest/gtest.h>

#include <cmath>

#include "eval/implied_target.h"
#include "experiments/bearing_only/bearing_only_simulation.h"
#include "geometry/angles.h"
#include "homing/registry.h"

namespace hl {
namespace {

TEST(BearingOnlySimulation, GridIsThePapers) {
  const GridLayout g = bearingOnlyGrid(BearingOnlySimOptions{});
  EXPECT_EQ(g.nx, 51);
  EXPECT_EQ(g.ny, 51);
  EXPECT_NEAR(g.origin.x(), -5.0, 1e-12);
  EXPECT_NEAR(g.position({25, 25}).norm(), 0.0, 1e-12);  // home is a cell
  EXPECT_NEAR(g.position({50, 50}).x(), 5.0, 1e-12);
  BearingOnlySimOptions bad;
  bad.wrong_fraction = 1.5;
  EXPECT_NE(bad.check().find("wrong_fraction"), std::string::npos);
  EXPECT_THROW(makeBearingOnlyScenario(bad, 1), std::invalid_argument);
  bad = BearingOnlySimOptions{};
  bad.grid_step = 0;
  EXPECT_NE(bad.check().find("grid_step"), std::string::npos);
  EXPECT_THROW(bearingOnlyGrid(bad), std::invalid_argument);
}

TEST(BearingOnlySimulation, ScenarioIsSeededAndFollowsTheLayout) {
  BearingOnlySimOptions o;
  o.wrong_fraction = 0.3;
  const BearingOnlyScenario a = makeBearingOnlyScenario(o, 11), b = makeBearingOnlyScenario(o, 11),
                            c = makeBearingOnlyScenario(o, 12);
  ASSERT_EQ(a.landmarks.size(), 25u);
  EXPECT_EQ(a.landmarks, b.landmarks);
  EXPECT_EQ(a.home.current_landmark, b.home.current_landmark);
  EXPECT_NE(a.landmarks, c.landmarks);
  double min_bearing = kPi, max_bearing = -kPi;
  for (const auto& l : a.landmarks) {
    const double d = l.head<2>().norm();
    EXPECT_GE(d, 5.0);
    EXPECT_LE(d, 20.0);
    min_bearing = std::min(min_bearing, std::atan2(l.y(), l.x()));
    max_bearing = std::max(max_bearing, std::atan2(l.y(), l.x()));
  }
  EXPECT_GT(max_bearing - min_bearing, kPi);    // spread around home, not in one sector
  ASSERT_EQ(a.home.input.matches.size(), 25u);  // no occlusion, no range limit
  int wrong = 0;
  for (size_t k = 0; k < a.home.wrong.size(); ++k) {
    if (!a.home.wrong[k]) {
      EXPECT_EQ(a.home.current_landmark[k], a.home.home_landmark[k]);
      continue;
    }
    ++wrong;
    EXPECT_NE(a.home.current_landmark[k], a.home.home_landmark[k]);
  }
  EXPECT_EQ(wrong, 8);  // round(0.3 * 25)
}

TEST(BearingOnlySimulation, InputHasTheCurrentBearingsOfTheMatchedLandmarks) {
  BearingOnlySimOptions o;
  o.landmarks = 10;
  o.wrong_fraction = 0.2;
  const BearingOnlyScenario s = makeBearingOnlyScenario(o, 5);
  SplitMixRng rng(3);
  HomingInput in;
  const Eigen::Vector2d p(1.4, -2.2);
  bearingOnlyInput(s, p, rng, in);
  ASSERT_EQ(in.matches.size(), 10u);
  EXPECT_DOUBLE_EQ(*in.current_compass, 0.0);  // no noise, true heading 0
  for (size_t k = 0; k < in.matches.size(); ++k) {
    const auto& l = s.landmarks[static_cast<size_t>(s.home.current_landmark[k])];
    EXPECT_NEAR(*in.matches[k].current.bearing, std::atan2(l.y() - p.y(), l.x() - p.x()), 1e-9);
    Pose pose;
    pose.x = p.x();
    pose.y = p.y();
    const auto seen = observe(l, pose, s.spec, s.view, nullptr);  // the generator's own bearing
    ASSERT_TRUE(seen.has_value());
    EXPECT_NEAR(*in.matches[k].current.bearing, *seen->bearing, 1e-12);
    EXPECT_NEAR(*in.matches[k].current.elevation, *seen->elevation, 1e-12);
    const auto& h = s.landmarks[static_cast<size_t>(s.home.home_landmark[k])];
    EXPECT_NEAR(*in.matches[k].home.bearing, std::atan2(h.y(), h.x()), 1e-9);
  }
  // Compass noise: a fresh reading per position, same stream -> same readings.
  o.compass_sigma = deg2rad(5);
  const BearingOnlyScenario noisy = makeBearingOnlyScenario(o, 5);
  SplitMixRng r1(9), r2(9);
  HomingInput a, b;
  bearingOnlyInput(noisy, p, r1, a);
  bearingOnlyInput(noisy, p, r2, b);
  EXPECT_EQ(*a.current_compass, *b.current_compass);
  const double first = *a.current_compass;
  bearingOnlyInput(noisy, p, r1, a);
  EXPECT_NE(*a.current_compass, first);
  EXPECT_EQ(*a.home_compass, *noisy.home.input.home_compass);  // the home snapshot's, once
}

TEST(BearingOnlySimulation, PerfectDataGivesNearIdealFieldsThatLeadHome) {
  const std::vector<std::string> names = {"alv", "grad-aw", "grad-nw", "grad-kw"};
  std::vector<std::unique_ptr<HomingMethod>> methods;
  std::vector<const HomingMethod*> ptrs;
  for (const auto& n : names) {
    methods.push_back(makeMethod(n));
    ptrs.push_back(methods.back().get());
  }
  BearingOnlySimOptions o;
  o.grid_step = 0.5;  // 21 x 21 cells keep the test fast; the field is the same function
  ImpliedTargetOptions every_2m;
  every_2m.start_stride = 4;
  std::vector<double> diff(names.size(), 0.0), farthest(names.size(), 0.0);
  const int layouts = 8;
  for (int t = 0; t < layouts; ++t) {
    const BearingOnlyScenario s = makeBearingOnlyScenario(o, 100 + static_cast<std::uint64_t>(t));
    const VectorField ideal = idealField(s.grid, {0, 0});
    const auto fields = computeFields(s, ptrs, 7);
    for (size_t m = 0; m < names.size(); ++m) {
      diff[m] += rad2deg(*fieldDifference(fields[m], ideal)) / layouts;
      // Without errors the bearings match only at home: every field's sink is home.
      const auto target = impliedTarget(fields[m], {0, 0}, every_2m);
      ASSERT_TRUE(target.has_value());
      farthest[m] = std::max(farthest[m], target->distance);
      EXPECT_LT(target->distance, 0.01) << names[m] << " layout " << t;  // measured: 0.5 mm
    }
  }
  for (size_t m = 0; m < names.size(); ++m) {
    std::printf("[ measured ] perfect data, %s: %.2f deg from the ideal field, target at most %.4f m from home\n",
                names[m].c_str(), diff[m], farthest[m]);
  }
  // The equal distance bias only ("well below 90 degrees"). Measured (this test): alv 4.81,
  // grad-aw 5.87, grad-nw 7.78, grad-kw 6.37 degrees; the bounds allow 10 % more.
  const std::vector<double> measured = {4.81, 5.87, 7.78, 6.37};
  for (size_t m = 0; m < names.size(); ++m) {
    EXPECT_LT(diff[m], 1.1 * measured[m]) << names[m];
  }
}

TEST(BearingOnlySimulation, MethodsComputedTogetherSeeTheSameInputs) {
  auto alv = makeMethod("alv"), nw = makeMethod("grad-nw");
  BearingOnlySimOptions o;
  o.grid_step = 1.0;
  o.compass_sigma = deg2rad(8);
  o.wrong_fraction = 0.2;
  const BearingOnlyScenario s = makeBearingOnlyScenario(o, 21);
  FieldTimes times;
  const auto both = computeFields(s, {alv.get(), nw.get()}, 4, &times);
  const auto only_nw = computeFields(s, {nw.get()}, 4);
  EXPECT_EQ(both[1].direction, only_nw[0].direction);
  EXPECT_EQ(times.evaluations, 11 * 11 - 1);
  EXPECT_EQ(times.seconds.size(), 2u);
  const auto other_seed = computeFields(s, {nw.get()}, 5);
  EXPECT_NE(other_seed[0].direction, only_nw[0].direction);  // the compass readings differ
  CancelFlag stop{true};
  EXPECT_THROW(computeFields(s, {nw.get()}, 4, nullptr, JobContext(&stop, {})), Cancelled);
}

}  // namespace
}  // namespace hl
