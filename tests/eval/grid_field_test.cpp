// Vector fields over the bundled grid samples (eval/grid_field.h): one row per (cell, method),
// errors against ground truth, thread-count independence, shards, journal resume, bad input.
// One home of room-panorama (169 pairs) and the 3 x 3 lab-stereo grid keep it fast; features
// are extracted once per program into a cache in a temporary folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "dataset/load.h"
#include "eval/field_report.h"
#include "eval/grid_field.h"
#include "geometry/angles.h"
#include "testing.h"
#include "util/errors.h"
#include "util/journal.h"
#include "util/statistics.h"

namespace hl {
namespace {

// Shared by the whole program: the datasets and one feature cache.
class GridFieldTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new test::TempDir();
    cache_ = new FeatureCache((tmp_->path() / "features.sqlite").string());
    room_ = new Dataset(loadDataset(test::sourceRoot() / "datasets/room-panorama"));
    lab_ = new Dataset(loadDataset(test::sourceRoot() / "datasets/lab-stereo"));
  }
  static void TearDownTestSuite() {
    delete room_;
    delete lab_;
    delete cache_;
    delete tmp_;
  }
  static inline test::TempDir* tmp_ = nullptr;
  static inline FeatureCache* cache_ = nullptr;
  static inline Dataset* room_ = nullptr;
  static inline Dataset* lab_ = nullptr;
};

// A central cell of the 10 x 17 room grid.
const char* const kRoomHome = "g_4_8";

GridFieldOptions roomOptions() {
  GridFieldOptions o;
  o.methods = {"argyros", "alv", "goedeme-ransac"};  // bearing-only methods that need no depth
  return o;
}

// Rows without the measured times (which differ from run to run).
std::string withoutTimes(std::vector<FieldRow> rows) {
  for (auto& r : rows) r.method_seconds = r.match_seconds = 0;
  return fieldRowsCsv(rows);
}

TEST_F(GridFieldTest, SnapshotsOfTheGrid) {
  EXPECT_EQ(gridFieldSnapshots(*room_).size(), 170u);  // 10 x 17 cells
  const auto lab = gridFieldSnapshots(*lab_);
  EXPECT_EQ(lab.size(), 9u);  // the two off-grid homes are not cells
  EXPECT_EQ(std::count(lab.begin(), lab.end(), "home"), 0);
  const auto currents = gridFieldCurrents(*lab_, "home");
  EXPECT_EQ(currents.size(), 8u);  // g_1_1 lies at home's position
  EXPECT_EQ(std::count(currents.begin(), currents.end(), "g_1_1"), 0);
  EXPECT_EQ(currents.front(), "g_0_0");  // table order
  EXPECT_EQ(gridFieldCurrents(*room_, kRoomHome).size(), 169u);
  EXPECT_THROW(gridFieldCurrents(*room_, "nowhere"), std::invalid_argument);
  Dataset no_grid = *lab_;
  no_grid.grid.reset();
  try {
    gridFieldSnapshots(no_grid);
    FAIL() << "expected DatasetError";
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.field(), "layout");
    EXPECT_NE(std::string(e.what()).find("snapshots.csv"), std::string::npos) << e.what();
  }
}

