#pragma once
// Everything a homing method may use besides the matches: IMU tilt and compass of both
// views, the current sonar ranges, the previous step's distance (RHSV's near-filter
// schedule) and, for Goedemé et al.'s EKF, the tracked frames since the matches were made.
//
//   hl::HomingInput in;
//   in.matches = correspondences;
//   in.home_tilt = home_snapshot.imu;  in.current_tilt = current_snapshot.imu;
//   in.home_compass = home_snapshot.compass;  in.current_compass = current_snapshot.compass;
//   in.step = 3;  in.previous_distance = last.distance;
//   hl::HomingVector v = method->compute(in);

#include <optional>

#include <Eigen/Core>
#include <vector>

#include "dataset/dataset.h"
#include "dataset/snapshot.h"
#include "dataset/view.h"
#include "geometry/rotation.h"
#include "homing/correspondence.h"

namespace hl {

// One frame of KLT tracking after the wide-baseline match (Goedemé et al. 2005 section II-B): the
// bearing of each correspondence in this frame, std::nullopt once tracking has lost it.
struct TrackedFrame {
  double dt = 0.0;                              // s since the previous frame (or the matched view)
  double turn_rate = 0.0;                       // rad/s, commanded turn (known control input)
  std::vector<std::optional<double>> bearings;  // parallel to HomingInput::matches
};

// A panorama taken a short known step from the current view, for DID (Zeil et al. 2003):
// a grid neighbour, or a test step in a world.
struct TestView {
  View view;
  Eigen::Vector2d offset{0, 0};  // m, where it was taken, in the current robot frame
  double turn = 0.0;             // rad, its heading minus the current view's
};

struct HomingInput {
  std::vector<Correspondence> matches;
  std::optional<Tilt> home_tilt;          // rad, IMU at home (p_level = Ry(pitch) Rx(roll) p)
  std::optional<Tilt> current_tilt;       // rad, IMU now
  std::optional<double> home_compass;     // rad, measured heading at home, CCW from world X
  std::optional<double> current_compass;  // rad, measured heading now
  std::optional<SonarRanges> sonar;       // m, current sonar ranges
  SonarConfig sonar_config = SonarConfig::pioneer3at();
  std::optional<double> previous_distance;  // m, previous step's distance estimate
  int step = 0;                             // homing step, 0 = first
  std::vector<TrackedFrame> track;          // frames after the current view (goedeme-ekf)
  // The matched view's images when it is a 360-degree panorama, for the whole-image methods
  // (core/holistic); unset otherwise.
  std::optional<View> home_panorama, current_panorama;
  // Views a short step away, for the methods that declare MethodInfo::test_views (did).
  std::vector<TestView> test_views;
};

}  // namespace hl
