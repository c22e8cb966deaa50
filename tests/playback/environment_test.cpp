// Environments of playbacks: disc collisions against boxes, cylinders and vertical
// rectangles, moves that stop short, rendered observations, and the nearest image of a grid
// database.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "dataset/load.h"
#include "playback/collision.h"
#include "playback/environment.h"
#include "playback/robot.h"
#include "sim/views.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// A box (1..2, 1..2), a cylinder at (0, 3) r 0.3, a wall segment y = -2 for x in [-1, 1],
// plus things that must not count: a floor, a box above robot height, a sunken box.
World testWorld() {
  World w;
  w.name = "test";
  const Material m = Material::solid({128, 128, 128});
  w.addBox({1, 1, 0}, {2, 2, 0.8}, m);
  w.addCylinder({0, 3}, 0.3, 0.0, 1.0, m);
  w.addRect({-1, -2, 0}, Vector3d::UnitX(), Vector3d::UnitZ(), 2.0, 1.0, m);
  w.addRect({-5, -5, 0}, Vector3d::UnitX(), Vector3d::UnitY(), 10.0, 10.0, m);  // floor
  w.addBox({-3, 1, 0.6}, {-2, 2, 1.5}, m);                                      // a shelf above 0.5 m
  w.addBox({-3, -1, -0.5}, {-2, 0, 0.0}, m);                                    // flush with the floor
  return w;
}

WorldEnvironment testEnv() {
  WorldEnvironmentOptions o;
  o.robot_radius = 0.25;
  o.robot_height = 0.5;
  o.collision_step = 0.01;
  return WorldEnvironment(testWorld(), simStripSpec(32, 24), o);
}

TEST(Collision, FootprintsSkipFloorHighAndSunkenObjects) {
  const auto f = obstacleFootprints(testWorld(), 0.5);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].kind, Footprint::Kind::Box);
  EXPECT_EQ(f[1].kind, Footprint::Kind::Circle);
  EXPECT_EQ(f[2].kind, Footprint::Kind::Segment);
  EXPECT_NEAR((f[2].a - Vector2d(-1, -2)).norm() + (f[2].b - Vector2d(1, -2)).norm(), 0.0, 1e-12);
  // A taller robot hits the shelf too.
  EXPECT_EQ(obstacleFootprints(testWorld(), 0.7).size(), 4u);
}

TEST(Collision, DiscAgainstBoxCylinderAndWall) {
  const WorldEnvironment env = testEnv();
  // Box: 0.2 m from its face is a hit, 0.3 m is free; its corner is farther than it looks.
  EXPECT_TRUE(env.blocked({0.8, 1.5}));
  EXPECT_FALSE(env.blocked({0.7, 1.5}));
  EXPECT_TRUE(env.blocked({1.5, 1.5}));
  EXPECT_FALSE(env.blocked({0.8, 0.8}));  // 0.283 m from the corner (1, 1)
  EXPECT_TRUE(env.blocked({0.85, 0.85}));
  // Cylinder: surface 0.2 m away is a hit, 0.3 m free.
  EXPECT_TRUE(env.blocked({0, 2.5}));
  EXPECT_FALSE(env.blocked({0, 2.4}));
  EXPECT_TRUE(env.blocked({0.4, 3.0}));
  // Wall segment: on either side, and beyond its end.
  EXPECT_TRUE(env.blocked({0, -1.8}));
  EXPECT_TRUE(env.blocked({0, -2.2}));
  EXPECT_FALSE(env.blocked({0, -1.7}));
  EXPECT_FALSE(env.blocked({1.3, -2}));
  EXPECT_TRUE(env.blocked({1.2, -2}));
  // Floor, shelf above the robot, sunken box: free.
  EXPECT_FALSE(env.blocked({-2.5, 1.5}));
  EXPECT_FALSE(env.blocked({-2.5, -0.5}));
}

TEST(Collision, MoveStopsShortOfTheObstacle) {
  const WorldEnvironment env = testEnv();
  const Pose from{.x = -1, .y = 1.5, .heading = 0.0};
  const Pose to{.x = 3, .y = 1.5, .heading = 0.3};
  const MoveResult m = env.move(from, to);
  EXPECT_TRUE(m.collided);
  EXPECT_LE(m.pose.x, 0.75);
  EXPECT_GT(m.pose.x, 0.75 - 0.011);
  EXPECT_DOUBLE_EQ(m.pose.y, 1.5);
  EXPECT_DOUBLE_EQ(m.pose.heading, 0.3);
  EXPECT_FALSE(env.blocked({m.pose.x, m.pose.y}));

  const Pose free_to{.x = 0.5, .y = 0.0, .heading = -1.0};
  const MoveResult f = env.move(from, free_to);
  EXPECT_FALSE(f.collided);
  EXPECT_DOUBLE_EQ(f.pose.x, 0.5);
  EXPECT_DOUBLE_EQ(f.pose.y, 0.0);
  // A move through the wall's far end is free, one through its middle is not.
  EXPECT_FALSE(env.move(Pose{.x = 1.3, .y = -1}, Pose{.x = 1.3, .y = -3}).collided);
  EXPECT_TRUE(env.move(Pose{.x = 0.9, .y = -1}, Pose{.x = 0.9, .y = -3}).collided);
  // Starting blocked: stays, collided.
  const MoveResult s = env.move(Pose{.x = 1.5, .y = 1.5}, Pose{.x = 5, .y = 5});
  EXPECT_TRUE(s.collided);
  EXPECT_DOUBLE_EQ(s.pose.x, 1.5);
}

