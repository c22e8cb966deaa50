#include "sim/sensors.h"

#include <cmath>

#include <gtest/gtest.h>

#include "geometry/angles.h"
#include "sim/world.h"

namespace hl {
namespace {

World wallAt(double x) {
  World w;
  w.addRect({x, -50, -5}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 100, 10, w.nextProcedural());
  return w;
}

TEST(Sonar, FacingAWallReadsItsDistance) {
  const World w = wallAt(2.0);
  const SonarConfig cfg = SonarConfig::pioneer3at();
  Rng rng(1);
  // Sonar 3 points 10 degrees left: turn the robot 10 degrees right so it faces the wall.
  const SonarRanges r = simulateSonar(w, Pose{.heading = -cfg.angles[3], .tilt = {}}, cfg, {}, rng);
  EXPECT_NEAR(r[3], 2.0, 1e-12);
  // Level robot: sonar 2 (30 deg, half beam 15) sees the wall first along its 15 deg edge ray.
  const SonarRanges level = simulateSonar(w, Pose{}, cfg, {}, rng);
  EXPECT_NEAR(level[2], 2.0 / std::cos(deg2rad(15.0)), 1e-9);
  EXPECT_NEAR(level[3], 2.0, 1e-12);  // the 10 deg sonar's beam spans -5 .. 25 deg
  for (int k : {9, 10, 11, 12, 13}) EXPECT_EQ(level[static_cast<size_t>(k)], cfg.max_range) << k;  // rear: nothing
  // Sonars 0 and 7 (+-90 deg) graze the wall at 2 / cos(75 deg) = 7.7 m > max range.
  EXPECT_EQ(level[0], cfg.max_range);
}

TEST(Sonar, RangesAreFromTheRobotCentreAtSonarHeight) {
  SonarConfig cfg;
  cfg.angles.fill(0.0);
  cfg.half_beam = 0.0;
  // A box whose top is below the sonar height is not seen; a taller one is.
  World low;
  low.addBox({1, -1, 0}, {2, 1, kSonarHeight - 0.05}, low.nextProcedural());
  Rng rng(2);
  EXPECT_EQ(simulateSonar(low, Pose{}, cfg, {}, rng)[0], cfg.max_range);
  World high;
  high.addBox({1, -1, 0}, {2, 1, kSonarHeight + 0.05}, high.nextProcedural());
  EXPECT_NEAR(simulateSonar(high, Pose{.x = -0.5, .tilt = {}}, cfg, {}, rng)[0], 1.5, 1e-12);
}

TEST(Sonar, NoiseHasTheRightSpreadAndNeverGoesNegative) {
  const World w = wallAt(2.0);
  SonarConfig cfg;
  cfg.angles.fill(0.0);
  cfg.half_beam = deg2rad(10.0);
  Rng rng(3);
  const double sigma = 0.05;
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int i = 0; i < 1000; ++i) {
    for (double r : simulateSonar(w, Pose{}, cfg, {.sonar_sigma = sigma}, rng)) {
      sum += r - 2.0;
      sum2 += (r - 2.0) * (r - 2.0);
      ++n;
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4 * sigma / std::sqrt(n));
  EXPECT_NEAR(sd, sigma, 0.05 * sigma);

  const World close = wallAt(0.02);
  int zeros = 0;
  for (int i = 0; i < 100; ++i)
    for (double r : simulateSonar(close, Pose{}, cfg, {.sonar_sigma = 0.1}, rng)) {
      ASSERT_GE(r, 0.0);
      ASSERT_LE(r, cfg.max_range);
      zeros += r == 0.0;
    }
  EXPECT_GT(zeros, 100);
}

TEST(Sonar, SameSeedSameReadings) {
  const World lab = makeWorld("lab");
  const SonarConfig cfg = SonarConfig::pioneer3at();
  const Pose p{.x = 0.5, .y = 0.2, .heading = 1.0, .tilt = {0.1, 0.05}};
  Rng a(9), b(9);
  EXPECT_EQ(simulateSonar(lab, p, cfg, {.sonar_sigma = 0.02}, a), simulateSonar(lab, p, cfg, {.sonar_sigma = 0.02}, b));
  Rng c(1);
  for (double r : simulateSonar(lab, p, cfg, {}, c)) {
    EXPECT_GT(r, 0.5);  // the open area is free, the room is at most ~6.5 m away
    EXPECT_LE(r, cfg.max_range);
  }
}

TEST(Imu, NoiseStatistics) {
  const Pose p{.heading = 0.3, .tilt = {deg2rad(20), deg2rad(-5)}};
  Rng rng(4);
  EXPECT_EQ(simulateImu(p, {}, rng).roll, p.tilt.roll);
  EXPECT_EQ(simulateImu(p, {}, rng).pitch, p.tilt.pitch);
  const double sigma = deg2rad(2.0);
  const int n = 20000;
  double sr = 0, sr2 = 0, sp = 0, sp2 = 0;
  for (int i = 0; i < n; ++i) {
    const Tilt t = simulateImu(p, {.imu_sigma = sigma}, rng);
    const double er = t.roll - p.tilt.roll, ep = t.pitch - p.tilt.pitch;
    sr += er, sr2 += er * er, sp += ep, sp2 += ep * ep;
  }
  EXPECT_NEAR(sr / n, 0.0, 4 * sigma / std::sqrt(n));
  EXPECT_NEAR(sp / n, 0.0, 4 * sigma / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sr2 / n), sigma, 0.03 * sigma);
  EXPECT_NEAR(std::sqrt(sp2 / n), sigma, 0.03 * sigma);
}

TEST(Compass, WrapsAndHasTheRightSpread) {
  const Pose p{.heading = kPi - 0.01, .tilt = {}};  // noise crosses the +-pi seam
  Rng rng(5);
  EXPECT_DOUBLE_EQ(simulateCompass(p, {}, rng), p.heading);
  const double sigma = deg2rad(7.0);
  const int n = 20000;
  double s = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double c = simulateCompass(p, {.compass_sigma = sigma}, rng);
    ASSERT_GT(c, -kPi);
    ASSERT_LE(c, kPi);
    const double e = angleDiff(c, p.heading);
    s += e, s2 += e * e;
  }
  EXPECT_NEAR(s / n, 0.0, 4 * sigma / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(s2 / n), sigma, 0.03 * sigma);
}

}  // namespace
}  // namespace hl
