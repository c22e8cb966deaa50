// RHSV (Fang & Lyons 2018 sections 3.2-3.3): tilt compensation (level and the printed eq. 6), the
// near-feature filter and its schedule, and the sonar-avoiding travel heading.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "homing/hsv.h"
#include "homing/rhsv.h"
#include "homing_test_util.h"

namespace hl {
namespace {

using test::pose;

HsvOptions tight() {
  HsvOptions o;
  o.tol = deg2rad(0.5);
  o.dtol = 0.01;
  return o;
}

// Algorithm 1/2 motion loop; home may be tilted, the current views are level.
Pose runLoop(const HomingMethod& m, const HsvOptions& ho, const std::vector<Eigen::Vector3d>& lm, const Pose& home,
             Pose cur) {
  std::optional<double> prev;
  for (int step = 0; step < 60; ++step) {
    auto p = makeSyntheticPair(lm, home, cur, {});
    p.input.step = step;
    p.input.previous_distance = prev;
    const HomingVector v = m.compute(p.input);
    if (!v.ok() || shouldStop(v, ho)) break;
    cur = test::applyHsvMotion(cur, hsvMotion(v, ho));
    prev = v.distance;
  }
  return cur;
}

TEST(Rhsv, LevelTiltModelRecoversA20DegreeRolledHomeWhereHsvDoesNot) {
  const auto lm = test::labLandmarks(25, 11);
  const Pose level_home = pose(0, 0, 0), rolled_home = pose(0, 0, 0, 20, 0);  // Fang & Lyons 2018 section 4.1
  const HsvMethod hsv;
  RhsvOptions ro;
  ro.near_filter = false;  // tilt only
  const RhsvMethod rhsv(ro);
  SplitMixRng rng(8);
  double hsv_bias = 0, rhsv_bias = 0;
  const int n = 40;
  for (int t = 0; t < n; ++t) {
    const Pose cur = pose(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-45, 45));
    // The rolled camera sees a slightly different set of landmarks: compare on the common ones.
    HomingInput rolled = makeSyntheticPair(lm, rolled_home, cur, {}).input;
    HomingInput level = makeSyntheticPair(lm, level_home, cur, {}).input;
    auto keepCommon = [](HomingInput& a, const HomingInput& b) {
      std::erase_if(a.matches, [&](const Correspondence& m) {
        return std::none_of(b.matches.begin(), b.matches.end(), [&](auto& o) { return o.index == m.index; });
      });
    };
    keepCommon(rolled, level);
    keepCommon(level, rolled);
    ASSERT_EQ(level.matches.size(), rolled.matches.size());
    const HomingVector ref = hsv.compute(level);
    const HomingVector h = hsv.compute(rolled), r = rhsv.compute(rolled);
    ASSERT_TRUE(ref.ok() && h.ok() && r.ok());
    // RHSV on the rolled home equals HSV on the level home (same landmarks).
    EXPECT_NEAR(*r.heading_change, *ref.heading_change, 1e-9);
    EXPECT_NEAR(*r.distance, *ref.distance, 1e-9);
    hsv_bias += test::angleErrorDeg(*h.heading_change, *ref.heading_change) / n;
    rhsv_bias += test::angleErrorDeg(*r.heading_change, *ref.heading_change) / n;
  }
  // Playback with tight tolerances from starts where HSV converges (home ahead or behind).
  double err[3] = {0, 0, 0}, herr[3] = {0, 0, 0};
  const Pose starts[] = {pose(-2, 0, 25), pose(1.8, 0, -40), pose(-1.2, 0, 50), pose(1.0, 0, 10)};
  const HsvMethod hsv_t(tight());
  RhsvOptions rt = ro;
  rt.hsv = tight();
  const RhsvMethod rhsv_t(rt);
  for (const Pose& s : starts) {
    const Pose ends[3] = {runLoop(hsv_t, tight(), lm, level_home, s), runLoop(hsv_t, tight(), lm, rolled_home, s),
                          runLoop(rhsv_t, tight(), lm, rolled_home, s)};
    for (int k = 0; k < 3; ++k) {
      err[k] += test::positionError(ends[k], level_home) / 4;
      herr[k] += test::angleErrorDeg(ends[k].heading, 0.0) / 4;
    }
  }
  std::printf("[ measured ] 20 deg rolled home, heading-change bias vs level home: HSV %.2f deg, RHSV %.2g deg\n",
              hsv_bias, rhsv_bias);
  std::printf(
      "[ measured ] playback (tight tolerances), mean final error: HSV level %.3f m %.2f deg, "
      "HSV rolled %.3f m %.2f deg, RHSV rolled %.3f m %.2f deg\n",
      err[0], herr[0], err[1], herr[1], err[2], herr[2]);
  EXPECT_GT(hsv_bias, 1.0);
  EXPECT_LT(rhsv_bias, 1e-6);
  EXPECT_GT(herr[1], 1.0);  // HSV settles on a biased heading
  EXPECT_LT(herr[2], 0.5);  // RHSV as if the home were level (up to the landmarks the roll hides)
  EXPECT_LT(err[2], err[0] + 0.05);
}

TEST(Rhsv, PaperEq6MatchesLevelForRollButTurnsPitchIntoAHeadingError) {
  const auto lm = test::labLandmarks(25, 11);
  RhsvOptions level, eq6;
  level.near_filter = eq6.near_filter = false;
  eq6.tilt_model = TiltModel::PaperEq6;
  // At the home position the correct answer is a = 0.
  const auto rolled = makeSyntheticPair(lm, pose(0, 0, 0, 20, 0), pose(0, 0, 0), {}).input;
  EXPECT_NEAR(*RhsvMethod(level).compute(rolled).heading_change, 0.0, 1e-9);
  EXPECT_NEAR(*RhsvMethod(eq6).compute(rolled).heading_change, 0.0, 1e-9);  // RP(a, 0) = Rx(a): roll is right
  const auto pitched = makeSyntheticPair(lm, pose(0, 0, 0, 0, 10), pose(0, 0, 0), {}).input;
  const double a_level = rad2deg(*RhsvMethod(level).compute(pitched).heading_change);
  const double a_eq6 = rad2deg(*RhsvMethod(eq6).compute(pitched).heading_change);
  const double a_hsv = rad2deg(*HsvMethod().compute(pitched).heading_change);
  std::printf("[ measured ] home pitched 10 deg, a at home: level %.3f, paper-eq6 %.3f, HSV %.3f deg\n", a_level, a_eq6,
              a_hsv);
  EXPECT_NEAR(a_level, 0.0, 1e-9);
  EXPECT_NEAR(std::abs(a_eq6), 10.0, 0.5);  // eq. 6's beta turns about the vertical: a spurious rotation
  EXPECT_EQ(paperRP(0.2, 0.3).isApprox(rotX(0.2) * rotZ(0.3), 1e-12), true);
}

TEST(Rhsv, NearFeatureFilterRemovesMatchesOnANearObstacle) {
  // An obstacle 0.6 - 1.2 m ahead of the current robot occludes part of the scene; its features
  // steal 30 % of the home features' matches (Fang & Lyons 2018 section 3.3).
  const auto lm = test::labLandmarks(25, 11);
  auto p = makeSyntheticPair(lm, pose(0, 0, 0), pose(-1.5, 0.2, 15), {});
  HomingInput clean = p.input;
  clean.matches.clear();
  SplitMixRng rng(3);
  std::vector<bool> on_obstacle(p.input.matches.size(), false);
  for (size_t i = 0; i < p.input.matches.size(); ++i) {
    if (rng.uniform() < 0.3) {
      auto& c = p.input.matches[i].current;
      c.point = Eigen::Vector3d(rng.uniform(0.6, 1.2), rng.uniform(-0.5, 0.5), rng.uniform(0.1, 1.0));
      c.bearing = std::atan2(c.point->y(), c.point->x());
      on_obstacle[i] = true;
    } else {
      clean.matches.push_back(p.input.matches[i]);
    }
  }
  RhsvOptions ro;  // step 0: d_c = D_c = 1.5 m
  const HomingVector r = RhsvMethod(ro).compute(p.input);
  const HomingVector h = HsvMethod().compute(p.input);
  const HomingVector ref = HsvMethod().compute(clean);
  ASSERT_TRUE(r.ok() && h.ok() && ref.ok());
  for (size_t i = 0; i < on_obstacle.size(); ++i) EXPECT_EQ(r.flags[i].has(MatchFlag::FilteredNear), on_obstacle[i]);
  std::printf("[ measured ] near obstacle, error vs clean: HSV %.2f deg %.3f m, RHSV %.2g deg %.2g m\n",
              test::angleErrorDeg(*h.heading_change, *ref.heading_change), std::abs(*h.distance - *ref.distance),
              test::angleErrorDeg(*r.heading_change, *ref.heading_change), std::abs(*r.distance - *ref.distance));
  EXPECT_NEAR(*r.heading_change, *ref.heading_change, 1e-12);
  EXPECT_NEAR(*r.distance, *ref.distance, 1e-12);
  EXPECT_GT(test::angleErrorDeg(*h.heading_change, *ref.heading_change), 2.0);
  // Later steps: d_c = g_c |d_previous|; with d = 1 m the obstacle (>= 0.6 m) passes again.
  p.input.step = 3;
  p.input.previous_distance = 1.0;
  const HomingVector later = RhsvMethod(ro).compute(p.input);
  for (const auto& f : later.flags) EXPECT_FALSE(f.has(MatchFlag::FilteredNear));
}

TEST(Rhsv, NearFilterSchedule) {
  RhsvOptions o;
  HomingInput in;
  EXPECT_DOUBLE_EQ(nearFilterDistance(in, o), 1.5);  // t = 0: D_c
  in.step = 4;
  EXPECT_DOUBLE_EQ(nearFilterDistance(in, o), 1.5);  // no previous estimate yet
  in.previous_distance = -1.2;
  EXPECT_DOUBLE_EQ(nearFilterDistance(in, o), 0.6);  // g_c |d|
  o.g_c = 1.0;
  EXPECT_DOUBLE_EQ(nearFilterDistance(in, o), 1.2);
}

TEST(Rhsv, OnLevelGroundWithoutObstaclesItIsHsv) {
  const auto lm = test::labLandmarks(25, 11);
  RhsvOptions ro;
  ro.near_filter = false;
  const auto in = makeSyntheticPair(lm, pose(0, 0, 0), pose(-1, 1, 30), {}).input;
  const HomingVector r = RhsvMethod(ro).compute(in), h = HsvMethod().compute(in);
  EXPECT_DOUBLE_EQ(r.direction, h.direction);
  EXPECT_DOUBLE_EQ(*r.distance, *h.distance);
}

TEST(Rhsv, TravelHeadingAvoidsSonarObstacles) {
  RhsvOptions o;
  HomingVector v;
  v.heading_change = deg2rad(10);
  v.direction = deg2rad(10);
  v.distance = 1.0;
  HomingInput in;  // no sonar: the goal itself, g_a * a
  EXPECT_NEAR(rad2deg(*rhsvTravelHeading(v, in, o)), 9.0, 1e-9);
  SonarRanges r;
  r.fill(5.0);
  r[3] = r[4] = 0.6;  // something right ahead
  in.sonar = r;
  const auto h = rhsvTravelHeading(v, in, o);
  ASSERT_TRUE(h.has_value());
  EXPECT_NEAR(rad2deg(*h), 48.0, 1e-9);  // nearest admissible heading to +9
  v.direction = deg2rad(-170);           // d < 0: travel backwards, towards 9 - 180 = -171
  EXPECT_NEAR(rad2deg(*rhsvTravelHeading(v, in, o)), -171.0, 1e-9);
  r.fill(0.3);
  in.sonar = r;
  EXPECT_FALSE(rhsvTravelHeading(v, in, o).has_value());  // boxed in
  EXPECT_FALSE(rhsvTravelHeading(failure(HomingStatus::Degenerate, "x", 0), in, o).has_value());
}

}  // namespace
}  // namespace hl
