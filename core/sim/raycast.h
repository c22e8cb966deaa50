#pragma once
// Nearest hit of a world-frame ray, and the colour seen along it. Used by the renderer
// (colour and depth) and by the sonar model (distance only).
//
//   if (auto hit = hl::castRay(world, origin, dir)) range = hit->distance;   // dir is unit
//   hl::TraceResult r = hl::traceRay(world, origin, dir, footprint_per_metre);

#include <limits>
#include <optional>

#include <Eigen/Core>
#include <opencv2/core/matx.hpp>

#include "sim/world.h"

namespace hl {

struct RayHit {
  double distance = 0.0;            // m along the unit direction
  int surface = -1;                 // World::materials index
  int face = 0;                     // box: 0..5 = -x, +x, -y, +y, -z, +z; cylinder: 0 side, 1 bottom, 2 top
  Eigen::Vector3d normal{0, 0, 1};  // unit, on the side the ray came from
  Eigen::Vector2d uv{0, 0};         // surface coordinates, m
};

// Nearest intersection with distance in (0, max_distance); `dir` must be unit length.
std::optional<RayHit> castRay(const World& w, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                              double max_distance = std::numeric_limits<double>::infinity());

// Colour (BGR, 0..255 floats) of a hit; `footprint` in metres (texture prefilter).
cv::Vec3f surfaceColour(const World& w, const RayHit& hit, double footprint);
// What a ray that hits nothing sees: the sky gradient, or black.
cv::Vec3f missColour(const World& w, const Eigen::Vector3d& dir);

struct TraceResult {
  double distance = 0.0;  // m, 0 when nothing was hit
  int surface = -1;       // -1 when nothing was hit
  cv::Vec3f colour{0, 0, 0};
};

// `angular_footprint` is the angle (rad) one sample spans; the surface footprint follows
// from distance and incidence.
TraceResult traceRay(const World& w, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                     double angular_footprint = 0.0);

}  // namespace hl
