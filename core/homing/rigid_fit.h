#pragma once
// Planar rigid motion between two matched point sets, robustly: RANSAC over pairs of
// matches plus a least-squares (2D Kabsch / Umeyama without scale) fit on the inliers.
// Used by the `rigid` method and by HSV/RHSV's `outlier_rejection = ransac`.
// Not from the seeds (ALGORITHMS.md section 6).
//
//   // c_i ~ R(theta) * h_i + t  (home points mapped into the current frame)
//   auto fit = hl::ransacPlanarMotion(home_xy, current_xy, ranges, hl::RigidRansacOptions{});
//   if (fit) { double dir = std::atan2(fit->motion.t.y(), fit->motion.t.x()); }

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hl {

struct PlanarMotion {
  double theta = 0.0;                           // rad
  Eigen::Vector2d t = Eigen::Vector2d::Zero();  // m
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const;
};

// Least-squares motion mapping h onto c (equal sizes). std::nullopt if fewer than 2 points
// or all points coincide.
std::optional<PlanarMotion> fitPlanarMotion(const std::vector<Eigen::Vector2d>& h,
                                            const std::vector<Eigen::Vector2d>& c);

struct RigidRansacOptions {
  int iterations = 200;           // samples (all pairs are tried instead when there are fewer)
  double threshold = 0.10;        // m, inlier residual at zero range
  double threshold_per_m = 0.03;  // m per m of range: stereo depth error grows with distance
  double min_separation = 0.05;   // m, a sample's two points must be this far apart
  std::uint64_t seed = 1;         // fixed: same samples every run
  std::string check() const;      // empty if valid
};

struct RigidRansacResult {
  PlanarMotion motion;
  std::vector<bool> inlier;  // parallel to the input
  int inliers = 0;
};

// `range[i]` scales the threshold of match i (e.g. |c_i|). std::nullopt without a
// hypothesis that has at least 2 inliers.
std::optional<RigidRansacResult> ransacPlanarMotion(const std::vector<Eigen::Vector2d>& h,
                                                    const std::vector<Eigen::Vector2d>& c,
                                                    const std::vector<double>& range, const RigidRansacOptions& o);

}  // namespace hl
