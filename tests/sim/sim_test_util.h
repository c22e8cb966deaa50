#pragma once
// Test scenes with known geometry and image measurements for the sim tests.
//
//   hl::World w = hl::test::markerWorld(camera, dir, 2.0, 0.08);
//   auto c = hl::test::brightCentroid(view.image);

#include <optional>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/world.h"

namespace hl::test {

inline constexpr float kDark = 20.0f;

// Two unit vectors completing `n` to a right-handed frame.
inline void basis(const Eigen::Vector3d& n, Eigen::Vector3d& a, Eigen::Vector3d& b) {
  a = (std::fabs(n.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX()).cross(n).normalized();
  b = n.cross(a);
}

// A large dark plane perpendicular to `dir` at `dist` from `camera` (world frame) with a
// white square of side `size` centred on that axis, 1 mm in front of the plane. Unshaded.
inline World markerWorld(const Eigen::Vector3d& camera, const Eigen::Vector3d& dir, double dist, double size,
                         Eigen::Vector3d* marker_centre = nullptr) {
  World w;
  w.name = "marker";
  const Eigen::Vector3d n = dir.normalized();
  Eigen::Vector3d a, b;
  basis(n, a, b);
  const Eigen::Vector3d c = camera + dist * n;
  const double big = 4.0 * dist;
  w.addRect(c - big * a - big * b, a, b, 2 * big, 2 * big, Material::solid({kDark, kDark, kDark}, false));
  const Eigen::Vector3d mc = c - 0.001 * n;
  w.addRect(mc - 0.5 * size * a - 0.5 * size * b, a, b, size, size, Material::solid({255, 255, 255}, false));
  if (marker_centre) *marker_centre = mc;
  return w;
}

// Intensity-weighted centroid of pixels brighter than the dark background.
inline std::optional<cv::Point2d> brightCentroid(const cv::Mat& bgr) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  double sw = 0, su = 0, sv = 0;
  for (int v = 0; v < grey.rows; ++v)
    for (int u = 0; u < grey.cols; ++u) {
      const double w = (grey.at<uchar>(v, u) - kDark - 2.0) / (255.0 - kDark);
      if (w <= 0) continue;
      sw += w;
      su += w * u;
      sv += w * v;
    }
  if (sw < 1.0) return std::nullopt;
  return cv::Point2d(su / sw, sv / sw);
}

}  // namespace hl::test
