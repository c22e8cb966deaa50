#include "playback/collision.h"

#include <algorithm>
#include <cmath>

#include "geometry/angles.h"

namespace hl {

namespace {

// Vertical within this tolerance on the normal's z: the worlds only hold exact ones.
constexpr double kVerticalTolerance = 1e-6;

bool inHeightBand(double z_lo, double z_hi, double robot_height) { return z_hi > 0.0 && z_lo < robot_height; }

}  // namespace

std::vector<Footprint> obstacleFootprints(const World& w, double robot_height) {
  std::vector<Footprint> out;
  for (const Box& b : w.boxes) {
    if (!inHeightBand(b.lo.z(), b.hi.z(), robot_height)) continue;
    out.push_back({Footprint::Kind::Box, b.lo.head<2>(), b.hi.head<2>(), 0.0});
  }
  for (const Cylinder& c : w.cylinders) {
    if (!inHeightBand(c.z_min, c.z_max, robot_height)) continue;
    out.push_back({Footprint::Kind::Circle, c.centre, c.centre, c.radius});
  }
  for (const Rect& r : w.rects) {
    if (std::abs(r.normal.z()) > kVerticalTolerance) continue;  // floor, ceiling, tilted
    const Eigen::Vector3d corners[4] = {r.origin, r.origin + r.u_len * r.u_axis, r.origin + r.v_len * r.v_axis,
                                        r.origin + r.u_len * r.u_axis + r.v_len * r.v_axis};
    double z_lo = corners[0].z(), z_hi = corners[0].z();
    for (const auto& c : corners) {
      z_lo = std::min(z_lo, c.z());
      z_hi = std::max(z_hi, c.z());
    }
    if (!inHeightBand(z_lo, z_hi, robot_height)) continue;
    // A vertical rectangle stands on the line through its origin along the horizontal
    // direction perpendicular to its normal; its corners span the segment.
    const Eigen::Vector2d dir = Eigen::Vector2d(-r.normal.y(), r.normal.x()).normalized();
    const Eigen::Vector2d o = r.origin.head<2>();
    double t_lo = 0, t_hi = 0;
    for (const auto& c : corners) {
      const double t = dir.dot(c.head<2>() - o);
      t_lo = std::min(t_lo, t);
      t_hi = std::max(t_hi, t);
    }
    out.push_back({Footprint::Kind::Segment, o + t_lo * dir, o + t_hi * dir, 0.0});
  }
  return out;
}

double distanceTo(const Footprint& f, const Eigen::Vector2d& p) {
  switch (f.kind) {
    case Footprint::Kind::Box: {
      const Eigen::Vector2d q = p.cwiseMax(f.a).cwiseMin(f.b);
      return (p - q).norm();
    }
    case Footprint::Kind::Circle: return std::max(0.0, (p - f.a).norm() - f.radius);
    case Footprint::Kind::Segment: {
      const Eigen::Vector2d d = f.b - f.a;
      const double len2 = d.squaredNorm();
      const double t = len2 > 0 ? std::clamp((p - f.a).dot(d) / len2, 0.0, 1.0) : 0.0;
      return (p - (f.a + t * d)).norm();
    }
  }
  return 0.0;
}

bool discHits(const std::vector<Footprint>& obstacles, const Eigen::Vector2d& p, double radius) {
  return std::any_of(obstacles.begin(), obstacles.end(), [&](const Footprint& f) { return distanceTo(f, p) < radius; });
}

std::optional<Eigen::Vector2d> sweepDisc(const std::vector<Footprint>& obstacles, const Eigen::Vector2d& from,
                                         const Eigen::Vector2d& to, double radius, double step) {
  if (discHits(obstacles, from, radius)) return from;
  const double len = (to - from).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
  Eigen::Vector2d last = from;
  for (int k = 1; k <= n; ++k) {
    const Eigen::Vector2d p = from + (static_cast<double>(k) / n) * (to - from);
    if (discHits(obstacles, p, radius)) return last;
    last = p;
  }
  return std::nullopt;
}

std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> outline(const Footprint& f) {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> s;
  switch (f.kind) {
    case Footprint::Kind::Box: {
      const Eigen::Vector2d c[4] = {f.a, {f.b.x(), f.a.y()}, f.b, {f.a.x(), f.b.y()}};
      for (int k = 0; k < 4; ++k) s.emplace_back(c[k], c[(k + 1) % 4]);
      break;
    }
    case Footprint::Kind::Circle: {
      constexpr int kSides = 24;
      auto at = [&](int k) {
        const double a = kTwoPi * k / kSides;
        return Eigen::Vector2d(f.a + f.radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
      };
      for (int k = 0; k < kSides; ++k) s.emplace_back(at(k), at(k + 1));
      break;
    }
    case Footprint::Kind::Segment: s.emplace_back(f.a, f.b); break;
  }
  return s;
}

}  // namespace hl
