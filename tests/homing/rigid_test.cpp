// The `rigid` baseline (docs/algorithms.md section 6): conventions, the weighted planar fit and
// its behaviour on range-sensor noise like that of the real RGB-D sample rgbd-office-5.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "homing/rigid.h"
#include "homing/rigid_fit.h"
#include "homing_test_util.h"
#include "util/statistics.h"

namespace hl {
namespace {

using test::pose;

// A hand-held RGB-D camera (57 x 43 degree field of view) in a long room: a back wall
// 7.5 .. 8.5 m ahead of home and a few objects at 3 .. 5 m, as in rgbd-office-5.
std::vector<Eigen::Vector3d> roomAhead(std::uint64_t seed) {
  SplitMixRng rng(seed);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < 40; ++i) out.emplace_back(rng.uniform(7.5, 8.5), rng.uniform(-4, 4), rng.uniform(0.0, 2.5));
  for (int i = 0; i < 8; ++i) out.emplace_back(rng.uniform(3, 5), rng.uniform(-1.5, 1.5), rng.uniform(0.3, 1.5));
  return out;
}

struct RgbdNoise {
  double range_per_m2 = 0.004;  // m per m^2: depth error along the ray grows with range squared
  double bearing = 0.002;       // rad
  double wrong = 0.1;           // share of matches whose current point is another landmark's
};

// The robot-frame point of a world point seen by the narrow camera, with noise.
std::optional<Eigen::Vector3d> seen(const Eigen::Vector3d& w, const Pose& p, const RgbdNoise& n, SplitMixRng& rng) {
  Eigen::Vector3d q = p.worldToRobot(w);
  const double r = q.norm();
  if (q.x() <= 0 || std::abs(std::atan2(q.y(), q.x())) > deg2rad(28.5) ||
      std::abs(std::atan2(q.z(), q.head<2>().norm())) > deg2rad(21.5) || r > 10)
    return std::nullopt;
  q = rotZ(rng.gaussian(n.bearing)) * rotY(rng.gaussian(n.bearing)) * q;
  return q * (1.0 + rng.gaussian(n.range_per_m2 * r));
}

HomingInput rgbdInput(const std::vector<Eigen::Vector3d>& lm, const Pose& home, const Pose& current, const RgbdNoise& n,
                      std::uint64_t seed) {
  SplitMixRng rng(seed);
  HomingInput in;
  in.home_tilt = home.tilt;
  in.current_tilt = current.tilt;
  for (size_t i = 0; i < lm.size(); ++i) {
    const auto h = seen(lm[i], home, n, rng);
    auto c = seen(lm[i], current, n, rng);
    if (!h || !c) continue;
    if (rng.uniform() < n.wrong) c = seen(lm[(i + 1 + static_cast<size_t>(rng.below(5))) % lm.size()], current, n, rng);
    if (!c) continue;
    Correspondence m;
    m.home.point = h;
    m.current.point = c;
    in.matches.push_back(m);
  }
  return in;
}

// Hand-held poses behind home, tilted by a few degrees like the sample's frames.
std::vector<Pose> handHeldPoses() {
  std::vector<Pose> out;
  SplitMixRng rng(5);
  for (int k = 0; k < 10; ++k)
    out.push_back(pose(rng.uniform(-1.6, -0.4), rng.uniform(-0.8, 0.8), rng.uniform(-20, 20), rng.uniform(-8, 0),
                       rng.uniform(0, 4)));
  return out;
}

TEST(RangeNoise, CovarianceIsLongAlongTheRay) {
  const RangeNoise n;
  const Eigen::Vector2d p(6.0, 8.0);  // 10 m away
  const Eigen::Vector2d along = p.normalized(), across(-along.y(), along.x());
  const Eigen::Matrix2d s = n.covariance(p);
  EXPECT_NEAR(std::sqrt(along.dot(s * along)), n.sigma_m + n.sigma_per_m2 * 100.0, 1e-12);
  EXPECT_NEAR(std::sqrt(across.dot(s * across)), n.sigma_m + n.bearing_sigma * 10.0, 1e-12);
  EXPECT_NEAR(along.dot(s * across), 0.0, 1e-12);
  EXPECT_NEAR(n.covariance(Eigen::Vector2d::Zero())(0, 0), n.sigma_m * n.sigma_m, 1e-15);
  RangeNoise bad;
  bad.sigma_m = 0;
  EXPECT_NE(bad.check().find("sigma_m"), std::string::npos);
  bad = RangeNoise{};
  bad.bearing_sigma = -1;
  EXPECT_NE(bad.check().find("bearing_sigma"), std::string::npos);
  EXPECT_EQ(RangeNoise{}.check(), "");
}

TEST(RigidFit, WeightedFitIsExactOnPerfectDataFromAFarStart) {
  const PlanarMotion truth{deg2rad(25), {-1.2, 0.4}};
  std::vector<Eigen::Vector2d> h, c;
  for (const auto& p : roomAhead(2)) {
    h.push_back(p.head<2>());
    c.push_back(truth.apply(h.back()));
  }
  const auto m = fitPlanarMotionWeighted(h, c, RangeNoise{}, PlanarMotion{deg2rad(-10), {0.5, 0.5}});
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->theta, truth.theta, 1e-9);
  EXPECT_NEAR((m->t - truth.t).norm(), 0.0, 1e-9);
  EXPECT_FALSE(fitPlanarMotionWeighted({h[0]}, {c[0]}, RangeNoise{}, {}));
  EXPECT_FALSE(fitPlanarMotionWeighted({h[0], h[0]}, {c[0], c[0]}, RangeNoise{}, {}));
}

