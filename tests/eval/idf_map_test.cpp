// The image difference map (eval/idf_map.h): zero at home and growing away from it on
// room-panorama, and clear errors for what it cannot map.
#include <gtest/gtest.h>

#include "dataset/load.h"
#include "eval/idf_map.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

TEST(IdfMap, ZeroAtHomeAndLargerFarAway) {
  const Dataset ds = loadDataset(test::sourceRoot() / "datasets/room-panorama");
  const IdfMap m = idfMap(ds, "g_4_8", "", RidfOptions{});
  ASSERT_EQ(m.values.size(), 170u);
  EXPECT_NEAR(*m.at({4, 8}), 0.0, 1e-12);
  EXPECT_LT(*m.at({4, 9}), *m.at({4, 16}));  // a neighbour differs less than the far end
  EXPECT_NEAR(m.min, 0.0, 1e-12);
  EXPECT_FALSE(m.at({-1, 0}));
  EXPECT_FALSE(m.at({10, 0}));
}

TEST(IdfMap, RefusesWhatItCannotMap) {
  const Dataset room = loadDataset(test::sourceRoot() / "datasets/room-panorama");
  EXPECT_THROW(idfMap(room, "nope", "", {}), std::invalid_argument);
  EXPECT_THROW(idfMap(room, "g_4_8", "no-such-view", {}), std::invalid_argument);
  RidfOptions bad;
  bad.prep.sky_rows = 0.7;
  bad.prep.ground_rows = 0.7;
  EXPECT_THROW(idfMap(room, "g_4_8", "", bad), std::invalid_argument);
  const Dataset strips = loadDataset(test::sourceRoot() / "datasets/lab-stereo");
  try {
    idfMap(strips, "home", "", {});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("panorama"), std::string::npos) << e.what();
  }
  Dataset no_grid = room;
  no_grid.grid.reset();
  EXPECT_THROW(idfMap(no_grid, "g_4_8", "", {}), DatasetError);
}

}  // namespace
}  // namespace hl
