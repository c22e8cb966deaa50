#pragma once
// Goedemé et al.'s local map and tracking EKF (section IV-B.1; docs/algorithms.md section 4.2).
// State (x, y, psi, v, d_1, theta_1, ..., d_N, theta_N): the robot pose and speed in a map
// centred at the pose where the matches were made (the start), and every feature in polar
// coordinates about that start. Constant velocity motion model (eq. 5) with a known turn
// rate as control input; measurements are the features' bearings from the current pose.
// The scale is fixed by giving one feature distance zero variance; dropping a feature
// removes its rows and columns (as [24] of Goedemé et al. 2005 does).
//
//   hl::LocalMapEkf ekf;
//   ekf.initialize({{.id = 0, .distance = 2.1, .bearing = 0.3, .var_distance = 0.04, .var_bearing = 1e-4}, ...},
//                  /*scale_feature=*/0);
//   ekf.predict(0.1);                       // dt in s (turn rate 0)
//   ekf.update({{0, 0.31}, {3, -1.2}});     // (feature id, bearing in the robot frame)
//   ekf.drop(3);                            // tracking lost feature 3 (or drop({3, 5}))
//   Eigen::Vector3d p = ekf.pose();         // x, y, psi
//
// Deviation from the printed text: eq. 8 as printed rotates the feature offset by +psi;
// the robot-frame offset needs R(psi)^T, i.e. bearing = atan2(r_y, r_x) - psi, used here.
// Addition: the known turn rate as control input (eq. 5 moves x, y only; psi and v are
// random walks). Dropping the scale feature re-anchors the scale on the remaining feature
// with the smallest relative distance variance by conditioning on its current estimate.
// Limitation (measured, tests/homing/ekf_test.cpp): the polar parametrisation linearises
// badly when prior distance errors are large against precise bearings (20 % vs 0.3 deg:
// mean NEES 24x its dof); update_iterations > 1 (iterated EKF) removes most of that.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "geometry/angles.h"

namespace hl {

struct LocalMapEkfOptions {
  double bearing_sigma = deg2rad(0.5);  // rad, noise of one tracked bearing
  double accel_sigma = 0.1;             // map units / s^2, random acceleration
  double turn_sigma = deg2rad(2.0);     // rad / s, random turn beyond the commanded one
  double initial_speed = 0.0;           // map units / s
  double initial_speed_sigma = 0.5;     // map units / s
  int update_iterations = 1;            // 1: the plain EKF of Goedemé et al. 2005; more: iterated EKF
  std::string check() const;            // empty if valid, else what is wrong
};

struct MapFeature {
  int id = 0;
  double distance = 1.0;      // d_i, map units, from the start
  double bearing = 0.0;       // theta_i, rad, from the start (map frame)
  double var_distance = 0.0;  // prior variances
  double var_bearing = 0.0;
};

class LocalMapEkf {
 public:
  static constexpr Eigen::Index kPoseDims = 4;  // x, y, psi, v

  explicit LocalMapEkf(LocalMapEkfOptions o = {}) : o_(o) {}

  // Pose (0, 0, 0) with zero variance: the map is defined by the start pose. The scale
  // feature's distance variance is forced to zero.
  void initialize(const std::vector<MapFeature>& features, int scale_feature);
  void predict(double dt, double turn_rate = 0.0);
  // Bearings (robot frame) of tracked features by id; unknown ids are ignored.
  void update(const std::vector<std::pair<int, double>>& bearings);
  // Removes a feature; false if it is not in the map.
  bool drop(int id);
  // Removes several in one pass over the covariance (the same result as dropping them one by
  // one in this order); returns how many were in the map.
  int drop(const std::vector<int>& ids);

  const Eigen::VectorXd& state() const { return x_; }
  const Eigen::MatrixXd& covariance() const { return P_; }
  Eigen::Vector3d pose() const { return x_.head<3>(); }
  double speed() const { return x_(3); }
  const std::vector<int>& ids() const { return ids_; }
  int scaleFeature() const { return scale_id_; }
  // State index of feature `id`'s distance (its bearing follows), or -1.
  Eigen::Index slot(int id) const;
  std::optional<Eigen::Vector2d> featurePosition(int id) const;  // map frame
  // Predicted bearing of a feature from the current pose (robot frame).
  std::optional<double> predictBearing(int id) const;
  const LocalMapEkfOptions& options() const { return o_; }

 private:
  LocalMapEkfOptions o_;
  Eigen::VectorXd x_;
  Eigen::MatrixXd P_;
  std::vector<int> ids_;
  int scale_id_ = -1;
};

// Bearing of the point (d, theta) (map polar) from pose (x, y, psi), with its Jacobians
// with respect to (x, y, psi) and (d, theta). Shared by both Goedemé et al. 2005 filters.
struct BearingJacobian {
  double bearing = 0.0;
  Eigen::RowVector3d d_pose;
  Eigen::RowVector2d d_feature;
};
BearingJacobian polarBearing(const Eigen::Vector3d& pose, double d, double theta);

}  // namespace hl
