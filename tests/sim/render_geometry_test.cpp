// Geometric truth of the renderer: depth against analytic plane distances, and marker
// positions against ViewSpec geometry, for every view kind and for tilted poses.
#include <cmath>

#include <gtest/gtest.h>

#include "geometry/angles.h"
#include "sim/projection.h"
#include "sim/render.h"
#include "sim/views.h"
#include "sim_test_util.h"

namespace hl {
namespace {

std::vector<ViewSpec> specs() {
  return {simStripSpec(160, 120), simPanoramaSpec(360, 90), simRgbdSpec(320, 240), simOmniRawSpec(240)};
}

Eigen::Vector3d dirOf(double bearing, double elevation) {
  return {std::cos(elevation) * std::cos(bearing), std::cos(elevation) * std::sin(bearing), std::sin(elevation)};
}

bool isPinhole(ViewKind k) { return k == ViewKind::StereoStrip || k == ViewKind::Rgbd || k == ViewKind::Mono; }

// Optical axis (robot frame) of the sub-image a column belongs to, from the mount and pans.
Eigen::Vector3d opticalAxis(const ViewSpec& s, double u) {
  const double pan = s.kind == ViewKind::StereoStrip ? s.strip.pans[static_cast<size_t>(s.subImageOf(u))] : 0.0;
  return rotZ(s.mount.pan + pan) * rotY(s.mount.tilt) * Eigen::Vector3d::UnitX();
}

// A wall x = D in the world; depth of every pixel must match the ray-plane distance.
TEST(RenderGeometry, DepthOfAPlaneIsAnalytic) {
  const double D = 3.0;
  World w;
  w.addRect({D, -1000, -1000}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 2000, 2000, w.nextProcedural());
  for (const Pose& pose : {Pose{}, Pose{.x = 0.4, .y = -0.3, .heading = 0.35, .tilt = {0.1, -0.15}, .z = 0.05}}) {
    for (const ViewSpec& spec : specs()) {
      const View v = render(w, spec, pose, {.supersample = 2, .threads = 2});
      ASSERT_EQ(v.depth.type(), CV_32FC1);
      ASSERT_EQ(v.depth.size(), spec.imageSize());
      const Eigen::Vector3d cam = pose.robotToWorld(spec.mount.position);
      int hits = 0;
      for (int r = 0; r < v.depth.rows; ++r) {
        for (int c = 0; c < v.depth.cols; ++c) {
          const float d = v.depth.at<float>(r, c);
          const auto ray = spec.ray({double(c), double(r)});
          if (!ray) {
            ASSERT_EQ(d, 0.0f) << spec.name << " outside the omni ring";
            continue;
          }
          const Eigen::Vector3d dw = pose.rotation() * *ray;
          if (dw.x() < 0.02) {
            if (dw.x() <= 0) {
              ASSERT_EQ(d, 0.0f) << spec.name << " looking away from the plane";
            }
            continue;
          }
          const double t = (D - cam.x()) / dw.x();
          const double expected = isPinhole(spec.kind) ? t * ray->dot(opticalAxis(spec, c)) : t;
          ASSERT_NEAR(d, expected, 1e-4 * expected) << spec.name << " at " << c << "," << r;
          ++hits;
        }
      }
      EXPECT_GT(hits, static_cast<int>(v.depth.total() / 4)) << spec.name;
      // The depth reconstructs the hit point on the plane.
      const cv::Point2d mid(spec.imageSize().width / 2.0, spec.imageSize().height * 0.3);
      if (const auto p = v.point(mid)) {
        EXPECT_NEAR(pose.robotToWorld(*p).x(), D, 1e-4 * D) << spec.name;
      }
    }
  }
}

struct MarkerCase {
  double bearing, elevation, dist;  // robot frame direction from the camera
};

// Renders a marker placed along a robot-frame direction (from the level pose) and returns
// measured and predicted pixel under `pose`.
void checkMarker(const ViewSpec& spec, const Pose& place_pose, const Pose& pose, const MarkerCase& m, double px_angle,
                 cv::Point2d* measured_out = nullptr) {
  const Eigen::Vector3d cam = place_pose.robotToWorld(spec.mount.position);
  Eigen::Vector3d centre;
  const World w = test::markerWorld(cam, place_pose.rotation() * dirOf(m.bearing, m.elevation), m.dist,
                                    m.dist * px_angle * 8.0, &centre);
  const View v = render(w, spec, pose, {.supersample = 4, .threads = 2});
  const auto measured = test::brightCentroid(v.image);
  const auto predicted = projectToPixel(spec, pose.worldToRobot(centre));
  ASSERT_TRUE(measured) << spec.name;
  ASSERT_TRUE(predicted) << spec.name;
  EXPECT_NEAR(measured->x, predicted->x, 0.5) << spec.name << " bearing " << m.bearing;
  EXPECT_NEAR(measured->y, predicted->y, 0.5) << spec.name << " bearing " << m.bearing;
  if (measured_out) *measured_out = *measured;
}

double pixelAngle(const ViewSpec& s) {
  switch (s.kind) {
    case ViewKind::StereoStrip: return 1.0 / s.strip.sub_images[0].fx;
    case ViewKind::Rgbd: return 1.0 / s.pinhole.fx;
    case ViewKind::Panorama: return kTwoPi / s.panorama.width;
    default: return deg2rad(60.0) / (s.omni.r_outer - s.omni.r_inner);
  }
}

TEST(RenderGeometry, MarkerLandsAtThePredictedPixel) {
  const Pose pose{.x = 0.2, .y = 0.1, .heading = -0.4, .tilt = {}};
  const std::vector<MarkerCase> cases = {{0.0, 0.0, 2.0},
                                         {deg2rad(12), deg2rad(-9), 2.5},
                                         {deg2rad(-50), deg2rad(6), 1.5},
                                         {deg2rad(95), deg2rad(-4), 3.0}};
  for (const ViewSpec& spec : specs()) {
    for (const MarkerCase& m : cases) {
      if (spec.kind == ViewKind::Rgbd && std::fabs(m.bearing) > deg2rad(25)) continue;  // outside its fov
      checkMarker(spec, pose, pose, m, pixelAngle(spec));
    }
  }
}

// Roll and pitch move the image the way Pose::rotation says: each marker, fixed in the
// world, lands where projecting it through the tilted pose predicts, and it has moved.
TEST(RenderGeometry, RollAndPitchMoveMarkersAsPredicted) {
  const Pose level{.x = -0.3, .y = 0.2, .heading = 0.6, .tilt = {}};
  Pose tilted = level;
  tilted.tilt = {deg2rad(15), deg2rad(-8)};
  // Bearings away from the strip's sub-image overlaps (18 .. 33 deg either side), where a
  // marker would show twice.
  const std::vector<MarkerCase> cases = {{deg2rad(9), deg2rad(-5), 2.0}, {deg2rad(-12), deg2rad(8), 2.5}};
  for (const ViewSpec& spec : specs()) {
    for (const MarkerCase& m : cases) {
      cv::Point2d before, after;
      checkMarker(spec, level, level, m, pixelAngle(spec), &before);
      checkMarker(spec, level, tilted, m, pixelAngle(spec), &after);
      EXPECT_GT(cv::norm(after - before), 3.0) << spec.name << ": the tilt should move the marker";
    }
  }
}

// Sign conventions without the projection code: positive roll lifts the left side, so a
// marker on the right (at camera height) rises in a forward pinhole image; positive
// pitch lowers the nose, so a marker straight ahead rises too.
TEST(RenderGeometry, TiltSignsInAForwardCamera) {
  const ViewSpec spec = simRgbdSpec(320, 240);
  const Pose level{};
  const Eigen::Vector3d cam = level.robotToWorld(spec.mount.position);
  auto centroid = [&](const World& w, const Pose& p) {
    return *test::brightCentroid(render(w, spec, p, {.supersample = 2, .threads = 2}).image);
  };
  const World right = test::markerWorld(cam, dirOf(deg2rad(-20), 0), 2.0, 0.06);
  const cv::Point2d r0 = centroid(right, level), r1 = centroid(right, Pose{.tilt = {deg2rad(10), 0}});
  EXPECT_LT(r1.y, r0.y - 5);
  const World ahead = test::markerWorld(cam, dirOf(0, 0), 2.0, 0.06);
  const cv::Point2d a0 = centroid(ahead, level), a1 = centroid(ahead, Pose{.tilt = {0, deg2rad(10)}});
  EXPECT_LT(a1.y, a0.y - 5);
  EXPECT_NEAR(a1.x, a0.x, 0.5);
}

}  // namespace
}  // namespace hl