TEST(Collision, LabRoomWallsAndClutterBarriers) {
  const WorldEnvironment lab(makeWorld("lab", 1), simStripSpec(32, 24));
  EXPECT_FALSE(lab.blocked({0, 0}));
  EXPECT_TRUE(lab.blocked({4.4, 0}));   // east wall at x = 4.5
  EXPECT_TRUE(lab.blocked({0, -3.9}));  // south wall
  EXPECT_FALSE(lab.blocked({0.5, 0.5}));
  const WorldEnvironment clutter(makeWorld("clutter", 1), simStripSpec(32, 24));
  EXPECT_TRUE(clutter.blocked({0.5, 0.5}));    // east barrier x = 0.5, y > -0.8
  EXPECT_FALSE(clutter.blocked({0.5, -1.2}));  // past its end
  EXPECT_TRUE(clutter.blocked({-0.5, -1.2}));  // west barrier, y < 0.8
  const MoveResult m = clutter.move(Pose{.x = 1.5, .y = 0}, Pose{.x = -1.5, .y = 0});
  EXPECT_TRUE(m.collided);
  EXPECT_NEAR(m.pose.x, 0.55 + 0.25, 0.021);
  const auto box = clutter.extent();
  EXPECT_TRUE(box.contains(Vector2d(4.4, 3.9)));
  EXPECT_FALSE(clutter.map().empty());
}

TEST(WorldEnvironment, ObservationRendersAndSensesWithNoise) {
  WorldEnvironmentOptions o;
  o.noise.compass_sigma = deg2rad(2.0);
  o.noise.sonar_sigma = 0.01;
  o.render.threads = 1;
  const WorldEnvironment lab(makeWorld("lab", 1), simStripSpec(32, 24), o);
  const Pose p{.x = 0.3, .y = -0.2, .heading = 0.5};
  Rng a(3), b(3);
  const Observation oa = lab.observe(p, a), ob = lab.observe(p, b);
  EXPECT_EQ(oa.view.image.size(), cv::Size(5 * 32, 24));
  EXPECT_FALSE(oa.view.depth.empty());
  EXPECT_EQ(cv::norm(oa.view.image, ob.view.image, cv::NORM_INF), 0.0);
  ASSERT_TRUE(oa.compass && oa.sonar && oa.imu);
  EXPECT_DOUBLE_EQ(*oa.compass, *ob.compass);
  EXPECT_NE(*oa.compass, p.heading);
  EXPECT_LT(std::abs(wrap(*oa.compass - p.heading)), deg2rad(1.9));  // measured 1.70 deg (seed 3, 2026-12-17)
  EXPECT_EQ(oa.source, "");
  EXPECT_DOUBLE_EQ(oa.view_pose.x, 0.3);
  // The sonar alone continues the same stream: a fresh Rng gives other noise than the second read.
  Rng c(3);
  const auto s1 = lab.sonar(p, c), s2 = lab.sonar(p, c);
  ASSERT_TRUE(s1 && s2);
  EXPECT_NE((*s1)[0], (*s2)[0]);
  EXPECT_NEAR((*s1)[0], (*s2)[0], 0.015);  // measured 0.0135 m (seed 3, 2026-12-17)
}

TEST(WorldEnvironment, RejectsBadOptions) {
  WorldEnvironmentOptions o;
  o.collision_step = 0;
  EXPECT_NE(o.check().find("collision_step"), std::string::npos);
  EXPECT_THROW(WorldEnvironment(makeWorld("lab"), simStripSpec(32, 24), o), std::invalid_argument);
}

Dataset roomPanorama() { return loadDataset(test::sourceRoot() / "datasets/room-panorama"); }

size_t rowOf(const Dataset& ds, const std::string& id) {
  for (size_t k = 0; k < ds.snapshots.size(); ++k)
    if (ds.snapshots[k].id == id) return k;
  return ds.snapshots.size();
}

