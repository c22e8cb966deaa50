#pragma once
// Where a playback happens: what the robot sees and senses at a true pose, and
// how far a commanded straight move gets before it hits something.
//
//   hl::WorldEnvironment lab(hl::makeWorld("lab", 1), hl::simStripSpec(160, 120), {});
//   hl::Rng rng(7);
//   hl::Observation o = lab.observe(pose, rng);          // rendered view + IMU, compass, sonar
//   hl::MoveResult m = lab.move(pose, target);           // m.pose stops short of a wall
//
//   hl::GridEnvironment db(dataset, /*view=*/0);         // a grid database: nearest image
//
// A synthetic world renders the view at the true pose (with its roll and pitch), simulates
// the IMU, compass and sonar with the configured noise (draw order: IMU roll, pitch, compass,
// 16 sonars), and checks a disc-shaped robot against the scene's boxes, cylinders and
// vertical rectangles (playback/collision.h), room walls included. A grid database has no
// images between its cells: the observation is the snapshot nearest to the position (its
// own recorded sensors, no noise added, its own heading), moves never collide, and leaving
// the grid's extent by more than half a cell stops the move at the border. The robot on a
// grid is holonomic (fixedHeading): every image has the database's heading, so turning
// would change nothing the robot sees; the runner applies translations only.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dataset/dataset.h"
#include "dataset/view.h"
#include "geometry/pose.h"
#include "playback/collision.h"
#include "sim/render.h"
#include "sim/sensors.h"
#include "sim/world.h"
#include "util/random.h"

namespace hl {

struct Observation {
  View view;                         // the current view
  std::optional<Tilt> imu;           // measured roll and pitch
  std::optional<double> compass;     // measured heading, rad, CCW from world X
  std::optional<SonarRanges> sonar;  // m
  std::string source;                // grid database: id of the snapshot shown; "" when rendered
  Pose view_pose;                    // where the view was really taken (the cell's pose on a grid)
};

struct MoveResult {
  Pose pose;               // where the robot ended (the target unless blocked)
  bool collided = false;   // a synthetic world: the robot touched an obstacle on the way
  bool left_area = false;  // a grid database: the move would have left the grid
};

// A line segment of the map drawn under trajectories (walls, box and cylinder outlines).
struct MapSegment {
  Eigen::Vector2d a, b;
};

class Environment {
 public:
  virtual ~Environment() = default;
  // Everything the robot senses at `true_pose`. Draws noise from `rng` in a fixed order.
  virtual Observation observe(const Pose& true_pose, Rng& rng) const = 0;
  // Sonar alone (RHSV re-reads it every short step without a new image).
  virtual std::optional<SonarRanges> sonar(const Pose& true_pose, Rng& rng) const = 0;
  // Straight planar move from `from` to `to` (heading and tilt of `to` kept).
  virtual MoveResult move(const Pose& from, const Pose& to) const = 0;
  // True when the robot's heading cannot change the view (grid databases).
  virtual bool fixedHeading() const = 0;
  virtual SonarConfig sonarConfig() const = 0;
  virtual Eigen::AlignedBox2d extent() const = 0;  // area shown in plots
  virtual std::vector<MapSegment> map() const = 0;
  virtual std::string describe() const = 0;  // "world lab (seed 1)", "dataset room-panorama"
};

struct WorldEnvironmentOptions {
  SensorNoise noise;             // IMU, compass and sonar noise
  RenderOptions render;          // supersampling, threads
  double robot_radius = 0.25;    // m, disc used for collisions (Pioneer 3-AT: about 0.26 m)
  double robot_height = 0.5;     // m, obstacles lower than this are hit; higher ones pass over
  double collision_step = 0.02;  // m, resolution of the collision sweep along a move
  std::string check() const;     // empty if valid
};

class WorldEnvironment : public Environment {
 public:
  // Throws std::invalid_argument for an inconsistent spec or invalid options.
  WorldEnvironment(World world, ViewSpec spec, WorldEnvironmentOptions options = {});
  Observation observe(const Pose& true_pose, Rng& rng) const override;
  std::optional<SonarRanges> sonar(const Pose& true_pose, Rng& rng) const override;
  MoveResult move(const Pose& from, const Pose& to) const override;
  bool fixedHeading() const override { return false; }
  SonarConfig sonarConfig() const override { return SonarConfig::pioneer3at(); }
  Eigen::AlignedBox2d extent() const override;
  std::vector<MapSegment> map() const override;
  std::string describe() const override;

  // True when a robot disc at (x, y) overlaps an obstacle.
  bool blocked(const Eigen::Vector2d& p) const;
  const World& world() const { return world_; }
  const ViewSpec& spec() const { return spec_; }
  const WorldEnvironmentOptions& options() const { return options_; }
  const std::vector<Footprint>& obstacles() const { return obstacles_; }

 private:
  World world_;
  ViewSpec spec_;
  WorldEnvironmentOptions options_;
  std::vector<Footprint> obstacles_;  // of world_, for robot_height
};

class GridEnvironment : public Environment {
 public:
  // Needs a grid layout and ground truth on the snapshots used (those with a cell and a
  // pose). Throws DatasetError naming the dataset if there are none. `view` indexes
  // Dataset::views. Images are read from disk at each observation.
  GridEnvironment(const Dataset& ds, int view);
  Observation observe(const Pose& true_pose, Rng& rng) const override;
  std::optional<SonarRanges> sonar(const Pose& true_pose, Rng& rng) const override;
  MoveResult move(const Pose& from, const Pose& to) const override;
  bool fixedHeading() const override { return true; }
  SonarConfig sonarConfig() const override { return ds_.sonar; }
  Eigen::AlignedBox2d extent() const override;
  std::vector<MapSegment> map() const override;
  std::string describe() const override;

  // The snapshot whose ground-truth position is nearest to `p` (ties: first in the table).
  const Snapshot& nearest(const Eigen::Vector2d& p) const;
  // What the robot senses at snapshot `s` (any snapshot of the dataset, e.g. the home):
  // its view, IMU, compass and sonar as recorded. Throws DatasetError for a bad image.
  Observation observeSnapshot(const Snapshot& s) const;
  const Dataset& dataset() const { return ds_; }

 private:
  const Dataset& ds_;
  int view_;
  std::vector<const Snapshot*> cells_;
};

}  // namespace hl