TEST_F(GridFieldTest, RoomFieldRowsAndQuality) {
  const GridFieldOptions o = roomOptions();
  const auto rows = computeGridField(*room_, {kRoomHome}, o, cache_, nullptr);
  ASSERT_EQ(rows.size(), 169u * o.methods.size());
  const Pose home = *room_->find(kRoomHome)->ground_truth;
  std::set<std::pair<std::string, std::string>> seen;
  for (size_t k = 0; k < rows.size(); ++k) {
    const FieldRow& r = rows[k];
    SCOPED_TRACE(r.current + " " + r.method);
    EXPECT_EQ(r.pair, static_cast<long long>(k / o.methods.size()));  // sorted by pair, then method order
    EXPECT_EQ(r.method, o.methods[k % o.methods.size()]);
    EXPECT_EQ(r.home, kRoomHome);
    EXPECT_NE(r.current, kRoomHome);
    EXPECT_TRUE(seen.insert({r.current, r.method}).second);
    const Snapshot& c = *room_->find(r.current);
    EXPECT_EQ(r.cell, *c.cell);
    EXPECT_NEAR(r.position.x(), c.ground_truth->x, 1e-6);
    EXPECT_NEAR(std::abs(wrap(r.truth - std::atan2(home.y - c.ground_truth->y, home.x - c.ground_truth->x))), 0.0,
                1e-6);
    EXPECT_EQ(r.direction.has_value(), r.status == HomingStatus::Ok);
    ASSERT_EQ(r.error.has_value(), r.direction.has_value());
    if (r.error) {
      EXPECT_NEAR(*r.error, angularError(*r.direction, r.truth), 1e-6);
    }
    EXPECT_GE(r.used, 0);
    EXPECT_LE(r.used, r.kept);
  }
  const auto sums = summarizeField(rows, *room_, {});
  ASSERT_EQ(sums.size(), o.methods.size());
  for (const auto& s : sums) {
    SCOPED_TRACE(s.method);
    std::printf("[ measured ] room-panorama home %s %-15s AAE %.2f deg (median %.2f, p90 %.2f), RR %.3f, failed %d\n",
                kRoomHome, s.method.c_str(), rad2deg(s.aae_mean.value_or(-1)), rad2deg(s.aae_median.value_or(-1)),
                rad2deg(s.aae_p90.value_or(-1)), s.return_ratio.value_or(-1), s.failed);
    EXPECT_EQ(s.cells, 169);
    // Measured (this test): no cell failed, every return ratio 1, AAE argyros 5.13 deg, alv
    // 7.34, goedeme-ransac 0.70. The bounds allow 10 % more (a random field has 90 degrees).
    const std::map<std::string, double> measured{{"argyros", 5.13}, {"alv", 7.34}, {"goedeme-ransac", 0.70}};
    ASSERT_TRUE(measured.count(s.method));
    EXPECT_EQ(s.failed, 0);
    ASSERT_TRUE(s.aae_mean && s.return_ratio);
    EXPECT_LT(rad2deg(*s.aae_mean), 1.1 * measured.at(s.method));
    EXPECT_DOUBLE_EQ(*s.return_ratio, 1.0);
  }
}

TEST_F(GridFieldTest, LabStereoHomeOffTheGrid) {
  GridFieldOptions o;
  o.methods = {"hsv", "rhsv", "rigid"};
  const auto rows = computeGridField(*lab_, {"home"}, o, cache_, nullptr);
  // "home" lies at cell g_1_1's position: that cell has no direction to home and is left out.
  ASSERT_EQ(rows.size(), 8u * 3u);
  for (const auto& r : rows) EXPECT_NE(r.current, "g_1_1");
  const auto sums = summarizeField(rows, *lab_, {});
  ASSERT_EQ(sums.size(), 3u);
  for (const auto& s : sums) {
    SCOPED_TRACE(s.method);
    std::printf("[ measured ] lab-stereo home %-6s AAE %.2f deg (median %.2f, p90 %.2f), RR %.3f, failed %d\n",
                s.method.c_str(), rad2deg(s.aae_mean.value_or(-1)), rad2deg(s.aae_median.value_or(-1)),
                rad2deg(s.aae_p90.value_or(-1)), s.return_ratio.value_or(-1), s.failed);
    EXPECT_EQ(s.failed, 0);
    ASSERT_TRUE(s.aae_mean);
    ASSERT_TRUE(s.return_ratio);
    EXPECT_DOUBLE_EQ(*s.return_ratio, 1.0);  // measured (this test): 1 for all three
  }
  // HSV and RHSV are rotate-then-drive controllers (homing/hsv.h): with no rotation between
  // the views they drive along the robot's x axis, forwards or backwards. Such a field errs
  // by 45 degrees on the diagonal cells, 90 on the two off-axis ones and 0 on the axis:
  // an AAE of 45 degrees on this grid. Measured (this test): every direction within 3.0 degrees
  // of the axis; AAE 45.28 (hsv) and 45.26 (rhsv), rigid 0.07.
  double off_axis = 0;
  for (const auto& r : rows)
    if (r.method != "rigid") {
      ASSERT_TRUE(r.direction) << r.current;
      const double off = std::min(std::abs(*r.direction), kPi - std::abs(*r.direction));
      off_axis = std::max(off_axis, off);
      EXPECT_LT(off, deg2rad(3.5)) << r.current;
    }
  std::printf("[ measured ] lab-stereo hsv and rhsv: at most %.2f deg off the x axis\n", rad2deg(off_axis));
  EXPECT_NEAR(rad2deg(*sums[0].aae_mean), 45.0, 0.5);
  EXPECT_NEAR(rad2deg(*sums[1].aae_mean), 45.0, 0.5);
  // The structure-based baseline recovers the planar motion from depth.
  EXPECT_LT(rad2deg(*sums[2].aae_mean), 0.1);
  EXPECT_DOUBLE_EQ(*sums[2].return_ratio, 1.0);
}

