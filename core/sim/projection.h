#pragma once
// Where a robot-frame point appears in a view: the inverse of ViewSpec::ray (used for
// ground truth in tests and for projecting world landmarks). It follows view_spec.cpp's
// conventions kind by kind; a test checks project(ray(px)) == px for every kind.
//
//   if (auto px = hl::projectToPixel(spec, pose.worldToRobot(landmark))) draw(*px);
//
// Stereo strips: a point in the overlap of two sub-images is reported in the one whose
// optical axis is nearest to it.

#include <optional>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include "dataset/view_spec.h"

namespace hl {

std::optional<cv::Point2d> projectToPixel(const ViewSpec& spec, const Eigen::Vector3d& p_robot);

// Robot-frame unit direction -> pixel, ignoring the camera's offset on the robot (points at infinity).
std::optional<cv::Point2d> projectDirection(const ViewSpec& spec, const Eigen::Vector3d& dir_robot);

}  // namespace hl