TEST(GridEnvironment, NearestSnapshotAndTies) {
  const Dataset ds = roomPanorama();
  const GridEnvironment grid(ds, 0);
  const Vector2d origin = ds.grid->origin;
  EXPECT_EQ(grid.nearest(origin + Vector2d(0.6 + 0.1, 1.5 - 0.12)).id, "g_2_5");
  EXPECT_EQ(grid.nearest(origin + Vector2d(-5, -5)).id, "g_0_0");
  EXPECT_EQ(grid.nearest(origin + Vector2d(2.7 + 1, 4.8 + 1)).id, "g_9_16");
  // Exactly between two cells (moved out of the grid to make the tie exact): the one
  // earlier in the table, whichever order they have.
  for (const bool swap : {false, true}) {
    Dataset moved = ds;
    const size_t a = rowOf(ds, "g_0_0"), b = rowOf(ds, "g_1_0");
    moved.snapshots[swap ? b : a].ground_truth = Pose{.x = 10, .y = 0};
    moved.snapshots[swap ? a : b].ground_truth = Pose{.x = 10, .y = 2};
    const GridEnvironment g(moved, 0);
    EXPECT_EQ(g.nearest(Vector2d(10, 1)).id, a < b ? "g_0_0" : "g_1_0");
  }

  Rng rng(1);
  const Observation o = grid.observe(Pose{.x = origin.x() + 0.61, .y = origin.y() + 1.49}, rng);
  EXPECT_EQ(o.source, "g_2_5");
  EXPECT_EQ(o.view.image.size(), ds.views[0].imageSize());
  ASSERT_TRUE(o.compass && o.sonar);
  EXPECT_EQ(*o.sonar, *ds.find("g_2_5")->sonar);
  EXPECT_NEAR(o.view_pose.x, origin.x() + 0.6, 1e-9);
  EXPECT_TRUE(grid.fixedHeading());
  EXPECT_EQ(grid.describe(), "dataset room-panorama");
}

TEST(GridEnvironment, MovesStopAtTheBorderAndNeverCollide) {
  const Dataset ds = roomPanorama();
  const GridEnvironment grid(ds, 0);
  const auto box = grid.extent();
  EXPECT_NEAR(box.max().x(), ds.grid->origin.x() + 2.7 + 0.15, 1e-9);
  const Pose a{.x = 0, .y = 0};
  const MoveResult in = grid.move(a, Pose{.x = 0.5, .y = 0.5});
  EXPECT_FALSE(in.left_area);
  EXPECT_FALSE(in.collided);
  EXPECT_DOUBLE_EQ(in.pose.x, 0.5);
  const MoveResult out = grid.move(a, Pose{.x = 10, .y = 1});
  EXPECT_TRUE(out.left_area);
  EXPECT_FALSE(out.collided);
  EXPECT_NEAR(out.pose.x, box.max().x(), 1e-9);
  EXPECT_NEAR(out.pose.y, box.max().x() / 10.0, 1e-9);  // along the line of the move
}

TEST(GridEnvironment, NeedsAGrid) {
  Dataset ds = roomPanorama();
  EXPECT_THROW(GridEnvironment(ds, 3), std::invalid_argument);
  ds.grid.reset();
  EXPECT_THROW(GridEnvironment(ds, 0), DatasetError);
}

TEST(Robot, NoiseOdometryAndHolonomicGrid) {
  const WorldEnvironment env = testEnv();
  Rng rng(5);
  Robot exact(env, Pose{.x = -1, .y = -1, .heading = 0}, MotionNoise{}, rng);
  exact.move(kPi / 2, 0.5);
  EXPECT_NEAR(exact.truth().x, -1, 1e-12);
  EXPECT_NEAR(exact.truth().y, -0.5, 1e-12);
  EXPECT_NEAR(exact.truth().heading, kPi / 2, 1e-12);
  EXPECT_NEAR(exact.odometry().y, -0.5, 1e-12);
  ASSERT_EQ(exact.path().size(), 2u);
  EXPECT_NEAR(pathLength(exact.path()), 0.5, 1e-12);

  Rng rng2(5);
  MotionNoise n{.turn_sigma = 0.1, .turn_bias_sigma = 0.05, .drive_sigma = 0.1};
  Robot noisy(env, Pose{.x = -1, .y = -1, .heading = 0}, n, rng2);
  noisy.move(kPi / 2, 0.5);
  EXPECT_NE(noisy.truth().heading, noisy.odometry().heading);
  EXPECT_NEAR(noisy.odometry().heading, kPi / 2, 1e-12);  // odometry integrates the commands
  // The documented model, r (1 + N(0, turn_sigma)) + N(0, turn_bias_sigma), drawn in that order.
  Rng draws(5);
  const double turn_rel = draws.gaussian(n.turn_sigma), turn_abs = draws.gaussian(n.turn_bias_sigma);
  EXPECT_NEAR(noisy.truth().heading, kPi / 2 * (1 + turn_rel) + turn_abs, 1e-12);

  const Dataset ds = roomPanorama();
  const GridEnvironment grid(ds, 0);
  Rng rng3(5);
  Robot holo(grid, Pose{.x = 0, .y = 0, .heading = 0}, MotionNoise{}, rng3);
  holo.move(kPi / 2, 0.3);
  EXPECT_NEAR(holo.truth().y, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(holo.truth().heading, 0.0);
  EXPECT_DOUBLE_EQ(holo.odometry().heading, 0.0);
}

}  // namespace
}  // namespace hl