// Homes in one row of 16 share their currents' prepared views: two neighbouring homes of the
// room grid need 170 lookups (every view once) where a view per pair needed 2 + 338; homes in
// different rows prepare their currents apart (340). The first home's rows are the same both ways.
TEST_F(GridFieldTest, HomesInOneRowShareTheirCurrentsViews) {
  GridFieldOptions o;
  o.methods = {"alv"};
  o.threads = 2;
  const auto lookups = [&](const std::vector<std::string>& homes, std::vector<FieldRow>* rows) {
    const FeatureCache::Stats before = cache_->stats();  // the suite's cache: views extracted once
    *rows = computeGridField(*room_, homes, o, cache_, nullptr);
    return cache_->stats().hits + cache_->stats().misses - before.hits - before.misses;
  };
  std::vector<FieldRow> together, apart;
  EXPECT_EQ(lookups({"g_0_0", "g_1_0"}, &together), 170);
  EXPECT_EQ(lookups({"g_0_0", "g_9_16"}, &apart), 340);
  ASSERT_EQ(together.size(), 338u);
  ASSERT_EQ(apart.size(), 338u);
  together.resize(169);
  apart.resize(169);
  EXPECT_EQ(withoutTimes(together), withoutTimes(apart));
}

TEST_F(GridFieldTest, SameRowsForAnyThreadCount) {
  GridFieldOptions o = roomOptions();
  o.threads = 1;
  const auto one = computeGridField(*room_, {kRoomHome}, o, cache_, nullptr);
  o.threads = 2;
  const auto two = computeGridField(*room_, {kRoomHome}, o, cache_, nullptr);
  EXPECT_EQ(withoutTimes(one), withoutTimes(two));
}

// Each view is decoded and extracted once per row of 16 homes, not once per pair (--no-cache
// extracted the home 169 times): on lab-stereo's grid the cache is asked once per snapshot
// used (10 lookups for 16 pairs, where it was 32), and the rows equal those of fields computed
// one by one.
TEST_F(GridFieldTest, EachViewIsPreparedOncePerBlockOfPairs) {
  test::TempDir tmp;
  FeatureCache cache((tmp.path() / "once.sqlite").string());
  GridFieldOptions o;
  o.methods = {"hsv", "rigid"};
  o.threads = 2;
  const std::vector<std::string> homes = {"home", "g_0_0"};  // 8 currents each
  const auto rows = computeGridField(*lab_, homes, o, &cache, nullptr);
  ASSERT_EQ(rows.size(), 32u);
  const FeatureCache::Stats first = cache.stats();
  std::set<std::string> used;
  for (const FieldRow& r : rows) used.insert({r.home, r.current});
  EXPECT_EQ(used.size(), 10u);
  EXPECT_EQ(first.hits + first.misses, used.size());
  const auto again = computeGridField(*lab_, homes, o, &cache, nullptr);
  EXPECT_EQ(cache.stats().misses, first.misses);
  EXPECT_EQ(cache.stats().hits, first.hits + used.size());
  EXPECT_EQ(withoutTimes(again), withoutTimes(rows));
  std::vector<FieldRow> one_by_one;
  for (const std::string& h : homes) {
    auto part = computeGridField(*lab_, {h}, o, nullptr, nullptr);  // no cache at all
    for (auto& r : part) r.pair += static_cast<long long>(one_by_one.size() / o.methods.size());
    one_by_one.insert(one_by_one.end(), part.begin(), part.end());
  }
  EXPECT_EQ(withoutTimes(one_by_one), withoutTimes(rows));
}