TEST(Rigid, ConventionsMatchHomingTruthWithTilt) {
  // t is the home origin in the levelled current frame, theta = theta_home - theta_current.
  const auto lm = test::wallLandmarks(15, 3);
  const RigidMethod rigid;
  for (const Pose& c : {pose(2, -1, 40, 6, -3), pose(-1.5, 2, -120, -4, 5), pose(0.5, 0.2, 170, 0, 8)}) {
    const auto p = makeSyntheticPair(lm, pose(0.3, -0.2, 15, -5, 2), c, SyntheticOptions{});
    const HomingVector v = rigid.compute(p.input);
    ASSERT_TRUE(v.ok()) << v.reason;
    EXPECT_NEAR(wrap(v.direction - p.truth.direction), 0.0, 1e-6);
    EXPECT_NEAR(wrap(*v.heading_change - p.truth.heading_change), 0.0, 1e-6);
    EXPECT_NEAR(*v.distance, p.truth.distance, 1e-6);
    EXPECT_EQ(v.used, static_cast<int>(p.input.matches.size()));
  }
}

// Depth noise growing with range squared, points far ahead in a narrow field of view: an
// unweighted fit lets the range errors (along the rays) set the heading, and a heading
// error theta swings the translation sideways by theta times the wall distance. The
// noise-weighted fit takes the heading from the bearings.
TEST(Rigid, RangeNoiseAlongTheRaysDoesNotSetTheHeading) {
  const auto lm = roomAhead(1);
  const Pose home = pose(0, 0, 0, -4, 3);
  const RigidMethod rigid;
  std::vector<double> dir, head, dir_iso, head_iso;
  std::uint64_t seed = 100;
  for (const Pose& c : handHeldPoses())
    for (int trial = 0; trial < 4; ++trial) {
      const HomingInput in = rgbdInput(lm, home, c, RgbdNoise{}, ++seed);
      const HomingTruth t = homingTruth(c, home);
      const HomingVector v = rigid.compute(in);
      ASSERT_TRUE(v.ok()) << v.reason;
      dir.push_back(test::directionErrorDeg(v, t));
      head.push_back(test::angleErrorDeg(*v.heading_change, t.heading_change));
      // The isotropic RANSAC + Kabsch fit on the same levelled points (HSV's outlier test).
      std::vector<Eigen::Vector2d> h, cur;
      std::vector<double> range;
      for (const auto& m : in.matches) {
        h.push_back((tiltToLevel(home.tilt) * *m.home.point).head<2>());
        cur.push_back((tiltToLevel(c.tilt) * *m.current.point).head<2>());
        range.push_back(cur.back().norm());
      }
      const auto iso = ransacPlanarMotion(h, cur, range, RigidRansacOptions{});
      ASSERT_TRUE(iso);
      dir_iso.push_back(test::angleErrorDeg(std::atan2(iso->motion.t.y(), iso->motion.t.x()), t.direction));
      head_iso.push_back(test::angleErrorDeg(iso->motion.theta, t.heading_change));
    }
  std::printf("[ measured ] rigid direction median %.2f deg, heading median %.2f deg; isotropic %.2f / %.2f deg\n",
              median(dir), median(head), median(dir_iso), median(head_iso));
  // Measured 0.0563 and 0.502 deg (homing_test, 2026-12-17; isotropic: 0.64 and 4.2 deg); margins
  // of about 12 %.
  EXPECT_LT(median(head), 0.063);
  EXPECT_LT(median(dir), 0.56);
  EXPECT_LT(median(head), 0.5 * median(head_iso));
  EXPECT_LT(median(dir), 0.5 * median(dir_iso));
}

TEST(Rigid, WrongMatchesAreFlaggedOutliers) {
  const auto lm = roomAhead(3);
  RgbdNoise n;
  n.wrong = 0.3;
  const HomingInput in = rgbdInput(lm, pose(0, 0, 0), pose(-1, 0.3, 10), n, 9);
  const HomingVector v = RigidMethod{}.compute(in);
  ASSERT_TRUE(v.ok()) << v.reason;
  int outliers = 0;
  for (const auto& f : v.flags) outliers += f.has(MatchFlag::Outlier);
  EXPECT_GT(outliers, 0);
  EXPECT_EQ(outliers + v.used, static_cast<int>(in.matches.size()));
  // Measured 0.397 deg (homing_test, seed 9, 2026-12-17); margin about 12 %.
  EXPECT_LT(test::directionErrorDeg(v, homingTruth(pose(-1, 0.3, 10), pose(0, 0, 0))), 0.45);
}

TEST(RigidOptions, CheckNamesTheField) {
  RigidOptions o;
  EXPECT_EQ(o.check(), "");
  o.gate = 0;
  EXPECT_NE(o.check().find("gate"), std::string::npos);
  o = RigidOptions{};
  o.noise.sigma_per_m2 = -0.1;
  EXPECT_NE(o.check().find("noise: sigma_per_m2"), std::string::npos);
}

}  // namespace
}  // namespace hl
