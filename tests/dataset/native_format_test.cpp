#include <gtest/gtest.h>

#include <map>
#include <string_view>
#include <vector>

#include "dataset/load.h"
#include "dataset/native_format.h"
#include "dataset_fixtures.h"
#include "geometry/angles.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

namespace fs = std::filesystem;

// The GUI's Open shows this progress and its Cancel stops the load between snapshots.
TEST(NativeFormat, LoadingReportsProgressPerSnapshotAndCancels) {
  test::TempDir tmp;
  const auto dir = test::writeSmallDataset(tmp.path());
  std::vector<double> fractions;
  const Dataset ds = loadDataset(dir, LoadOptions{}, JobContext(nullptr, [&](double f, std::string_view what) {
                                   EXPECT_EQ(what, "checking files");
                                   fractions.push_back(f);
                                 }));
  EXPECT_EQ(fractions, (std::vector<double>{1.0 / 3, 2.0 / 3, 1.0}));
  CancelFlag cancel{false};
  int reports = 0;
  EXPECT_THROW(loadDataset(dir, LoadOptions{},
                           JobContext(&cancel,
                                      [&](double, std::string_view) {
                                        ++reports;
                                        cancel = true;
                                      })),
               Cancelled);
  EXPECT_EQ(reports, 1);  // stopped before the second snapshot's files
}

TEST(NativeFormat, RoundTripKeepsEveryField) {
  test::TempDir tmp;
  const auto dir = test::writeSmallDataset(tmp.path());
  const Dataset ds = loadDataset(dir);
  EXPECT_EQ(ds.format, "native");
  EXPECT_EQ(ds.name, "small");
  ASSERT_EQ(ds.views.size(), 4u);
  EXPECT_EQ(ds.views[0].kind, ViewKind::Panorama);
  EXPECT_EQ(ds.views[1].kind, ViewKind::StereoStrip);
  EXPECT_EQ(ds.views[1].strip.sub_images.size(), 5u);
  EXPECT_NEAR(ds.views[1].strip.pans[0], fangLyonsStripPans()[0], 1e-12);
  EXPECT_NEAR(ds.views[1].mount.position.x(), 0.1, 1e-12);
  EXPECT_NEAR(ds.views[0].panorama.elevation(3.0), test::smallDatasetMeta().views[0].panorama.elevation(3.0), 1e-12);
  ASSERT_TRUE(ds.grid);
  EXPECT_EQ(ds.grid->nx, 2);
  ASSERT_EQ(ds.snapshots.size(), 3u);
  const Snapshot& h = ds.snapshots[0];
  EXPECT_EQ(h.id, "home");
  EXPECT_EQ(h.set, "home");
  ASSERT_TRUE(h.ground_truth);
  EXPECT_NEAR(h.ground_truth->tilt.roll, deg2rad(20), 1e-12);
  ASSERT_TRUE(h.sonar);
  EXPECT_NEAR((*h.sonar)[15], 2.0, 1e-12);
  const Snapshot& r = ds.snapshots[2];
  EXPECT_EQ(r.set, "route-a");
  EXPECT_FALSE(r.sonar);
  EXPECT_FALSE(r.cell);
  EXPECT_NEAR(*r.timestamp, 2.5, 1e-12);
  EXPECT_NEAR(*r.compass, deg2rad(10), 1e-12);
  EXPECT_EQ(ds.sets(), (std::vector<std::string>{"home", "current", "route-a"}));

  const auto views = loadViews(ds, ds.snapshots[1]);
  ASSERT_EQ(views.size(), 4u);
  EXPECT_EQ(views[1].image.size(), cv::Size(80, 12));
  ASSERT_FALSE(views[2].depth.empty());
  EXPECT_NEAR(views[2].depth.at<float>(5, 5), 1.5f, 1e-6);
  EXPECT_EQ(views[2].depth.at<float>(0, 0), 0.0f);  // no reading stays no reading
  EXPECT_TRUE(views[3].depth.empty());
  EXPECT_TRUE(validateDataset(ds).ok());
}

TEST(NativeFormat, SerialisationIsStable) {
  test::TempDir tmp;
  const auto dir = test::writeSmallDataset(tmp.path());
  const Dataset ds = loadDataset(dir);
  EXPECT_EQ(nativeCsv(ds), test::readText(dir / "snapshots.csv"));
  EXPECT_EQ(nativeYaml(ds), test::readText(dir / "dataset.yaml"));
}

TEST(NativeWriter, LeavesNothingWhenNotCommitted) {
  test::TempDir tmp;
  const auto dest = tmp.path() / "never";
  fs::path partial;
  {
    NativeWriter w(dest, test::smallDatasetMeta());
    partial = w.partialDir();
    EXPECT_TRUE(fs::exists(partial));
  }
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_FALSE(fs::exists(dest));
}

TEST(NativeWriter, RefusesExistingDestinationUnlessOverwriting) {
  test::TempDir tmp;
  const auto dir = test::writeSmallDataset(tmp.path());
  EXPECT_THROW(NativeWriter(dir, test::smallDatasetMeta()), std::runtime_error);
  EXPECT_NO_THROW(NativeWriter(dir, test::smallDatasetMeta(), true));
  EXPECT_TRUE(fs::exists(dir / "dataset.yaml"));  // an uncommitted overwrite keeps the old copy
}

TEST(NativeWriter, RejectsBadIdsAndEmptyDatasets) {
  test::TempDir tmp;
  NativeWriter w(tmp.path() / "x", test::smallDatasetMeta());
  Snapshot s;
  s.id = "../evil";
  EXPECT_THROW(w.add(s, {}), std::invalid_argument);
  EXPECT_THROW(w.commit(), std::runtime_error);
}

TEST(NativeFormat, ReadsFilesInPlaceWithoutChangingThem) {
  test::TempDir tmp;
  const auto dir = test::writeSmallDataset(tmp.path());
  std::map<std::string, fs::file_time_type> before;
  for (const auto& e : fs::directory_iterator(dir)) before[e.path().filename().string()] = e.last_write_time();
  const Dataset ds = loadDataset(dir);
  (void)validateDataset(ds);
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++n;
    ASSERT_TRUE(before.count(e.path().filename().string()));
    EXPECT_EQ(before[e.path().filename().string()], e.last_write_time());
  }
  EXPECT_EQ(n, before.size());
}

}  // namespace
}  // namespace hl
