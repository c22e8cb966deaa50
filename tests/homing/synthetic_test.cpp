// The synthetic correspondence generator: geometry, pixels, noise and wrong matches.
#include <gtest/gtest.h>

#include <cmath>

#include "homing/synthetic.h"
#include "homing_test_util.h"
#include "util/random.h"

namespace hl {
namespace {

using test::pose;

TEST(SplitMixRng, IsDeterministicAndRoughlyUniformAndNormal) {
  SplitMixRng a(42), b(42);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.next(), b.next());
  SplitMixRng r(1);
  double s = 0, s2 = 0, g = 0, g2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    s += u;
    s2 += u * u;
    const double x = r.gaussian(2.0);
    g += x;
    g2 += x * x;
    const int k = r.below(7);
    ASSERT_GE(k, 0);
    ASSERT_LT(k, 7);
  }
  EXPECT_NEAR(s / n, 0.5, 0.01);
  EXPECT_NEAR(s2 / n - 0.25, 1.0 / 12, 0.005);
  EXPECT_NEAR(g / n, 0.0, 0.05);
  EXPECT_NEAR(std::sqrt(g2 / n), 2.0, 0.05);
  EXPECT_NE(SplitMixRng::mix(1, 0), SplitMixRng::mix(1, 1));
}

TEST(Synthetic, ObservationsMatchTheGeometryConventions) {
  const std::vector<Eigen::Vector3d> lm = {{5, 0, 1.4}, {0, 4, 0.4}, {-3, -3, 2.0}, {3, -1, 0.0}};
  const Pose home = pose(1, 0.5, 30);
  const Pose cur = pose(-1, 2, -45);
  SyntheticOptions o;
  o.view.kind = SyntheticView::Panorama;
  const SyntheticPair p = makeSyntheticPair(lm, home, cur, o);
  ASSERT_EQ(p.input.matches.size(), lm.size());
  const ViewSpec spec = syntheticViewSpec(o.view);
  for (size_t i = 0; i < lm.size(); ++i) {
    const auto& m = p.input.matches[i];
    const Eigen::Vector3d in_home = home.worldToRobot(lm[i]);
    EXPECT_TRUE(m.home.point->isApprox(in_home, 1e-12));  // robot-frame 3D point
    const Eigen::Vector3d ray = in_home - Eigen::Vector3d(0, 0, o.view.camera_height);
    EXPECT_NEAR(*m.home.bearing, std::atan2(ray.y(), ray.x()), 1e-12);
    EXPECT_NEAR(*m.home.elevation, std::asin(ray.z() / ray.norm()), 1e-12);
    // The pixel maps back to the bearing and elevation through the view's ViewSpec.
    EXPECT_NEAR(wrap(*spec.bearing(m.home.pixel) - *m.home.bearing), 0.0, 1e-9);
    EXPECT_NEAR(*spec.elevation(m.current.pixel), *m.current.elevation, 1e-9);
  }
  EXPECT_NEAR(p.truth.direction, wrap(std::atan2(0.5 - 2, 1 - -1) - deg2rad(-45)), 1e-12);
  EXPECT_NEAR(p.truth.heading_change, deg2rad(75), 1e-12);
  EXPECT_NEAR(*p.input.home_compass, deg2rad(30), 1e-12);  // no compass noise
}

TEST(Synthetic, StereoStripSeesTheFront270DegreesAndPixelsMapBack) {
  const auto lm = ringLandmarks(36, {0, 0}, 5.0, 0.2, 0.8, 3);
  SyntheticOptions o;  // strip
  const SyntheticPair p = makeSyntheticPair(lm, pose(0, 0, 0), pose(0, 0, 0), o);
  const ViewSpec spec = syntheticViewSpec(o.view);
  EXPECT_EQ(p.input.matches.size(), 27u);  // bearings -130 .. 130 of 36 at 10 degree spacing (and 0)
  for (const auto& m : p.input.matches) {
    EXPECT_LE(std::abs(*m.current.bearing), deg2rad(135.0) + 1e-9);
    EXPECT_NEAR(wrap(*spec.bearing(m.current.pixel) - *m.current.bearing), 0.0, 1e-9);
  }
}

TEST(Synthetic, SameSeedSameDataAndWrongMatchesAreInjected) {
  const auto lm = randomLandmarks(40, {0, 0}, 5, 20, 0, 3, 1);
  SyntheticOptions o;
  o.view.kind = SyntheticView::Panorama;
  o.wrong_fraction = 0.3;
  o.compass_sigma = deg2rad(5);
  o.view.bearing_sigma = deg2rad(1);
  o.seed = 9;
  const auto a = makeSyntheticPair(lm, pose(0, 0, 0), pose(2, 1, 40), o);
  const auto b = makeSyntheticPair(lm, pose(0, 0, 0), pose(2, 1, 40), o);
  ASSERT_EQ(a.input.matches.size(), 40u);
  int wrong = 0;
  for (size_t i = 0; i < a.input.matches.size(); ++i) {
    EXPECT_EQ(*a.input.matches[i].current.bearing, *b.input.matches[i].current.bearing);
    wrong += a.wrong[i];
    EXPECT_EQ(a.wrong[i], a.home_landmark[i] != a.current_landmark[i]);
  }
  EXPECT_EQ(wrong, 12);
  EXPECT_EQ(*a.input.home_compass, *b.input.home_compass);
  EXPECT_NE(*a.input.home_compass, 0.0);
  o.seed = 10;
  const auto c = makeSyntheticPair(lm, pose(0, 0, 0), pose(2, 1, 40), o);
  EXPECT_NE(*c.input.home_compass, *a.input.home_compass);
}

TEST(Synthetic, TiltedPosesReportTheirImuAndRotatePoints) {
  const std::vector<Eigen::Vector3d> lm = {{4, 1, 1.0}};
  SyntheticOptions o;
  o.view.kind = SyntheticView::Panorama;
  const Pose home = pose(0, 0, 0, 20, 0);
  const auto p = makeSyntheticPair(lm, home, pose(-1, 0, 0), o);
  ASSERT_EQ(p.input.matches.size(), 1u);
  EXPECT_NEAR(p.input.home_tilt->roll, deg2rad(20), 1e-12);
  // Levelling the home point by the IMU tilt gives the level robot-frame point.
  const Eigen::Vector3d level = tiltToLevel(*p.input.home_tilt) * *p.input.matches[0].home.point;
  EXPECT_TRUE(level.isApprox(Eigen::Vector3d(4, 1, 1.0), 1e-12));
}

}  // namespace
}  // namespace hl
