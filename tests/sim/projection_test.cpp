#include "sim/projection.h"

#include <gtest/gtest.h>

#include "geometry/angles.h"
#include "sim/views.h"

namespace hl {
namespace {

std::vector<ViewSpec> allSpecs() {
  ViewSpec tilted = simRgbdSpec(320, 240);
  tilted.mount.pan = 0.3;
  tilted.mount.tilt = 0.2;
  tilted.mount.position = {0.1, -0.05, 0.5};
  return {simStripSpec(160, 120), simPanoramaSpec(360, 75), simRgbdSpec(320, 240), simOmniRawSpec(240), tilted};
}

// project(ray(px)) is the same direction; and the same pixel except in strip overlaps,
// where the more central sub-image is chosen.
TEST(Projection, InvertsViewSpecRay) {
  for (const ViewSpec& spec : allSpecs()) {
    const cv::Size s = spec.imageSize();
    int checked = 0;
    for (double v = -0.4; v < s.height - 0.5; v += s.height / 13.7) {
      for (double u = -0.4; u < s.width - 0.5; u += s.width / 29.3) {
        const auto ray = spec.ray({u, v});
        if (!ray) continue;
        const Eigen::Vector3d p = spec.mount.position + 3.0 * *ray;
        const auto px = projectToPixel(spec, p);
        ASSERT_TRUE(px) << spec.name << " " << u << "," << v;
        const auto back = spec.ray(*px);
        ASSERT_TRUE(back);
        EXPECT_LT((*back - *ray).norm(), 1e-9) << spec.name;
        const bool overlap = spec.kind == ViewKind::StereoStrip && spec.subImageOf(u) != spec.subImageOf(px->x);
        if (!overlap) {
          EXPECT_NEAR(px->x, u, 1e-6) << spec.name << " v=" << v;
          EXPECT_NEAR(px->y, v, 1e-6) << spec.name << " u=" << u;
        }
        ++checked;
      }
    }
    EXPECT_GT(checked, 100) << spec.name;
  }
}

TEST(Projection, OutsideTheViewIsNullopt) {
  const ViewSpec rgbd = simRgbdSpec();
  EXPECT_FALSE(projectToPixel(rgbd, {-1, 0, 0.4}));  // behind
  EXPECT_FALSE(projectToPixel(rgbd, {1, 5, 0.4}));   // far outside the 60 degree fov
  const ViewSpec pano = simPanoramaSpec();
  EXPECT_FALSE(projectToPixel(pano, {1, 0, 5}));    // above +30 degrees
  EXPECT_TRUE(projectToPixel(pano, {-1, 0, 0.4}));  // behind is fine for a panorama
  EXPECT_FALSE(projectToPixel(pano, pano.mount.position));
  const ViewSpec omni = simOmniRawSpec();
  EXPECT_FALSE(projectToPixel(omni, {1, 0, -5}));  // below -30 degrees
}

TEST(Projection, ForwardIsTheImageCentre) {
  const auto strip = simStripSpec();
  const auto px = projectDirection(strip, {1, 0, 0});
  ASSERT_TRUE(px);
  EXPECT_NEAR(px->x, 2 * 320 + 159.5, 1e-9);
  EXPECT_NEAR(px->y, 119.5, 1e-9);
  const auto pano = projectDirection(simPanoramaSpec(), {1, 0, 0});
  ASSERT_TRUE(pano);
  EXPECT_NEAR(pano->x, 359.5, 1e-9);
  EXPECT_NEAR(pano->y, 74.5, 1e-9);
  const auto omni = projectDirection(simOmniRawSpec(), {0, 1, 0});  // left: image left of centre
  ASSERT_TRUE(omni);
  EXPECT_LT(omni->x, 239.5 - 40);
  EXPECT_NEAR(omni->y, 239.5, 1e-9);
}

}  // namespace
}  // namespace hl
