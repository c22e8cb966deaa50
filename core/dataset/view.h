#pragma once
// A view with its pixels: the spec plus the decoded image and depth (float metres, 0 = none).
//
//   hl::View v = hl::loadViews(ds, snap)[0];
//   if (auto p = v.point({u, v})) use(*p);      // robot-frame 3D point, where depth exists

#include <optional>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "dataset/view_spec.h"

namespace hl {

struct View {
  ViewSpec spec;
  cv::Mat image;  // CV_8UC1 or CV_8UC3 (BGR), spec.imageSize()
  cv::Mat depth;  // CV_32FC1 metres, 0 = no reading; empty when the view has no depth

  std::optional<double> bearing(cv::Point2d px) const { return spec.bearing(px); }
  std::optional<double> elevation(cv::Point2d px) const { return spec.elevation(px); }
  // Depth at the nearest pixel, if there is a reading.
  std::optional<float> depthAt(cv::Point2d px) const;
  std::optional<Eigen::Vector3d> point(cv::Point2d px) const;
};

}  // namespace hl
