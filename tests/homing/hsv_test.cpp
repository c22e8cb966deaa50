// HSV (Fang & Lyons 2018 section 3.1): the sign convention, the motion, the stop rules, the loop,
// and the robust variants (median, RANSAC).
#include <gtest/gtest.h>

#include <cstdio>

#include "homing/hsv.h"
#include "homing/hsv_core.h"
#include "homing/registry.h"
#include "homing_test_util.h"
#include "util/statistics.h"

namespace hl {
namespace {

using test::pose;

const Pose kHome = pose(0, 0, 0);

double headingErrorDeg(const Pose& p) { return test::angleErrorDeg(p.heading, kHome.heading); }

HomingVector hsvAt(const HsvMethod& m, const std::vector<Eigen::Vector3d>& lm, const Pose& cur,
                   const SyntheticOptions& o = {}) {
  return m.compute(makeSyntheticPair(lm, kHome, cur, o).input);
}

TEST(Hsv, SignTestAppliedMotionReducesHeadingAndPositionError) {
  // docs/algorithms.md section 1: current minus home is the motion that brings the robot home; the
  // printed home-minus-current (the negated motion) must make things worse.
  const auto lm = test::wallLandmarks(20, 7);
  const HsvMethod hsv;
  SplitMixRng rng(21);
  int trials = 0, heading_better = 0, position_better = 0, flipped_heading_worse = 0, flipped_position_worse = 0;
  for (int t = 0; t < 200; ++t) {
    // Home roughly ahead or behind (|lateral| <= 0.4 |longitudinal|), heading off by up to 60 deg.
    const double along = rng.uniform(0.5, 2.5) * (rng.uniform() < 0.5 ? -1 : 1);
    const Pose start = pose(along, rng.uniform(-0.4, 0.4) * std::abs(along), rng.uniform(-60, 60));
    const HomingVector v = hsvAt(hsv, lm, start);
    ASSERT_TRUE(v.ok());
    const HsvMotion m = hsvMotion(v, hsv.options());
    const Pose good = test::applyHsvMotion(start, m);
    const Pose bad = test::applyHsvMotion(start, {-m.rotate, -m.forward});  // the printed sign
    ++trials;
    heading_better += headingErrorDeg(good) < headingErrorDeg(start);
    position_better += test::positionError(good, kHome) < test::positionError(start, kHome);
    flipped_heading_worse += headingErrorDeg(bad) > headingErrorDeg(start);
    flipped_position_worse += test::positionError(bad, kHome) > test::positionError(start, kHome);
  }
  std::printf(
      "[ measured ] one HSV step over %d starts: heading better %d, position better %d; "
      "printed sign: heading worse %d, position worse %d\n",
      trials, heading_better, position_better, flipped_heading_worse, flipped_position_worse);
  // Measured 198, 200, 199 and 186 of 200 (homing_test, seed 21, 2026-12-17); margin one trial
  // for compiler and libm differences (the README quotes the 199).
  EXPECT_GE(heading_better, 197);
  EXPECT_GE(position_better, 199);
  EXPECT_GE(flipped_heading_worse, 198);
  EXPECT_GE(flipped_position_worse, 185);
}

// Runs Algorithm 1 from `start`; returns the final pose.
Pose runLoop(const HsvMethod& m, const std::vector<Eigen::Vector3d>& lm, Pose cur, int max_steps, int* steps) {
  for (*steps = 0; *steps < max_steps; ++*steps) {
    const HomingVector v = hsvAt(m, lm, cur);
    if (!v.ok() || shouldStop(v, m.options())) break;
    cur = test::applyHsvMotion(cur, hsvMotion(v, m.options()));
  }
  return cur;
}

TEST(Hsv, LoopConvergesWhenHomeIsAheadOrBehindAndStallsOnLateralOffsets) {
  const auto lm = test::wallLandmarks(20, 7);
  HsvOptions tight;  // tolerances tight enough to see convergence itself
  tight.tol = deg2rad(0.5);
  tight.dtol = 0.01;
  const HsvMethod hsv(tight);
  // Driving along a still slightly wrong heading leaves a small lateral offset that HSV cannot
  // remove (see below). Final errors measured (homing_test, 2026-12-17); margins of about 10 %.
  struct Case {
    Pose start;
    double error_m, heading_deg;
  };
  for (const auto& [start, error_m, heading_deg] :
       {Case{pose(-2, 0, 25), 0.0485, 0.134}, Case{pose(1.8, 0, -40), 0.0899, 0.269},
        Case{pose(-1, 0, 60), 0.0497, 0.138}}) {
    int steps = 0;
    const Pose end = runLoop(hsv, lm, start, 60, &steps);
    std::printf("[ measured ] HSV loop from (%.1f, %.1f, %.0f deg): %d steps, final error %.3f m, %.2f deg\n", start.x,
                start.y, rad2deg(start.heading), steps, test::positionError(end, kHome), headingErrorDeg(end));
    EXPECT_LT(test::positionError(end, kHome), error_m + 0.005);
    EXPECT_LT(headingErrorDeg(end), heading_deg + 0.02);
  }
  // Documented limitation (not a bug of this code): d of eq. 4 only measures the offset along
  // the robot's x axis, and a = 0, d = 0 leave a curve of equilibria, so from a purely lateral
  // offset HSV turns a little and stops short (Fang & Lyons' level-ground HSV error, 562 mm, is
  // of that order).
  for (const Pose& start : {pose(0, 1.5, 0), pose(0.3, -1.0, 20)}) {
    int steps = 0;
    const Pose end = runLoop(hsv, lm, start, 60, &steps);
    std::printf("[ measured ] HSV loop from (%.1f, %.1f, %.0f deg), off axis: %d steps, final error %.3f m\n", start.x,
                start.y, rad2deg(start.heading), steps, test::positionError(end, kHome));
    EXPECT_GT(test::positionError(end, kHome), 0.8 * test::positionError(start, kHome));
  }
}

TEST(Hsv, StopRules) {
  HomingVector v;
  auto at = [&](double a_deg, double d) {
    v.heading_change = deg2rad(a_deg);
    v.distance = d;
    v.direction = deg2rad(a_deg);
    return v;
  };
  HsvOptions both;  // tol 15 deg, Dtol 0.25 m
  HsvOptions paper;
  paper.stop_rule = StopRule::Paper;
  EXPECT_FALSE(shouldStop(at(10, 0.5), both));  // only the angle is within
  EXPECT_TRUE(shouldStop(at(10, 0.5), paper));  // the printed rule stops on either
  EXPECT_FALSE(shouldStop(at(20, 0.1), both));
  EXPECT_TRUE(shouldStop(at(20, 0.1), paper));
  EXPECT_TRUE(shouldStop(at(-5, 0.1), both));
  EXPECT_FALSE(shouldStop(at(20, 0.5), paper));
  EXPECT_FALSE(shouldStop(failure(HomingStatus::TooFewMatches, "x", 0), both));
}

// Eq. 3's mean is a mean of angles. A robot at home turned by `turn` sees every bearing
// difference near -turn; with 2 degrees of bearing noise, turns near 180 degrees give
// differences on both sides of +-180, whose arithmetic mean collapses towards 0.
TEST(Hsv, RotationIsACircularMeanAcrossTheHalfTurn) {
  const auto lm = test::labLandmarks(30, 5);
  SyntheticOptions noisy;
  noisy.view.bearing_sigma = deg2rad(2.0);
  noisy.seed = 3;
  HsvOptions median;
  median.aggregate = Aggregate::Median;
  for (const double turn : {150.0, 175.0, 179.0, 181.0, 200.0}) {
    for (const double sign : {1.0, -1.0}) {
      const double heading = sign * turn;
      const Pose cur = pose(0, 0, heading);  // at home, turned by `heading`: no parallax
      const HomingInput in = makeSyntheticPair(lm, kHome, cur, noisy).input;
      const double want = wrap(-deg2rad(heading));  // the rotation back to home's heading
      for (const HsvMethod& m : {HsvMethod(), HsvMethod(median)}) {
        const HomingVector v = m.compute(in);
        ASSERT_TRUE(v.ok()) << heading << ": " << v.reason;
        EXPECT_LT(test::angleErrorDeg(*v.heading_change, want), 1.5)
            << "turn " << heading << " deg, " << toString(m.options().aggregate)
            << ": a = " << rad2deg(*v.heading_change);
        EXPECT_GT(v.used, 20);
      }
    }
  }
}

TEST(Hsv, CircularMeanAndMedianOfAnglesStraddlingPi) {
  EXPECT_NEAR(std::abs(circularMean({deg2rad(179), deg2rad(-179)})), kPi, 1e-12);
  EXPECT_NEAR(mean({deg2rad(179), deg2rad(-179)}), 0.0, 1e-12);  // what eq. 3 read literally gives
  EXPECT_NEAR(circularMean({deg2rad(170), deg2rad(-160)}), deg2rad(-175), 1e-12);
  EXPECT_NEAR(circularMedian({deg2rad(170), deg2rad(175), deg2rad(-170), deg2rad(-90)}), deg2rad(-177.5), 1e-9);
  EXPECT_NEAR(circularMedian({0.1, 0.2, 0.9}), 0.2, 1e-12);  // ordinary angles: the ordinary median
  EXPECT_EQ(circularMean({}), 0.0);
  EXPECT_EQ(circularMedian({}), 0.0);
  for (const double a : {circularMean({kPi, kPi}), circularMedian({kPi, -kPi, kPi})}) {
    EXPECT_GT(a, -kPi);  // (-pi, pi]
    EXPECT_LE(a, kPi);
  }
}

TEST(Hsv, MotionDrivesBackwardsWhenHomeIsBehind) {
  const auto lm = test::wallLandmarks(20, 7);
  const HsvMethod hsv;
  const HomingVector v = hsvAt(hsv, lm, pose(1.5, 0, 0));  // home 1.5 m behind
  ASSERT_TRUE(v.ok());
  EXPECT_NEAR(test::angleErrorDeg(v.direction, kPi), 0.0, 0.15);  // measured 0.132 deg (homing_test, 2026-12-17)
  const HsvMotion m = hsvMotion(v, hsv.options());
  EXPECT_LT(m.forward, 0.0);
  EXPECT_NEAR(m.forward, -0.9 * *v.distance, 1e-12);
  EXPECT_NEAR(m.rotate, 0.9 * *v.heading_change, 1e-12);
}

// Wrong matches: the current side of 30 % of the matches shows another landmark.
// `clean` holds the correct matches only (HSV's means depend on which matches take part).
struct Contaminated {
  HomingInput clean;
  SyntheticPair dirty;
};
Contaminated contaminated(const std::vector<Eigen::Vector3d>& lm, const Pose& cur) {
  SyntheticOptions o;
  o.wrong_fraction = 0.3;
  o.seed = 4;
  Contaminated c{makeSyntheticPair(lm, kHome, cur, {}).input, makeSyntheticPair(lm, kHome, cur, o)};
  c.clean.matches.clear();
  const auto all = makeSyntheticPair(lm, kHome, cur, {});
  for (size_t i = 0; i < c.dirty.wrong.size(); ++i)
    if (!c.dirty.wrong[i]) c.clean.matches.push_back(all.input.matches[i]);
  return c;
}

TEST(Hsv, MedianAndRansacVariantsResistWrongMatches) {
  const auto lm = test::wallLandmarks(20, 7);
  const Pose cur = pose(-1.5, 0.5, 20);
  const auto data = contaminated(lm, cur);
  HsvOptions median, ransac;
  median.aggregate = Aggregate::Median;
  ransac.outlier_rejection = OutlierRejection::Ransac;
  // Each aggregate against itself on the correct matches alone (the median of parallax-spread
  // rotation terms differs from their mean by a few degrees at this pose).
  const HomingVector clean = HsvMethod().compute(data.clean);
  const HomingVector clean_med = HsvMethod(median).compute(data.clean);
  const HomingVector vm = HsvMethod().compute(data.dirty.input);
  const HomingVector vmed = HsvMethod(median).compute(data.dirty.input);
  const HomingVector vr = HsvMethod(ransac).compute(data.dirty.input);
  ASSERT_TRUE(vm.ok() && vmed.ok() && vr.ok());
  auto err = [&](const HomingVector& v, const HomingVector& ref = HomingVector{}) {
    const HomingVector& c = ref.heading_change ? ref : clean;
    return std::make_pair(test::angleErrorDeg(*v.heading_change, *c.heading_change),
                          std::abs(*v.distance - *c.distance));
  };
  std::printf(
      "[ measured ] HSV with 30%% wrong matches, error vs clean (deg, m): mean %.2f %.3f, median %.2f %.3f, "
      "ransac %.4f %.4f\n",
      err(vm).first, err(vm).second, err(vmed, clean_med).first, err(vmed, clean_med).second, err(vr).first,
      err(vr).second);
  EXPECT_GT(err(vm).first, 2.0);
  EXPECT_GT(err(vm).second, 0.2);
  EXPECT_LT(err(vmed, clean_med).first, err(vm).first / 3);
  EXPECT_LT(err(vmed, clean_med).second, 0.7 * err(vm).second);
  EXPECT_LT(err(vr).first, 1e-6);  // perfect inliers: RANSAC recovers the clean estimate exactly
  EXPECT_LT(err(vr).second, 1e-6);
  for (size_t i = 0; i < data.dirty.wrong.size(); ++i) {
    EXPECT_EQ(vr.flags[i].has(MatchFlag::Outlier), data.dirty.wrong[i]) << i;
    EXPECT_EQ(vr.flags[i].has(MatchFlag::Used), !data.dirty.wrong[i]) << i;
  }
  EXPECT_EQ(vm.used, static_cast<int>(data.dirty.wrong.size()));
}

TEST(Hsv, MatchesWithoutDepthAreFlaggedAndSkipped) {
  const auto lm = test::wallLandmarks(20, 7);
  auto p = makeSyntheticPair(lm, kHome, pose(-1, 0, 10), {});
  const HomingVector full = HsvMethod().compute(p.input);
  p.input.matches[0].current.point.reset();
  p.input.matches[1].home.point = Eigen::Vector3d(std::nan(""), 0, 0);
  const HomingVector v = HsvMethod().compute(p.input);
  ASSERT_TRUE(v.ok());
  EXPECT_TRUE(v.flags[0].has(MatchFlag::NoDepth));
  EXPECT_TRUE(v.flags[1].has(MatchFlag::NoDepth));
  EXPECT_FALSE(v.flags[0].has(MatchFlag::Used));
  EXPECT_EQ(v.used, full.used - 2);
  EXPECT_GT(v.seconds, 0.0);
}

}  // namespace
}  // namespace hl
