#include "sim/projection.h"

#include <cmath>

#include "geometry/angles.h"
#include "geometry/rotation.h"

namespace hl {

namespace {

// t in [lo, hi] with model(t) == target for a monotonic model, by bisection (robust; only
// used for ground truth, not per pixel).
std::optional<double> invert(const ElevationModel& model, double target, double lo, double hi) {
  double flo = model(lo) - target, fhi = model(hi) - target;
  if (flo == 0) return lo;
  if (fhi == 0) return hi;
  if ((flo > 0) == (fhi > 0)) return std::nullopt;
  for (int i = 0; i < 100 && hi - lo > 1e-13; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double fm = model(mid) - target;
    if ((fm > 0) == (flo > 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

bool inside(const cv::Point2d& p, int w, int h) { return p.x >= -0.5 && p.y >= -0.5 && p.x < w - 0.5 && p.y < h - 0.5; }

std::optional<cv::Point2d> pinholeProject(const PinholeIntrinsics& k, const Eigen::Matrix3d& cam_to_robot,
                                          const Eigen::Vector3d& d, double* off_axis) {
  const Eigen::Vector3d c = cam_to_robot.transpose() * d;
  if (!(c.z() > 0)) return std::nullopt;
  const cv::Point2d px(k.fx * c.x() / c.z() + k.cx, k.fy * c.y() / c.z() + k.cy);
  if (!inside(px, k.width, k.height)) return std::nullopt;
  if (off_axis) *off_axis = std::hypot(c.x(), c.y()) / c.z();
  return px;
}

}  // namespace

std::optional<cv::Point2d> projectDirection(const ViewSpec& spec, const Eigen::Vector3d& d) {
  if (!d.allFinite() || d.squaredNorm() == 0) return std::nullopt;
  const CameraMount& m = spec.mount;
  switch (spec.kind) {
    case ViewKind::Panorama:
    case ViewKind::OmniRaw: {
      const Eigen::Vector3d l = (rotZ(m.pan) * rotY(m.tilt)).transpose() * d;
      const double az = std::atan2(l.y(), l.x());
      const double el = std::atan2(l.z(), std::hypot(l.x(), l.y()));
      if (spec.kind == ViewKind::Panorama) {
        const PanoramaModel& p = spec.panorama;
        if (!p.elevation.defined() || p.width <= 0) return std::nullopt;
        const double step = kTwoPi / p.width;
        const double rel = p.clockwise ? p.azimuth_left - az : az - p.azimuth_left;
        double u = wrapPositive(rel) / step - 0.5;
        if (u >= p.width - 0.5) u -= p.width;  // rounding at the seam
        const auto v = invert(p.elevation, el, -0.5, p.height - 0.5);
        if (!v) return std::nullopt;
        return cv::Point2d(u, *v);
      }
      const OmniRawModel& o = spec.omni;
      if (!o.elevation.defined()) return std::nullopt;
      const auto r = invert(o.elevation, el, o.r_inner, o.r_outer);
      if (!r) return std::nullopt;
      const cv::Point2d px(o.cx - *r * std::sin(az), o.cy - *r * std::cos(az));
      if (!inside(px, o.width, o.height)) return std::nullopt;
      return px;
    }
    case ViewKind::Rgbd:
    case ViewKind::Mono: return pinholeProject(spec.pinhole, rotZ(m.pan) * rotY(m.tilt) * opticalToRobot(), d, nullptr);
    case ViewKind::StereoStrip: {
      std::optional<cv::Point2d> best;
      double best_off = 0, left = 0;
      const auto& subs = spec.strip.sub_images;
      for (size_t i = 0; i < subs.size() && i < spec.strip.pans.size(); ++i) {
        double off = 0;
        const auto px =
            pinholeProject(subs[i], rotZ(m.pan + spec.strip.pans[i]) * rotY(m.tilt) * opticalToRobot(), d, &off);
        if (px && (!best || off < best_off)) {
          best = cv::Point2d(px->x + left, px->y);
          best_off = off;
        }
        left += subs[i].width;
      }
      return best;
    }
  }
  return std::nullopt;
}

std::optional<cv::Point2d> projectToPixel(const ViewSpec& spec, const Eigen::Vector3d& p_robot) {
  return projectDirection(spec, p_robot - spec.mount.position);
}

}  // namespace hl
