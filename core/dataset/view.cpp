#include "dataset/view.h"

#include <cmath>

namespace hl {

std::optional<float> View::depthAt(cv::Point2d px) const {
  if (depth.empty() || !std::isfinite(px.x) || !std::isfinite(px.y)) return std::nullopt;
  const int u = static_cast<int>(std::lround(px.x)), v = static_cast<int>(std::lround(px.y));
  if (u < 0 || v < 0 || u >= depth.cols || v >= depth.rows) return std::nullopt;
  const float d = depth.at<float>(v, u);
  if (!(d > 0.0f) || !std::isfinite(d)) return std::nullopt;
  return d;
}

std::optional<Eigen::Vector3d> View::point(cv::Point2d px) const {
  const auto d = depthAt(px);
  if (!d) return std::nullopt;
  return spec.point(px, *d);
}

}  // namespace hl
