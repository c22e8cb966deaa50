#pragma once
// Camera poses from pose files (rgbd-poses, TUM ground truth) as robot poses.
//
// The camera is taken to look along the robot's x axis (robot frame = opticalToRobot() *
// optical frame), so R_wr = M * R_wc * opticalToRobot()^T, where M maps the pose file's world
// frame to ours (X, Y on the ground, Z up):
//   PoseWorld::ZUp    the file's world already has Z up (TUM: the motion-capture frame); M = I.
//   PoseWorld::YDown  the file's world is camera-style (x right, y down = gravity, z forward),
//                     as when the first camera frame defines it (slambook2's rgbd sample);
//                     M = opticalToRobot(): X = z, Y = -x, Z = -y.
// Heading, roll and pitch follow R_wr = Rz(heading) Ry(pitch) Rx(roll); Pose::z is the height.
//
//   auto rows = hl::parsePoseRows(text, "pose.txt", false);        // tx ty tz qx qy qz qw
//   hl::Pose p = hl::robotPoseFromCamera(rows[0].q, rows[0].t, hl::PoseWorld::YDown);

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "geometry/pose.h"

namespace hl {

enum class PoseWorld { ZUp, YDown };

struct PoseRow {
  int line = 0;
  std::optional<double> timestamp;  // s, when the file has a leading timestamp column
  std::string timestamp_text;       // as written (ids are made from it)
  Eigen::Vector3d t{0, 0, 0};
  Eigen::Quaterniond q{1, 0, 0, 0};  // normalised
};

// Whitespace-separated "[timestamp] tx ty tz qx qy qz qw" (quaternion w last), '#' comments.
// Quaternions must have a norm within 1 % of one (then normalised). Throws DatasetError.
std::vector<PoseRow> parsePoseRows(const std::string& text, const std::filesystem::path& file, bool timestamped);

Pose robotPoseFromCamera(const Eigen::Quaterniond& q_wc, const Eigen::Vector3d& t_wc, PoseWorld world);

}  // namespace hl
