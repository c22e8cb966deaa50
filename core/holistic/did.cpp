#include "holistic/did.h"

#include <cmath>

#include <Eigen/Dense>

namespace hl {

std::optional<Eigen::Vector2d> didGradient(double d0, const std::vector<DidSample>& samples) {
  Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  double scale = 0.0;
  for (const DidSample& s : samples) {
    a += s.offset * s.offset.transpose();
    b += s.offset * (s.difference - d0);
    scale = std::max(scale, s.offset.squaredNorm());
  }
  // Collinear offsets leave a (near) singular normal matrix: no gradient across their line.
  if (!(scale > 0) || !(std::abs(a.determinant()) > 1e-6 * scale * scale)) return std::nullopt;
  return Eigen::Vector2d(a.ldlt().solve(b));
}

}  // namespace hl
