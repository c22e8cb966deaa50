#pragma once
// Accelerometer samples to roll and pitch, for TUM RGB-D (accelerometer.txt) and EuRoC/ASL
// (imu0/data.csv). At rest an accelerometer measures the specific force, +g upward, so in
// the robot frame (x forward, y left, z up) with R = Rz(h) Ry(pitch) Rx(roll):
//   roll = atan2(ay, az),  pitch = atan2(-ax, sqrt(ay^2 + az^2)).
// Sensor axes are mapped to the robot frame first by an axis string naming, for robot x, y
// and z, the signed sensor axis: TUM (Kinect, camera axes x right, y down, z forward)
// "z,-x,-y"; EuRoC MAV (IMU x up, z forward, from cam0's T_BS) "z,-y,x".
//
//   Eigen::Matrix3d m = hl::parseImuAxes("z,-x,-y");
//   hl::Tilt t = hl::tiltFromAccel(m * a_sensor);

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/rotation.h"

namespace hl {

struct AccelSample {
  int line = 0;
  double t = 0;  // s
  Eigen::Vector3d a{0, 0, 0};
};

// Throws std::invalid_argument for anything but three distinct signed axes forming a rotation.
Eigen::Matrix3d parseImuAxes(const std::string& text);

Tilt tiltFromAccel(const Eigen::Vector3d& a_robot);

// TUM accelerometer.txt: "timestamp ax ay az" (s, m/s^2), '#' comments.
std::vector<AccelSample> parseTumAccelerometer(const std::string& text, const std::filesystem::path& file);
// EuRoC imu0/data.csv: "#timestamp [ns],w_x,w_y,w_z [rad s^-1],a_x,a_y,a_z [m s^-2]".
std::vector<AccelSample> parseEurocImu(const std::string& text, const std::filesystem::path& file);

// Mean acceleration of the samples within `gap` of `t` (samples sorted by time), mapped by
// `axes`, as a tilt; nullopt when no sample is that close.
std::optional<Tilt> tiltAt(const std::vector<AccelSample>& samples, double t, double gap, const Eigen::Matrix3d& axes);

// Sorts by time; duplicate timestamps are an error naming the line.
void sortByTime(std::vector<AccelSample>& samples, const std::filesystem::path& file);

}  // namespace hl
