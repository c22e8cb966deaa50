// Pan-stacked grids written by the simulator: per cell one rgbd view per pan, assembled
// into a stereo strip that must equal the simulator's own strip of the same spec.
#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>

#include <opencv2/core.hpp>

#include "dataset/import_pan_stack.h"
#include "dataset/load.h"
#include "geometry/angles.h"
#include "import_fixtures.h"
#include "sim/render.h"
#include "sim/world.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

// `f_times_b` > 0: disparity files, whose 1/16 px steps allow t^2 / (32 f B) of error at depth t.
void expectMatchesSimulator(const test::PanStackLayout& layout, double f_times_b) {
  test::TempDir tmp;
  const auto dir = test::writePanStack(tmp.path() / "stack", layout);
  const auto before = test::snapshotFiles(dir);
  const Dataset ds = loadDataset(dir);
  EXPECT_EQ(ds.format, "pan-stack");
  ASSERT_EQ(ds.views.size(), 1u);
  const ViewSpec& spec = ds.views[0];
  EXPECT_EQ(spec.kind, ViewKind::StereoStrip);
  ASSERT_EQ(spec.strip.sub_images.size(), layout.pans_deg.size());
  EXPECT_NEAR(spec.strip.pans[0], deg2rad(layout.pans_deg[0]), 1e-12);
  EXPECT_EQ(spec.imageSize(), cv::Size(layout.w * static_cast<int>(layout.pans_deg.size()), layout.h));
  ASSERT_EQ(ds.snapshots.size(), static_cast<size_t>(layout.nx * layout.ny));
  ASSERT_TRUE(ds.grid);
  EXPECT_EQ(ds.grid->nx, layout.nx);
  const World world = makeWorld("lab");
  for (const Snapshot& s : ds.snapshots) {
    const auto views = loadViews(ds, s);
    ASSERT_EQ(views.size(), 1u);
    const Pose truth = test::panStackPose(s.cell->i, s.cell->j);
    EXPECT_NEAR(s.ground_truth->x, truth.x, 1e-12);
    const View sim = render(world, spec, truth, {1, 1});
    EXPECT_EQ(cv::norm(views[0].image, sim.image, cv::NORM_INF), 0.0) << s.id;  // measured: identical
    int compared = 0, bad = 0;
    for (int r = 0; r < sim.depth.rows; ++r)
      for (int c = 0; c < sim.depth.cols; ++c) {
        const float t = sim.depth.at<float>(r, c), d = views[0].depth.at<float>(r, c);
        if (t <= 0) continue;
        ++compared;
        const double tol = f_times_b > 0 ? 1.05 * t * t / (32 * f_times_b) + 1e-4 : 0.0005 + 1e-6;
        if (std::abs(d - t) > tol) ++bad;
      }
    EXPECT_GT(compared, 0);
    EXPECT_EQ(bad, 0) << s.id;
  }
  EXPECT_EQ(test::snapshotFiles(dir), before);
}

TEST(ImportPanStack, DepthImagesAssembleToTheSimulatorsStrip) { expectMatchesSimulator({}, 0.0); }

TEST(ImportPanStack, DisparityImages) {
  test::PanStackLayout l;
  l.disparity = true;
  l.nx = 1;
  expectMatchesSimulator(l, 0.1 * (l.w / 2.0) / std::tan(deg2rad(30.0)));  // baseline 0.1 m, 60 deg hfov
}

TEST(ImportPanStack, MissingPanImageNamesTheFile) {
  test::TempDir tmp;
  const auto dir = test::writePanStack(tmp.path() / "stack");
  std::filesystem::remove(dir / "img_1_0_-60.png");
  try {
    loadDataset(dir);
    FAIL();
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("img_1_0_-60.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hl
