// BoB robotics ImageDatabase: the two real samples and written variants.
#include <gtest/gtest.h>

#include "dataset/import_bob.h"
#include "dataset/load.h"
#include "geometry/angles.h"
#include "import_fixtures.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

namespace fs = std::filesystem;

TEST(ImportBob, SensorsFromTruthForAGridWithOneHeading) {
  HL_REQUIRE_SHARED(dir, "bob-example_grid");
  LoadOptions o;
  EXPECT_FALSE(loadDataset(dir, o).snapshots[0].compass);  // the database records none
  o.compass_from_truth = true;
  o.imu_from_truth = true;
  const Dataset ds = loadDataset(dir, o);
  for (const Snapshot& s : ds.snapshots) {
    ASSERT_TRUE(s.compass && s.imu) << s.id;
    EXPECT_EQ(*s.compass, s.ground_truth->heading);
    EXPECT_EQ(s.imu->roll, s.ground_truth->tilt.roll);
  }
  // Nothing to take them from: the error names the option.
  test::TempDir tmp;
  cv::Mat depth;
  double fx = 0;
  const fs::path pair = test::writeStereoPair(tmp.path() / "pair", 64, 48, 0.1, &depth, &fx);  // no ground truth
  try {
    loadDataset(pair, o);
    FAIL();
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("--compass-from-truth"), std::string::npos) << e.what();
  }
}

TEST(ImportBob, GridSample) {
  HL_REQUIRE_SHARED(dir, "bob-example_grid");
  const auto before = test::snapshotFiles(dir);
  const Dataset ds = loadDataset(dir);
  EXPECT_EQ(ds.format, "bob");
  ASSERT_EQ(ds.views.size(), 1u);
  EXPECT_EQ(ds.views[0].kind, ViewKind::Panorama);
  EXPECT_EQ(ds.views[0].imageSize(), cv::Size(720, 150));
  EXPECT_FALSE(ds.views[0].panorama.elevation.defined());
  ASSERT_TRUE(ds.grid);
  EXPECT_EQ(ds.grid->nx, 2);
  EXPECT_EQ(ds.grid->ny, 2);
  EXPECT_DOUBLE_EQ(ds.grid->spacing.x(), 1.0);
  ASSERT_EQ(ds.snapshots.size(), 4u);
  const Snapshot* s = ds.find("g_1_0");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->set, kSetCurrent);
  ASSERT_TRUE(s->cell);
  EXPECT_EQ(s->cell->i, 1);
  EXPECT_DOUBLE_EQ(s->ground_truth->x, 1.0);
  EXPECT_DOUBLE_EQ(s->ground_truth->y, 0.0);
  EXPECT_DOUBLE_EQ(s->ground_truth->z, 0.01);
  EXPECT_NEAR(s->ground_truth->heading, deg2rad(90), 1e-12);  // BoB heading 0 = +Y
  EXPECT_TRUE(validateDataset(ds).ok());
  EXPECT_EQ(test::snapshotFiles(dir), before);
}

TEST(ImportBob, RouteSampleHeadingIsClockwiseFromY) {
  HL_REQUIRE_SHARED(dir, "bob-example_route");
  const Dataset ds = loadDataset(dir, "bob");
  ASSERT_EQ(ds.snapshots.size(), 3u);
  EXPECT_FALSE(ds.grid);
  EXPECT_EQ(ds.sets(), std::vector<std::string>{"bob-example_route"});
  EXPECT_EQ(ds.snapshots[0].id, "r_00000");
  // The route's direction of travel is the heading: that fixes BoB's convention.
  const Pose a = *ds.snapshots[1].ground_truth, b = *ds.snapshots[2].ground_truth;
  const double travel = std::atan2(b.y - a.y, b.x - a.x);
  EXPECT_NEAR(angleDiff(travel, b.heading), 0.0, deg2rad(1.0));
  EXPECT_NEAR(ds.snapshots[0].ground_truth->x, 6.3, 1e-12);
  const auto views = loadViews(ds, ds.snapshots[0]);
  EXPECT_EQ(views[0].image.size(), cv::Size(720, 150));
}

TEST(ImportBob, MetadataWithOpenCvDirectiveAndMatrixTags) {
  const std::string text =
      "%YAML:1.0\n---\nmetadata:\n   type: grid\n   grid:\n      beginAtMM: [ -500., 0., 10. ]\n"
      "      separationMM: [ 250., 500., 0. ]\n      size: [ 3, 2, 1 ]\n   camera:\n      name: pixpro\n"
      "      resolution: [ 360, 75 ]\n      isPanoramic: 1\n      matrix: !!opencv-matrix\n         rows: 1\n"
      "         cols: 2\n         dt: d\n         data: [ 1., 2. ]\n   needsUnwrapping: 0\n   isGreyscale: 1\n";
  const BobMetadata md = parseBobMetadata(text, "m.yaml");
  EXPECT_TRUE(md.grid);
  EXPECT_EQ(md.size[0], 3);
  EXPECT_DOUBLE_EQ(md.begin_mm[0], -500.0);
  EXPECT_EQ(md.width, 360);
  EXPECT_TRUE(md.panoramic);
  EXPECT_TRUE(md.greyscale);
}

TEST(ImportBob, EntriesWithNanPosesAndExtraColumns) {
  const std::string text =
      "X [mm], Y [mm], Z [mm], Heading [degrees], Filename, Timestamp [ms], Pitch [degrees], Roll [degrees]\n"
      "nan, nan, nan, nan, a.png, 0, , \n"
      "1000, 2000, 0, 90, b.png, 10, 2, -3\n";
  const auto e = parseBobEntries(text, "e.csv", false);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_FALSE(e[0].pose);
  ASSERT_TRUE(e[1].pose);
  EXPECT_NEAR(e[1].pose->heading, 0.0, 1e-12);  // 90 deg clockwise from +Y = +X
  EXPECT_NEAR(e[1].pose->tilt.pitch, deg2rad(2), 1e-12);
  EXPECT_NEAR(e[1].pose->tilt.roll, deg2rad(-3), 1e-12);
}

}  // namespace
}  // namespace hl
