// From images to homing vectors: pair matching graded by ground truth, the bundled lab-stereo
// sample end to end, and the real RGB-D frames of ../shared/datasets/rgbd-office-5.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "dataset/load.h"
#include "pipeline/match_quality.h"
#include "pipeline/pair_matching.h"
#include "geometry/angles.h"
#include "homing/comparison.h"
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
  EXPECT_GE(p.result.kept(), 30);
  EXPECT_EQ(static_cast<size_t>(p.result.kept()), p.correspondences.size());
  EXPECT_GE(g.correctShare(), 0.9) << g.correct << " correct, " << g.wrong << " wrong";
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
      if (r.method == "rigid") {
        EXPECT_LT(*r.errors->direction, deg2rad(5.0)) << c.id;
        EXPECT_LT(*r.errors->distance, 0.1) << c.id;
      }
    }
  }
  ASSERT_EQ(errors["hsv"].size(), 8u);
  // HSV and RHSV steer qualitatively home (docs/algorithms.md: their direction is a control law, not
  // an estimate of the bearing, so only a loose bound is fair).
  EXPECT_LT(median(errors["hsv"]), deg2rad(45.0));
  EXPECT_LT(median(errors["rhsv"]), deg2rad(45.0));
}

// The rolled home: RHSV's tilt compensation should do better than HSV on the same matches.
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
  EXPECT_LE(rhsv, hsv + deg2rad(2.0));
}

// Real data: all ordered pairs of five hand-held RGB-D frames (ground truth projected onto
// the ground plane, no IMU). Measured: rigid median direction error 4.7 degrees, heading 0.9
// (README); the bounds leave margin and fail if the pipeline regresses.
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
  EXPECT_LT(median(direction), deg2rad(10.0));
  EXPECT_LT(median(heading), deg2rad(2.0));
}

}  // namespace
}  // namespace hl
