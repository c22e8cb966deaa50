#include "sim/raycast.h"

#include <algorithm>
#include <cmath>

#include "sim/texture.h"

namespace hl {

namespace {

constexpr double kMinDistance = 1e-9;  // m; ignores self-hits at the ray origin

void hitRects(const World& w, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& best, RayHit& out,
              bool& found) {
  for (const Rect& r : w.rects) {
    const double denom = r.normal.dot(d);
    if (std::fabs(denom) < 1e-15) continue;
    const double t = r.normal.dot(r.origin - o) / denom;
    if (!(t > kMinDistance) || t >= best) continue;
    const Eigen::Vector3d p = o + t * d - r.origin;
    const double a = p.dot(r.u_axis), b = p.dot(r.v_axis);
    if (a < 0 || a > r.u_len || b < 0 || b > r.v_len) continue;
    best = t;
    found = true;
    out.distance = t;
    out.surface = r.surface;
    out.face = 0;
    out.normal = denom < 0 ? r.normal : Eigen::Vector3d(-r.normal);
    out.uv = {a, b};
  }
}

void hitBoxes(const World& w, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& best, RayHit& out,
              bool& found) {
  if (w.boxes.empty()) return;
  const Eigen::Vector3d inv(1.0 / d.x(), 1.0 / d.y(), 1.0 / d.z());  // unused where d[k] == 0
  for (const Box& bx : w.boxes) {
    double tmin = -std::numeric_limits<double>::infinity(), tmax = best;
    int axis_min = -1, axis_max = -1;
    bool miss = false;
    for (int k = 0; k < 3 && !miss; ++k) {
      if (d[k] == 0.0) {  // parallel to this slab: inside it or never
        miss = o[k] < bx.lo[k] || o[k] > bx.hi[k];
        continue;
      }
      double t1 = (bx.lo[k] - o[k]) * inv[k], t2 = (bx.hi[k] - o[k]) * inv[k];
      if (t1 > t2) std::swap(t1, t2);
      if (t1 > tmin) tmin = t1, axis_min = k;
      if (t2 < tmax) tmax = t2, axis_max = k;
      miss = tmin > tmax;
    }
    if (miss) continue;
    double t = tmin;
    int axis = axis_min;
    if (!(t > kMinDistance)) {  // origin inside the box: the exit face
      t = tmax;
      axis = axis_max;
    }
    if (!(t > kMinDistance) || t >= best || axis < 0) continue;
    best = t;
    found = true;
    const Eigen::Vector3d p = o + t * d;
    out.distance = t;
    out.surface = bx.surface;
    out.normal = Eigen::Vector3d::Zero();
    out.normal[axis] = d[axis] > 0 ? -1.0 : 1.0;
    const bool upper = std::fabs(p[axis] - bx.hi[axis]) < std::fabs(p[axis] - bx.lo[axis]);
    out.face = 2 * axis + (upper ? 1 : 0);
    const int a0 = axis == 0 ? 1 : 0, a1 = axis == 2 ? 1 : 2;
    // Offset per face so opposite faces do not show the same pattern.
    out.uv = {p[a0] - bx.lo[a0] + 13.7 * out.face, p[a1] - bx.lo[a1] + 7.3 * out.face};
  }
}

void hitCylinders(const World& w, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& best, RayHit& out,
                  bool& found) {
  for (const Cylinder& c : w.cylinders) {
    const double ox = o.x() - c.centre.x(), oy = o.y() - c.centre.y();
    const double a = d.x() * d.x() + d.y() * d.y();
    const double b = ox * d.x() + oy * d.y();
    const double cc = ox * ox + oy * oy - c.radius * c.radius;
    if (a > 0) {
      const double disc = b * b - a * cc;
      if (disc >= 0) {
        const double sq = std::sqrt(disc);
        for (double t : {(-b - sq) / a, (-b + sq) / a}) {
          if (!(t > kMinDistance) || t >= best) continue;
          const double z = o.z() + t * d.z();
          if (z < c.z_min || z > c.z_max) continue;
          const double px = ox + t * d.x(), py = oy + t * d.y();
          best = t;
          found = true;
          out.distance = t;
          out.surface = c.surface;
          out.face = 0;
          Eigen::Vector3d n(px / c.radius, py / c.radius, 0.0);
          out.normal = n.dot(d) > 0 ? Eigen::Vector3d(-n) : n;
          out.uv = {std::atan2(py, px) * c.radius, z - c.z_min};
          break;
        }
      }
    }
    if (d.z() != 0.0) {
      for (int cap = 0; cap < 2; ++cap) {
        const double zc = cap == 0 ? c.z_min : c.z_max;
        const double t = (zc - o.z()) / d.z();
        if (!(t > kMinDistance) || t >= best) continue;
        const double px = ox + t * d.x(), py = oy + t * d.y();
        if (px * px + py * py > c.radius * c.radius) continue;
        best = t;
        found = true;
        out.distance = t;
        out.surface = c.surface;
        out.face = 1 + cap;
        out.normal = Eigen::Vector3d(0, 0, d.z() > 0 ? -1.0 : 1.0);
        out.uv = {px + 31.0 * (cap + 1), py};
      }
    }
  }
}

}  // namespace

std::optional<RayHit> castRay(const World& w, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                              double max_distance) {
  double best = max_distance;
  RayHit hit;
  bool found = false;
  hitRects(w, origin, dir, best, hit, found);
  hitBoxes(w, origin, dir, best, hit, found);
  hitCylinders(w, origin, dir, best, hit, found);
  if (!found) return std::nullopt;
  return hit;
}

cv::Vec3f surfaceColour(const World& w, const RayHit& hit, double footprint) {
  const Material& m = w.materials[static_cast<size_t>(hit.surface)];
  cv::Vec3f c = textureColour(m, hit.uv, footprint);
  if (m.shaded) {
    // Fixed, view-independent "sun plus ambient" so faces of different orientation differ.
    static const Eigen::Vector3d kLight = Eigen::Vector3d(0.35, 0.55, 0.76).normalized();
    const double lambert = std::max(0.0, hit.normal.dot(kLight));
    c *= static_cast<float>(0.7 + 0.3 * lambert);
  }
  return c;
}

cv::Vec3f missColour(const World& w, const Eigen::Vector3d& dir) {
  if (!w.sky) return {0, 0, 0};
  // Hazy horizon to blue zenith; smooth, so it adds no features without depth.
  const double e = std::clamp(dir.z(), 0.0, 1.0);
  const cv::Vec3f horizon(235, 222, 210), zenith(205, 150, 95);
  return horizon + (zenith - horizon) * static_cast<float>(std::sqrt(e));
}

TraceResult traceRay(const World& w, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                     double angular_footprint) {
  TraceResult r;
  const auto hit = castRay(w, origin, dir);
  if (!hit) {
    r.colour = missColour(w, dir);
    return r;
  }
  r.distance = hit->distance;
  r.surface = hit->surface;
  // Grazing incidence stretches the footprint (capped: isotropic prefiltering would blur too much).
  const double cos_inc = std::max(0.25, std::fabs(hit->normal.dot(dir)));
  r.colour = surfaceColour(w, *hit, hit->distance * angular_footprint / cos_inc);
  return r;
}

}  // namespace hl
