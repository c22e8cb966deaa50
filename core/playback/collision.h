#pragma once
// The plane footprints of a world's obstacles and a disc-shaped robot against them.
//
//   std::vector<hl::Footprint> obs = hl::obstacleFootprints(world, /*robot_height=*/0.5);
//   bool hit = hl::discHits(obs, {0.3, 1.2}, /*radius=*/0.25);
//   auto end = hl::sweepDisc(obs, from, to, 0.25, /*step=*/0.02);  // last free point, if blocked
//
// Boxes give their axis-aligned rectangle, cylinders their circle, vertical rectangles
// (walls, barriers, posters) the segment they stand on. Rectangles that are not vertical
// (floor, ceiling, anything tilted) are no obstacle to a robot on the ground, and neither
// is anything entirely above `robot_height` (it passes underneath) or below the ground.

#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/world.h"

namespace hl {

struct Footprint {
  enum class Kind { Box, Circle, Segment };
  Kind kind = Kind::Box;
  Eigen::Vector2d a{0, 0}, b{0, 0};  // Box: min and max corner; Circle: a = centre; Segment: ends
  double radius = 0.0;               // Circle
};

std::vector<Footprint> obstacleFootprints(const World& w, double robot_height);

// Planar distance from `p` to the footprint (0 inside a box or circle).
double distanceTo(const Footprint& f, const Eigen::Vector2d& p);

// True when a disc of `radius` at `p` overlaps any footprint (touching counts as free).
bool discHits(const std::vector<Footprint>& obstacles, const Eigen::Vector2d& p, double radius);

// Sweeps the disc from `from` to `to` in increments of at most `step` (m). std::nullopt
// when the whole move is free; else the last free position reached (`from` itself when it
// is already blocked there).
std::optional<Eigen::Vector2d> sweepDisc(const std::vector<Footprint>& obstacles, const Eigen::Vector2d& from,
                                         const Eigen::Vector2d& to, double radius, double step);

// Outline of a footprint as line segments (circles as 24-gons), for maps.
std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> outline(const Footprint& f);

}  // namespace hl