TEST_F(GridFieldTest, ShardsTogetherAreTheWholeRun) {
  GridFieldOptions o;
  o.methods = {"hsv", "rigid"};
  const std::vector<std::string> homes = {"home", "g_0_0"};
  const auto all = computeGridField(*lab_, homes, o, cache_, nullptr);
  ASSERT_EQ(all.size(), (8u + 8u) * 2u);
  std::vector<FieldRow> joined;
  o.shards = 2;
  for (int k = 0; k < 2; ++k) {
    o.shard = k;
    const auto part = computeGridField(*lab_, homes, o, cache_, nullptr);
    EXPECT_EQ(part.size(), all.size() / 2);
    for (const auto& r : part) EXPECT_EQ(r.pair % 2, k);
    joined.insert(joined.end(), part.begin(), part.end());
  }
  std::stable_sort(joined.begin(), joined.end(), [](const FieldRow& a, const FieldRow& b) { return a.pair < b.pair; });
  EXPECT_EQ(withoutTimes(joined), withoutTimes(all));
}

TEST_F(GridFieldTest, JournalledPairsAreNotRecomputed) {
  GridFieldOptions o;
  o.methods = {"argyros", "alv"};
  o.threads = 1;  // two threads could both miss the home view at once and extract it twice
  const auto full = computeGridField(*room_, {kRoomHome}, o, cache_, nullptr);
  const std::string header = fieldRowsCsv({});
  test::TempDir dir;
  const auto path = dir.path() / "field.journal";
  const std::string fp = gridFieldFingerprint(*room_, {kRoomHome}, o);
  {
    // Every pair but 5 and 77, with a marker no computation gives (kept = 99999).
    Journal j(path, fp);
    for (long long k = 0; k < 169; ++k) {
      if (k == 5 || k == 77) continue;
      std::vector<FieldRow> rows(full.begin() + 2 * k, full.begin() + 2 * k + 2);
      for (auto& r : rows) r.kept = 99999;
      j.record(k, fieldRowsCsv(rows).substr(header.size()));
    }
  }
  Journal j(path, fp);
  EXPECT_EQ(j.resumed(), 167u);
  FeatureCache fresh((dir.path() / "fresh.sqlite").string());
  const auto rows = computeGridField(*room_, {kRoomHome}, o, &fresh, &j);
  ASSERT_EQ(rows.size(), full.size());
  for (const auto& r : rows) EXPECT_EQ(r.kept == 99999, r.pair != 5 && r.pair != 77) << r.pair;
  // Only the two missing pairs were extracted: the home and two current views.
  EXPECT_EQ(fresh.stats().misses, 3);
  EXPECT_EQ(j.done().size(), 169u);  // the computed pairs were journalled too
  for (long long k : {5LL, 77LL})
    for (int m = 0; m < 2; ++m)
      EXPECT_EQ(withoutTimes({rows[static_cast<size_t>(2 * k + m)]}),
                withoutTimes({full[static_cast<size_t>(2 * k + m)]}));
}

TEST_F(GridFieldTest, CancelledRunResumesToTheSameRows) {
  GridFieldOptions o;
  o.methods = {"hsv", "rigid"};
  o.threads = 1;
  const std::vector<std::string> homes = {"home", "g_2_2"};
  const auto fresh = computeGridField(*lab_, homes, o, cache_, nullptr);
  test::TempDir dir;
  const auto path = dir.path() / "field.journal";
  const std::string fp = gridFieldFingerprint(*lab_, homes, o);
  CancelFlag stop{false};
  {
    Journal j(path, fp);
    const JobContext ctx(&stop, [&](double f, std::string_view) {
      if (f >= 0.25) stop = true;  // a quarter done: "Ctrl-C"
    });
    EXPECT_THROW(computeGridField(*lab_, homes, o, cache_, &j, ctx), Cancelled);
    EXPECT_GE(j.done().size(), 4u);
    EXPECT_LT(j.done().size(), 16u);
  }
  Journal j(path, fp);
  EXPECT_GE(j.resumed(), 4u);
  const auto resumed = computeGridField(*lab_, homes, o, cache_, &j);
  // Bit-identical values (every row goes through its CSV text, journalled or not).
  EXPECT_EQ(withoutTimes(resumed), withoutTimes(fresh));
}

