// Raw catadioptric images unwrapped and compared with the simulator's panoramas of the same pose.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "dataset/import_omni.h"
#include "dataset/load.h"
#include "geometry/angles.h"
#include "import_fixtures.h"
#include "sim/render.h"
#include "sim/views.h"
#include "sim/world.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

double ncc(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat fa, fb;
  cv::cvtColor(a, fa, cv::COLOR_BGR2GRAY);
  cv::cvtColor(b, fb, cv::COLOR_BGR2GRAY);
  fa.convertTo(fa, CV_64F);
  fb.convertTo(fb, CV_64F);
  fa -= cv::mean(fa)[0];
  fb -= cv::mean(fb)[0];
  return fa.dot(fb) / std::sqrt(fa.dot(fa) * fb.dot(fb));
}

TEST(ImportOmni, UnwrappedMatchesSimulatorPanorama) {
  test::TempDir tmp;
  const std::vector<Pose> poses = {Pose{.x = 0.3, .y = -0.2, .heading = deg2rad(25)},
                                   Pose{.x = -0.6, .y = 0.4, .heading = deg2rad(-100)}};
  const int pw = 360, ph = 60;
  const auto dir = test::writeOmniFolder(tmp.path() / "omni", 400, poses, pw, ph);
  const auto before = test::snapshotFiles(dir);
  const Dataset ds = loadDataset(dir);
  EXPECT_EQ(ds.format, "omni-raw");
  ASSERT_EQ(ds.views.size(), 2u);
  EXPECT_EQ(ds.views[0].kind, ViewKind::OmniRaw);
  EXPECT_EQ(ds.views[1].kind, ViewKind::Panorama);
  EXPECT_EQ(ds.views[1].imageSize(), cv::Size(pw, ph));
  EXPECT_NEAR(rad2deg(ds.views[1].panorama.elevation(-0.5)), 30.0, 1e-6);
  EXPECT_NEAR(rad2deg(ds.views[1].panorama.elevation(ph - 0.5)), -30.0, 1e-6);
  const World world = makeWorld("lab");
  ViewSpec pano = simPanoramaSpec(pw, ph);
  for (size_t i = 0; i < poses.size(); ++i) {
    const auto views = loadViews(ds, ds.snapshots[i]);
    const View sim = render(world, pano, poses[i], {2, 1});
    const double c = ncc(views[1].image, sim.image);
    std::cout << "[ measured ] unwrapped omni vs simulated panorama, pose " << i << ": NCC " << c << "\n";
    EXPECT_GT(c, 0.94);  // measured (this test): 0.946 and 0.947
  }
  EXPECT_TRUE(validateDataset(ds).ok());
  EXPECT_EQ(test::snapshotFiles(dir), before);
}

TEST(ImportOmni, NonMonotonicElevationIsRefused) {
  OmniRawModel m;
  m.width = m.height = 100;
  m.cx = m.cy = 49.5;
  m.r_inner = 10;
  m.r_outer = 48;
  m.elevation.coeffs = {0.0, 0.0, 0.001, -0.00005};  // rises then falls
  EXPECT_THROW(omniPanoramaModel(m), std::invalid_argument);
  m.elevation.coeffs = {-0.5, 0.02};
  const PanoramaModel p = omniPanoramaModel(m);
  EXPECT_EQ(p.width % 8, 0);
  EXPECT_EQ(p.height, 38);
}

}  // namespace
}  // namespace hl
