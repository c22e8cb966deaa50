#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iomanip>
#include <random>
#include <vector>

#include "geometry/angles.h"
#include "geometry/pose.h"
#include "geometry/rotation.h"

namespace hl {
namespace {

TEST(Angles, WrapMapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap(-kPi), kPi);  // (-pi, pi]: -pi maps to +pi
  EXPECT_NEAR(wrap(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap(deg2rad(370)), deg2rad(10), 1e-12);
  EXPECT_NEAR(wrap(deg2rad(-190)), deg2rad(170), 1e-12);
  for (double a = -20; a < 20; a += 0.37) {
    const double w = wrap(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-9);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-9);
  }
}

// wrap()'s shortcuts within a turn of (-pi, pi] give remainder()'s result bit for bit.
TEST(Angles, WrapsShortcutsAreRemaindersBitForBit) {
  const auto reference = [](double a) {
    double r = std::remainder(a, kTwoPi);
    if (r <= -kPi) r += kTwoPi;
    return r;
  };
  std::vector<double> angles = {kPi, -kPi, kTwoPi, -kTwoPi, 0.0, -0.0, 3 * kPi, -3 * kPi};
  for (const double edge : {kPi, -kPi, kTwoPi, -kTwoPi})
    for (const double towards : {-10.0, 10.0}) angles.push_back(std::nextafter(edge, towards));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> any(-4 * kPi, 4 * kPi);
  for (int i = 0; i < 200000; ++i) angles.push_back(any(rng));
  for (const double a : angles) {
    const double w = wrap(a), r = reference(a);
    ASSERT_EQ(std::memcmp(&w, &r, sizeof w), 0) << std::setprecision(17) << a << ": " << w << " vs " << r;
  }
}

TEST(Angles, DiffIsShortestSignedRotation) {
  EXPECT_NEAR(angleDiff(deg2rad(10), deg2rad(350)), deg2rad(20), 1e-12);
  EXPECT_NEAR(angleDiff(deg2rad(350), deg2rad(10)), deg2rad(-20), 1e-12);
  EXPECT_NEAR(wrapPositive(-0.5), kTwoPi - 0.5, 1e-12);
}

TEST(Rotation, PositiveRollLiftsTheLeftSide) {
  // Robot's left axis (y) expressed in the levelled frame after a roll of +10 degrees.
  const Eigen::Vector3d left = tiltToLevel({deg2rad(10), 0}) * Eigen::Vector3d::UnitY();
  EXPECT_GT(left.z(), 0.0);
  EXPECT_NEAR(left.z(), std::sin(deg2rad(10)), 1e-12);
}

TEST(Rotation, PositivePitchLowersTheNose) {
  const Eigen::Vector3d fwd = tiltToLevel({0, deg2rad(10)}) * Eigen::Vector3d::UnitX();
  EXPECT_LT(fwd.z(), 0.0);
}

TEST(Rotation, TiltOfInvertsTheAttitude) {
  for (double h : {-2.0, 0.0, 1.3})
    for (double r : {-0.4, 0.0, 0.35})
      for (double p : {-0.3, 0.0, 0.2}) {
        const Tilt t = tiltOf(rotZ(h) * tiltToLevel({r, p}));
        EXPECT_NEAR(t.roll, r, 1e-12);
        EXPECT_NEAR(t.pitch, p, 1e-12);
      }
}

TEST(Rotation, OpticalFrameLooksForward) {
  const Eigen::Matrix3d m = opticalToRobot();
  EXPECT_TRUE((m * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX()));   // optical axis = forward
  EXPECT_TRUE((m * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY()));  // image right = robot right
  EXPECT_TRUE((m * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitZ()));  // image down = down
  EXPECT_NEAR(m.determinant(), 1.0, 1e-12);
}

TEST(Pose, RobotWorldRoundTrip) {
  Pose p;
  p.x = 1;
  p.y = -2;
  p.z = 0.1;
  p.heading = 0.7;
  p.tilt = {0.1, -0.2};
  const Eigen::Vector3d q(0.3, 4.0, -1.0);
  EXPECT_TRUE(p.worldToRobot(p.robotToWorld(q)).isApprox(q, 1e-12));
  // Heading only: the robot's x axis points along heading in the world.
  Pose h;
  h.heading = kPi / 2;
  EXPECT_TRUE(h.robotToWorld(Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

TEST(Pose, HomingTruthFollowsTheConventions) {
  Pose home, cur;
  cur.x = 1;
  cur.y = 0;
  cur.heading = kPi / 2;  // facing +Y, so home (at -X) is on the robot's left
  const HomingTruth t = homingTruth(cur, home);
  EXPECT_NEAR(t.distance, 1.0, 1e-12);
  EXPECT_NEAR(t.direction, kPi / 2, 1e-12);  // atan2(0, -1) - pi/2 = pi/2: on the left
  EXPECT_NEAR(t.heading_change, -kPi / 2, 1e-12);
}

}  // namespace
}  // namespace hl