TEST_F(GridFieldTest, FingerprintNamesTheComputation) {
  const GridFieldOptions o = roomOptions();
  const std::string base = gridFieldFingerprint(*room_, {kRoomHome}, o);
  EXPECT_EQ(base, gridFieldFingerprint(*room_, {kRoomHome}, o));
  GridFieldOptions threads = o;
  threads.threads = 7;
  EXPECT_EQ(base, gridFieldFingerprint(*room_, {kRoomHome}, threads));  // results do not depend on it
  GridFieldOptions methods = o;
  methods.methods.pop_back();
  EXPECT_NE(base, gridFieldFingerprint(*room_, {kRoomHome}, methods));
  GridFieldOptions option = o;
  option.homing.argyros.max_pairs = 100;
  EXPECT_NE(base, gridFieldFingerprint(*room_, {kRoomHome}, option));
  GridFieldOptions unused = o;
  unused.homing.rigid.min_inliers = 9;  // rigid is not run: the same computation
  EXPECT_EQ(base, gridFieldFingerprint(*room_, {kRoomHome}, unused));
  GridFieldOptions features = o;
  features.features.extractor.max_features = 17;
  EXPECT_NE(base, gridFieldFingerprint(*room_, {kRoomHome}, features));
  GridFieldOptions shard = o;
  shard.shards = 2;
  EXPECT_NE(base, gridFieldFingerprint(*room_, {kRoomHome}, shard));
  EXPECT_NE(base, gridFieldFingerprint(*room_, {"g_0_0"}, o));
  EXPECT_NE(base, gridFieldFingerprint(*lab_, {kRoomHome}, o));
  // Other sensor readings (--compass-from-truth, --imu-from-truth replace them) are another
  // computation: room-panorama's compass is exact, so take it away instead.
  Dataset no_compass = *room_;
  for (Snapshot& s : no_compass.snapshots) s.compass.reset();
  EXPECT_NE(base, gridFieldFingerprint(no_compass, {kRoomHome}, o));
  Dataset other_imu = *room_;
  other_imu.snapshots[3].imu = Tilt{0.01, -0.02};
  EXPECT_NE(base, gridFieldFingerprint(other_imu, {kRoomHome}, o));
}

TEST_F(GridFieldTest, BadInputIsNamed) {
  GridFieldOptions o;
  o.methods = {"alv"};
  auto message = [&](const std::vector<std::string>& homes, const GridFieldOptions& opt) -> std::string {
    try {
      computeGridField(*lab_, homes, opt, cache_, nullptr);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message({"nowhere"}, o).find("'nowhere'"), std::string::npos);
  EXPECT_NE(message({"home", "home"}, o).find("twice"), std::string::npos);
  EXPECT_NE(message({}, o).find("no home"), std::string::npos);
  GridFieldOptions bad = o;
  bad.methods = {"alv", "teleport"};
  EXPECT_NE(message({"home"}, bad).find("teleport"), std::string::npos);
  bad = o;
  bad.methods.clear();
  EXPECT_NE(message({"home"}, bad).find("methods"), std::string::npos);
  bad = o;
  bad.shards = 2;
  bad.shard = 2;
  EXPECT_NE(message({"home"}, bad).find("shard"), std::string::npos);
  bad = o;
  bad.features.view = "sky";
  EXPECT_NE(message({"home"}, bad).find("sky"), std::string::npos);
  EXPECT_EQ(o.check(), "");
}

}  // namespace
}  // namespace hl
