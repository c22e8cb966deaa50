#pragma once
// One moment of a recording: image files for each of the dataset's views plus the robot's
// other sensors. Absent readings are std::nullopt, never NaN.
//
//   const hl::Snapshot& s = dataset.snapshots[0];
//   if (s.imu) level = hl::tiltToLevel(*s.imu);

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "geometry/pose.h"

namespace hl {

inline constexpr int kSonarCount = 16;
using SonarRanges = std::array<double, kSonarCount>;  // m, in the dataset's sonar order

// Sets a snapshot can belong to; any other name is a route.
inline constexpr const char* kSetHome = "home";
inline constexpr const char* kSetCurrent = "current";

struct ViewFiles {
  std::string image;  // relative to the dataset root
  std::string depth;  // relative to the dataset root; empty when the view has no depth
};

struct GridCell {
  int i = 0, j = 0;
  bool operator==(const GridCell&) const = default;
};

struct Snapshot {
  std::string id;                    // unique in the dataset
  std::string set;                   // "home", "current", a route name, or empty
  std::vector<ViewFiles> views;      // parallel to Dataset::views
  std::optional<Pose> ground_truth;  // x, y, heading (and true tilt when simulated)
  std::optional<Tilt> imu;           // measured roll and pitch, rad
  std::optional<double> compass;     // measured heading, rad, CCW from world X
  std::optional<SonarRanges> sonar;  // m
  std::optional<double> timestamp;   // s
  std::optional<GridCell> cell;      // grid databases
  int line = 0;                      // row in the dataset's snapshot table, for error messages
  double view_turn = 0.0;            // rad, CCW: --rotate-views turns the panoramas by this at load
};

}  // namespace hl
