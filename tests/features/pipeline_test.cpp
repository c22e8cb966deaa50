// From images to homing vectors: pair matching graded by ground truth, the bundled lab-stereo
// sample end to end, and the real RGB-D frames of ../shared/datasets/rgbd-office-5.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "dataset/load.h"
#include "geometry/angles.h"
#include "homing/comparison.h"
#include "pipeline/match_quality.h"
#include "pipeline/pair_matching.h"
#include "sim/views.h"
#include "sim_views.h"
#include "testing.h"

namespace hl {
namespace {

FeatureOptions upright() {
  FeatureOptions o;
  o.extractor.name = "sift-upright";
  return o;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

TEST(PairMatching, MostMatchesOfALabPairAreCorrect) {
  const Pose home{.x = 0.2, .y = -0.1, .heading = 0.3};
  const Pose current{.x = 0.6, .y = 0.2, .heading = 0.45};  // 0.5 m away, 8.6 degrees turned
  const ViewSpec spec = simStripSpec(160, 120);
  const PairMatches p =
      matchViews(testing::simView("lab", spec, home), testing::simView("lab", spec, current), upright(), nullptr);
  const MatchGrades g = gradeMatches(p, home, current);
  std::printf("[ measured ] lab strip pair: %d kept, %d correct, %d wrong\n", p.result.kept(), g.correct, g.wrong);
  // Measured (this test): 390 kept, 389 correct.
  EXPECT_GE(p.result.kept(), 370);
  EXPECT_EQ(static_cast<size_t>(p.result.kept()), p.correspondences.size());
  EXPECT_GE(g.correctShare(), 0.99) << g.correct << " correct, " << g.wrong << " wrong";
  // Grading is not trivially generous: swap current features and most become wrong.
  PairMatches swapped = p;
  std::rotate(swapped.correspondences.begin(), swapped.correspondences.begin() + 7, swapped.correspondences.end());
  for (size_t k = 0; k < swapped.correspondences.size(); ++k)
    swapped.correspondences[k].home = p.correspondences[k].home;
  EXPECT_LT(gradeMatches(swapped, home, current).correctShare(), 0.2);
}

TEST(PairMatching, CacheGivesTheSameMatches) {
  test::TempDir tmp;
  FeatureCache cache((tmp.path() / "f.sqlite").string());
  const ViewSpec spec = simPanoramaSpec(360, 75);
  const View& a = testing::simView("lab", spec, Pose{});
  const View& b = testing::simView("lab", spec, Pose{.x = 0.3, .heading = 0.2});
  const PairMatches first = matchViews(a, b, upright(), &cache);
  const PairMatches second = matchViews(a, b, upright(), &cache);
  EXPECT_EQ(cache.stats().misses, 2);
  EXPECT_EQ(cache.stats().hits, 2);
  EXPECT_TRUE(first.home == second.home);
  ASSERT_EQ(first.result.matches.size(), second.result.matches.size());
  for (size_t i = 0; i < first.result.matches.size(); ++i) {
    EXPECT_EQ(first.result.matches[i].current, second.result.matches[i].current);
    EXPECT_EQ(first.result.matches[i].status, second.result.matches[i].status);
  }
}

TEST(PairMatching, UnknownViewNamesTheViews) {
  const Dataset ds = loadDataset(test::sourceRoot() / "datasets/lab-stereo");
  FeatureOptions o = upright();
  o.view = "nope";
  try {
    (void)matchSnapshots(ds, ds.snapshots[0], ds.snapshots[1], o, nullptr);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("strip"), std::string::npos) << e.what();
  }
}

// Images -> upright SIFT -> method, on the bundled sample, against its ground truth.
TEST(EndToEnd, LabStereoHomesFromEveryCell) {
  const Dataset ds = loadDataset(test::sourceRoot() / "datasets/lab-stereo");
  const Snapshot& home = *ds.find("home");
  std::map<std::string, std::vector<double>> errors;
  for (const Snapshot& c : ds.snapshots) {
    if (c.set != "current" || c.id == "g_1_1") continue;  // g_1_1 is the home position
    const PairMatches p = matchSnapshots(ds, home, c, upright(), nullptr);
    const HomingTruth truth = homingTruth(*c.ground_truth, *home.ground_truth);
    for (const auto& r : runMethods(homingInput(p, home, c, ds), {"hsv", "rhsv", "rigid"}, {}, truth)) {
      ASSERT_TRUE(r.vector.ok()) << r.method << " from " << c.id << ": " << r.vector.reason;
      errors[r.method].push_back(*r.errors->direction);
      if (r.method == "rigid") {  // measured (this test): at most 0.101 deg and 0.0013 m
        std::printf("[ measured ] lab-stereo rigid %s: direction %.3f deg, distance %.4f m\n", c.id.c_str(),
                    rad2deg(*r.errors->direction), *r.errors->distance);
        EXPECT_LT(*r.errors->direction, deg2rad(0.15)) << c.id;
        EXPECT_LT(*r.errors->distance, 0.003) << c.id;
      }
    }
  }
  ASSERT_EQ(errors["hsv"].size(), 8u);
  for (const auto& [m, e] : errors)
    std::printf("[ measured ] lab-stereo %s: median direction %.2f deg, worst %.2f deg\n", m.c_str(),
                rad2deg(median(e)), rad2deg(*std::max_element(e.begin(), e.end())));
  // HSV and RHSV steer home (docs/algorithms.md: their direction is a control law, not an
  // estimate of the bearing: from a sideways cell they turn first, about 90 degrees off).
  // Measured (this test): median 44.48 deg for both, worst 93.00 (hsv) and 92.87 (rhsv).
  for (const char* m : {"hsv", "rhsv"}) {
    EXPECT_LT(median(errors[m]), deg2rad(45.0)) << m;
    EXPECT_LT(*std::max_element(errors[m].begin(), errors[m].end()), deg2rad(93.5)) << m;
  }
}

// The rolled home costs matches, not correctness (README, "Features"): RHSV's levelling cannot
// bring the lost matches back, so both methods end up alike and no worse than measured.
TEST(EndToEnd, LabStereoRolledHome) {
  const Dataset ds = loadDataset(test::sourceRoot() / "datasets/lab-stereo");
  const Snapshot& home = *ds.find("home-rolled");
  double hsv = 0, rhsv = 0;
  for (const char* id : {"g_0_1", "g_2_1", "g_1_0", "g_1_2"}) {
    const Snapshot& c = *ds.find(id);
    const PairMatches p = matchSnapshots(ds, home, c, upright(), nullptr);
    const HomingTruth truth = homingTruth(*c.ground_truth, *home.ground_truth);
    const auto rows = runMethods(homingInput(p, home, c, ds), {"hsv", "rhsv"}, {}, truth);
    ASSERT_TRUE(rows[0].errors && rows[1].errors) << id;
    hsv += *rows[0].errors->direction;
    rhsv += *rows[1].errors->direction;
  }
  std::printf("[ measured ] rolled home, summed direction error: hsv %.2f deg, rhsv %.2f deg\n", rad2deg(hsv),
              rad2deg(rhsv));
  // Measured (this test): summed direction error hsv 195.59 deg, rhsv 195.58 deg.
  EXPECT_LT(std::abs(rhsv - hsv), deg2rad(0.5));
  EXPECT_LT(hsv, deg2rad(197.0));
  EXPECT_LT(rhsv, deg2rad(197.0));
}

// Real data: all ordered pairs of five hand-held RGB-D frames (ground truth projected onto
// the ground plane, no IMU). Measured (this test): rigid median direction error 4.71 degrees,
// heading 0.89 (README); the bounds leave 10 %.
TEST(RealData, RgbdOffice5RigidDirectionAndHeading) {
  HL_REQUIRE_SHARED(root, "rgbd-office-5");
  const Dataset ds = loadDataset(root);
  ASSERT_EQ(ds.snapshots.size(), 5u);
  test::TempDir tmp;  // each frame extracted once
  FeatureCache cache((tmp.path() / "f.sqlite").string());
  std::vector<double> direction, heading;
  for (const Snapshot& h : ds.snapshots)
    for (const Snapshot& c : ds.snapshots) {
      if (&h == &c) continue;
      const PairMatches p = matchSnapshots(ds, h, c, upright(), &cache);
      const HomingTruth truth = homingTruth(*c.ground_truth, *h.ground_truth);
      const auto r = runMethods(homingInput(p, h, c, ds), {"rigid"}, {}, truth)[0];
      ASSERT_TRUE(r.vector.ok()) << h.id << " -> " << c.id << ": " << r.vector.reason;
      direction.push_back(*r.errors->direction);
      heading.push_back(*r.errors->heading_change);
    }
  ASSERT_EQ(direction.size(), 20u);
  std::printf("[ measured ] rgbd-office-5 rigid: median direction %.2f deg, heading %.2f deg\n",
              rad2deg(median(direction)), rad2deg(median(heading)));
  EXPECT_LT(median(direction), deg2rad(5.2));
  EXPECT_LT(median(heading), deg2rad(1.0));
}

}  // namespace
}  // namespace hl
