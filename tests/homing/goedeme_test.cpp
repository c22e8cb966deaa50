// Goedemé et al.'s two methods without tracking: the structureless Argyros sum and the RANSAC
// initial homing vector from bearings and elevations.
#include <gtest/gtest.h>

#include <cstdio>

#include "homing/argyros.h"
#include "homing/goedeme_ransac.h"
#include "homing_test_util.h"

namespace hl {
namespace {

using test::pose;

SyntheticOptions panorama() {
  SyntheticOptions o;
  o.view.kind = SyntheticView::Panorama;
  o.view.points = false;  // bearings and elevations only, as Goedemé et al.'s omnidirectional camera
  return o;
}

TEST(GoedemeRansac, TwoPointSolverRecoversTheGoalUpToScale) {
  const auto lm = randomLandmarks(2, {0, 0}, 3, 8, 0.0, 3.0, 5);
  const auto p = makeSyntheticPair(lm, pose(0.5, -1, 70), pose(-2, 1, -30), panorama());
  const auto obs = goedemeObservations(p.input, {});
  ASSERT_EQ(obs.size(), 2u);
  const auto hyps = solveTwoPoint(obs[0], obs[1]);
  ASSERT_FALSE(hyps.empty());
  bool found = false;
  for (const auto& h : hyps) {
    found = found || (test::angleErrorDeg(std::atan2(h.goal.y(), h.goal.x()), p.truth.direction) < 1e-7 &&
                      test::angleErrorDeg(h.heading_change, p.truth.heading_change) < 1e-7);
    EXPECT_NEAR(h.goal.norm(), 1.0, 1e-12);
  }
  EXPECT_TRUE(found);
}

TEST(GoedemeRansac, RejectsWrongMatchesAndFlagsThem) {
  const auto lm = randomLandmarks(40, {0, 0}, 3, 15, 0.0, 3.0, 6);
  SyntheticOptions o = panorama();
  o.wrong_fraction = 0.3;
  o.seed = 2;
  const auto p = makeSyntheticPair(lm, pose(0, 0, 0), pose(3, -2, 120), o);
  const HomingVector v = GoedemeRansacMethod().compute(p.input);
  ASSERT_TRUE(v.ok()) << v.reason;
  EXPECT_LT(test::directionErrorDeg(v, p.truth), 1e-6);
  EXPECT_NEAR(*v.heading_change, p.truth.heading_change, 1e-9);
  EXPECT_FALSE(v.distance.has_value());  // unknown scale
  // A wrong match whose elevations differ in sign has no ratio at all: NoDepth, not Outlier.
  int wrong = 0, rejected = 0, outliers = 0;
  for (size_t i = 0; i < p.wrong.size(); ++i) {
    const bool no_ratio = v.flags[i].has(MatchFlag::NoDepth);
    if (!p.wrong[i]) {
      EXPECT_TRUE(v.flags[i].has(MatchFlag::Used) || no_ratio) << i;
      EXPECT_FALSE(v.flags[i].has(MatchFlag::Outlier)) << i;
    }
    wrong += p.wrong[i];
    rejected += p.wrong[i] && (v.flags[i].has(MatchFlag::Outlier) || no_ratio);
    outliers += p.wrong[i] && v.flags[i].has(MatchFlag::Outlier);
  }
  EXPECT_GE(rejected, wrong * 9 / 10);
  EXPECT_GT(outliers, 0);
}

TEST(GoedemeRansac, DegradesGracefullyWithNoise) {
  const auto lm = randomLandmarks(40, {0, 0}, 3, 15, 0.0, 3.0, 6);
  SyntheticOptions o = panorama();
  o.view.bearing_sigma = o.view.elevation_sigma = deg2rad(0.2);
  SplitMixRng rng(4);
  double sum = 0;
  const int n = 30;
  for (int t = 0; t < n; ++t) {
    o.seed = rng.next();
    const auto p =
        makeSyntheticPair(lm, pose(0, 0, 0), pose(rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-90, 90)), o);
    const HomingVector v = GoedemeRansacMethod().compute(p.input);
    sum += v.ok() ? test::directionErrorDeg(v, p.truth) : 180.0;
  }
  std::printf("[ measured ] goedeme-ransac, 0.2 deg bearing and elevation noise: mean direction error %.2f deg\n",
              sum / n);
  EXPECT_LT(sum / n, 0.56);  // measured 0.506 deg (homing_test, seed 4, 2026-12-17); margin about 10 %
}

TEST(GoedemeRansac, FeaturesAtCameraHeightHaveNoDistanceRatio) {
  std::vector<Eigen::Vector3d> lm = randomLandmarks(10, {0, 0}, 3, 10, 1.0, 3.0, 7);
  lm.emplace_back(4.0, 1.0, 0.4);  // exactly at the camera height: elevation 0 in both views
  const auto p = makeSyntheticPair(lm, pose(0, 0, 0), pose(-1, 1, 10), panorama());
  const HomingVector v = GoedemeRansacMethod().compute(p.input);
  ASSERT_TRUE(v.ok());
  EXPECT_TRUE(v.flags.back().has(MatchFlag::NoDepth));
  EXPECT_EQ(v.used, 10);
}

TEST(GoedemeRansac, SameSeedSameResult) {
  const auto lm = randomLandmarks(60, {0, 0}, 3, 15, 0.0, 3.0, 6);
  SyntheticOptions o = panorama();
  o.view.bearing_sigma = o.view.elevation_sigma = deg2rad(0.3);
  o.wrong_fraction = 0.2;
  const auto p = makeSyntheticPair(lm, pose(0, 0, 0), pose(2, 2, 45), o);
  const HomingVector a = GoedemeRansacMethod().compute(p.input), b = GoedemeRansacMethod().compute(p.input);
  EXPECT_EQ(a.direction, b.direction);
  EXPECT_EQ(a.flags, b.flags);
}

TEST(Argyros, SampledPairsAreDeterministicAndCloseToAllPairs) {
  const auto ring = ringLandmarks(120, {0, 0}, 10.0, 0.0, 3.0, 5);
  const auto p = makeSyntheticPair(ring, pose(0, 0, 0), pose(0.6, -0.8, 33), panorama());
  const HomingVector all = ArgyrosMethod().compute(p.input);  // 7140 pairs < 20000: all of them
  ArgyrosOptions few;
  few.max_pairs = 1500;
  const HomingVector s1 = ArgyrosMethod(few).compute(p.input), s2 = ArgyrosMethod(few).compute(p.input);
  ASSERT_TRUE(all.ok() && s1.ok());
  EXPECT_EQ(s1.direction, s2.direction);
  EXPECT_LT(test::directionErrorDeg(all, p.truth), 0.013);  // measured 0.0106 deg (homing_test, 2026-12-17)
  EXPECT_LT(test::angleErrorDeg(s1.direction, all.direction), 3.0);
  few.seed = 99;
  EXPECT_NE(ArgyrosMethod(few).compute(p.input).direction, s1.direction);
  EXPECT_FALSE(all.distance.has_value());
  EXPECT_FALSE(all.heading_change.has_value());  // no compass, no rotation estimate
}

TEST(Argyros, NeedsNoCompassAndIgnoresTheCurrentHeading) {
  const auto ring = ringLandmarks(72, {0, 0}, 10.0, 0.0, 3.0, 5);
  for (double h : {-170.0, -20.0, 95.0}) {
    auto p = makeSyntheticPair(ring, pose(0, 0, 0), pose(-0.5, 0.7, h), panorama());
    p.input.home_compass.reset();
    p.input.current_compass.reset();
    const HomingVector v = ArgyrosMethod().compute(p.input);
    ASSERT_TRUE(v.ok());
    EXPECT_LT(test::directionErrorDeg(v, p.truth), 0.016) << h;  // measured at most 0.0134 deg (2026-12-17)
  }
}

}  // namespace
}  // namespace hl
