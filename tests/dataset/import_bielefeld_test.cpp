// Bielefeld-style grids, written from the simulator's room-grid (10 x 17 cells at 0.3 m).
#include <gtest/gtest.h>

#include "dataset/import_bielefeld.h"
#include "dataset/load.h"
#include "import_fixtures.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

namespace fs = std::filesystem;

TEST(ImportBielefeld, FileNames) {
  auto b = parseBielefeldName("3_16.pgm");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->i, 3);
  EXPECT_EQ(b->j, 16);
  b = parseBielefeldName("cv_0_2_day.pgm");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->suffix, "day");
  for (const char* bad :
       {"3_16.png", "a_1.pgm", "1_2_3.pgm", "cv_1_2_.pgm", "-1_2.pgm", "1__2.pgm", "cv_1_2_a b.pgm", "9999999_1.pgm"})
    EXPECT_FALSE(parseBielefeldName(bad)) << bad;
}

TEST(ImportBielefeld, FullRoomGridWithVariants) {
  test::TempDir tmp;
  const auto dir = test::writeBielefeldGrid(tmp.path() / "original", 72, 12, {"night"});
  const auto before = test::snapshotFiles(dir);
  const Dataset ds = loadDataset(dir);
  EXPECT_EQ(ds.format, "bielefeld");
  ASSERT_TRUE(ds.grid);
  EXPECT_EQ(ds.grid->nx, 10);
  EXPECT_EQ(ds.grid->ny, 17);
  EXPECT_DOUBLE_EQ(ds.grid->spacing.x(), 0.3);
  EXPECT_EQ(ds.snapshots.size(), 2u * 170u);
  EXPECT_EQ(ds.views[0].imageSize(), cv::Size(72, 12));
  EXPECT_TRUE(ds.views[0].panorama.elevation.defined());
  const Snapshot* s = ds.find("g_9_16");
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->ground_truth->x, -1.35 + 9 * 0.3, 1e-12);
  EXPECT_NEAR(s->ground_truth->y, -2.4 + 16 * 0.3, 1e-12);
  ASSERT_TRUE(ds.find("night_0_0"));
  EXPECT_EQ(ds.find("night_0_0")->set, "night");
  const auto v = loadViews(ds, *s);
  EXPECT_EQ(v[0].image.type(), CV_8UC1);
  EXPECT_EQ(test::snapshotFiles(dir), before);
}

TEST(ImportBielefeld, SpacingFromOptionWinsAndIsRequired) {
  test::TempDir tmp;
  const auto dir = test::writeBielefeldGrid(tmp.path() / "g", 36, 8, {}, false);
  try {
    loadDataset(dir);
    FAIL() << "no spacing";
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("--spacing"), std::string::npos) << e.what();
  }
  LoadOptions o;
  o.spacing_m = 0.25;
  const Dataset ds = loadDataset(dir, o);
  EXPECT_DOUBLE_EQ(ds.grid->spacing.y(), 0.25);
  EXPECT_NEAR(ds.find("g_0_4")->ground_truth->y, 1.0, 1e-12);
  o.spacing_m = -1;
  EXPECT_THROW(loadDataset(dir, o), DatasetError);
}

}  // namespace
}  // namespace hl
