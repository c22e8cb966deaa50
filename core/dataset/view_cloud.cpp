#include "dataset/view_cloud.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/core.hpp>

namespace hl {

std::string CloudOptions::check() const {
  if (stride < 1) return "CloudOptions.stride must be >= 1, got " + std::to_string(stride);
  if (!(max_depth > 0.0) || !std::isfinite(max_depth)) return "CloudOptions.max_depth must be finite and > 0";
  if (level && (!std::isfinite(level->roll) || !std::isfinite(level->pitch)))
    return "CloudOptions.level must have finite roll and pitch";
  return "";
}

Eigen::Vector3d levelPoint(const Eigen::Vector3d& p, const Tilt& tilt) { return tiltToLevel(tilt) * p; }

namespace {

// Throws unless the image can colour the depth pixel for pixel.
void checkImage(const View& view) {
  if (view.image.empty()) return;
  const std::string what = "viewCloud: view '" + view.spec.name + "' ";
  if (view.image.size() != view.depth.size())
    throw std::invalid_argument(what + "image size differs from its depth size");
  if (view.image.type() != CV_8UC1 && view.image.type() != CV_8UC3)
    throw std::invalid_argument(what + "image must be CV_8UC1 or CV_8UC3");
}

}  // namespace

std::vector<CloudPoint> viewCloud(const View& view, const CloudOptions& options) {
  if (const std::string err = options.check(); !err.empty()) throw std::invalid_argument("viewCloud: " + err);
  std::vector<CloudPoint> cloud;
  if (view.depth.empty()) return cloud;
  if (view.depth.type() != CV_32FC1)
    throw std::invalid_argument("viewCloud: view '" + view.spec.name + "' depth must be CV_32FC1");
  checkImage(view);
  const Eigen::Matrix3d level = options.level ? tiltToLevel(*options.level) : Eigen::Matrix3d::Identity();
  const bool colour = view.image.type() == CV_8UC3;
  for (int v = 0; v < view.depth.rows; v += options.stride) {
    const float* depth_row = view.depth.ptr<float>(v);
    for (int u = 0; u < view.depth.cols; u += options.stride) {
      const float d = depth_row[u];
      if (!(d > 0.0f) || !std::isfinite(d) || static_cast<double>(d) > options.max_depth) continue;
      const auto p = view.spec.point({static_cast<double>(u), static_cast<double>(v)}, d);
      if (!p || !p->allFinite()) continue;
      CloudPoint c;
      c.position = (level * *p).cast<float>();
      if (view.image.empty()) {
        c.r = c.g = c.b = 128;
      } else if (colour) {
        const cv::Vec3b bgr = view.image.at<cv::Vec3b>(v, u);
        c.r = bgr[2], c.g = bgr[1], c.b = bgr[0];
      } else {
        c.r = c.g = c.b = view.image.at<std::uint8_t>(v, u);
      }
      cloud.push_back(c);
    }
  }
  return cloud;
}

}  // namespace hl
