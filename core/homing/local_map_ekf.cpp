#include "homing/local_map_ekf.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "homing/dense_update.h"

namespace hl {

std::string LocalMapEkfOptions::check() const {
  std::ostringstream e;
  if (!(bearing_sigma > 0) || !std::isfinite(bearing_sigma)) e << "bearing_sigma must be positive; ";
  if (!(accel_sigma >= 0) || !std::isfinite(accel_sigma)) e << "accel_sigma must be >= 0; ";
  if (!(turn_sigma >= 0) || !std::isfinite(turn_sigma)) e << "turn_sigma must be >= 0; ";
  if (!std::isfinite(initial_speed)) e << "initial_speed must be finite; ";
  if (!(initial_speed_sigma >= 0) || !std::isfinite(initial_speed_sigma)) e << "initial_speed_sigma must be >= 0; ";
  if (update_iterations < 1) e << "update_iterations must be >= 1; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

BearingJacobian polarBearing(const Eigen::Vector3d& pose, double d, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double rx = d * ct - pose.x(), ry = d * st - pose.y();
  const double q = std::max(rx * rx + ry * ry, 1e-18);
  BearingJacobian j;
  j.bearing = wrap(std::atan2(ry, rx) - pose.z());
  j.d_pose << ry / q, -rx / q, -1.0;
  j.d_feature << (-ry * ct + rx * st) / q, d * (ry * st + rx * ct) / q;
  return j;
}

void LocalMapEkf::initialize(const std::vector<MapFeature>& features, int scale_feature) {
  const Eigen::Index n = kPoseDims + 2 * static_cast<Eigen::Index>(features.size());
  x_ = Eigen::VectorXd::Zero(n);
  P_ = Eigen::MatrixXd::Zero(n, n);
  ids_.clear();
  x_(3) = o_.initial_speed;
  P_(3, 3) = o_.initial_speed_sigma * o_.initial_speed_sigma;
  for (size_t k = 0; k < features.size(); ++k) {
    const Eigen::Index s = kPoseDims + 2 * static_cast<Eigen::Index>(k);
    x_(s) = features[k].distance;
    x_(s + 1) = wrap(features[k].bearing);
    P_(s, s) = features[k].id == scale_feature ? 0.0 : features[k].var_distance;
    P_(s + 1, s + 1) = features[k].var_bearing;
    ids_.push_back(features[k].id);
  }
  scale_id_ = slot(scale_feature) >= 0 ? scale_feature : -1;
}

Eigen::Index LocalMapEkf::slot(int id) const {
  const auto it = std::find(ids_.begin(), ids_.end(), id);
  if (it == ids_.end()) return -1;
  return kPoseDims + 2 * static_cast<Eigen::Index>(it - ids_.begin());
}

std::optional<Eigen::Vector2d> LocalMapEkf::featurePosition(int id) const {
  const Eigen::Index s = slot(id);
  if (s < 0) return std::nullopt;
  return Eigen::Vector2d(x_(s) * std::cos(x_(s + 1)), x_(s) * std::sin(x_(s + 1)));
}

std::optional<double> LocalMapEkf::predictBearing(int id) const {
  const Eigen::Index s = slot(id);
  if (s < 0) return std::nullopt;
  return polarBearing(pose(), x_(s), x_(s + 1)).bearing;
}

void LocalMapEkf::predict(double dt, double turn_rate) {
  if (x_.size() == 0 || !(dt > 0)) return;
  const double psi = x_(2), v = x_(3), c = std::cos(psi), s = std::sin(psi);
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = -v * dt * s;
  F(0, 3) = dt * c;
  F(1, 2) = v * dt * c;
  F(1, 3) = dt * s;
  x_(0) += v * dt * c;
  x_(1) += v * dt * s;
  x_(2) = wrap(psi + turn_rate * dt);
  // Only the pose rows and columns change: P = F P F^T with F = diag(F4, I).
  P_.topRows(kPoseDims) = F * P_.topRows(kPoseDims);
  P_.leftCols(kPoseDims) = P_.leftCols(kPoseDims) * F.transpose();
  const Eigen::Vector4d ga(0.5 * dt * dt * c, 0.5 * dt * dt * s, 0.0, dt);  // random acceleration
  Eigen::Matrix4d Q = o_.accel_sigma * o_.accel_sigma * ga * ga.transpose();
  Q(2, 2) += o_.turn_sigma * o_.turn_sigma * dt * dt;
  P_.topLeftCorner(kPoseDims, kPoseDims) += Q;
}

void LocalMapEkf::update(const std::vector<std::pair<int, double>>& bearings) {
  std::vector<std::pair<Eigen::Index, double>> z;
  for (const auto& [id, b] : bearings) {
    const Eigen::Index s = slot(id);
    if (s >= 0 && std::isfinite(b)) z.emplace_back(s, b);
  }
  if (z.empty()) return;
  const Eigen::Index m = static_cast<Eigen::Index>(z.size()), n = x_.size();
  const double r2 = o_.bearing_sigma * o_.bearing_sigma;
  const Eigen::VectorXd x0 = x_;
  Eigen::VectorXd xi = x0;
  // Each row of H has 5 non-zeros: the pose (x, y, psi) and its feature's (d, theta).
  Eigen::MatrixXd Hp(m, 3), Hf(m, 2), PHt(n, m), S(m, m);
  // S = H P H^T + R is positive definite (R > 0): its Cholesky factor serves the iterations'
  // gains (K nu = PHt S^-1 nu, one vector solve) and, at the end, the covariance.
  const detail::DenseUpdate dense = detail::denseUpdate();
  Eigen::VectorXd step(n);
  // Iterated EKF (one iteration = the plain EKF): relinearise at the updated estimate.
  for (int it = 0; it < std::max(1, o_.update_iterations); ++it) {
    Eigen::VectorXd nu(m);
    for (Eigen::Index r = 0; r < m; ++r) {
      const auto [s, b] = z[static_cast<size_t>(r)];
      const BearingJacobian j = polarBearing(xi.head<3>(), xi(s), xi(s + 1));
      Hp.row(r) = j.d_pose;
      Hf.row(r) = j.d_feature;
      Eigen::Vector2d df(x0(s) - xi(s), wrap(x0(s + 1) - xi(s + 1)));
      const Eigen::Vector3d dp(x0(0) - xi(0), x0(1) - xi(1), wrap(x0(2) - xi(2)));
      nu(r) = wrap(b - j.bearing) - j.d_pose.dot(dp) - j.d_feature.dot(df);
    }
    for (Eigen::Index r = 0; r < m; ++r)
      PHt.col(r) = P_.leftCols<3>() * Hp.row(r).transpose() +
                   P_.middleCols<2>(z[static_cast<size_t>(r)].first) * Hf.row(r).transpose();
    // The lower half of S = H (P H^T) + R, column by column: the factor reads nothing else.
    for (Eigen::Index c = 0; c < m; ++c) {
      const double* col = PHt.col(c).data();
      for (Eigen::Index r = c; r < m; ++r) {
        const Eigen::Index s = z[static_cast<size_t>(r)].first;
        S(r, c) = Hp(r, 0) * col[0] + Hp(r, 1) * col[1] + Hp(r, 2) * col[2] + Hf(r, 0) * col[s] + Hf(r, 1) * col[s + 1];
      }
      S(c, c) += r2;
    }
    if (!dense.factor(S.data(), m))
      throw std::runtime_error("LocalMapEkf: innovation covariance not positive definite");
    dense.gain(S.data(), m, PHt.data(), n, nu.data(), step.data());
    xi = x0 + step;
    xi(2) = wrap(xi(2));
    for (Eigen::Index s = kPoseDims + 1; s < n; s += 2) xi(s) = wrap(xi(s));
  }
  x_ = xi;
  // P - K S K^T = P - W^T W with W = L^-1 (P H^T)^T: one triangular solve and a symmetric
  // rank-m update of the lower half (half the work of forming K S K^T). Zero-variance rows
  // (the scale distance) have zero columns in W and stay zero.
  dense.downdate(S.data(), m, PHt.data(), n, P_.data());
}

int LocalMapEkf::drop(const std::vector<int>& ids) {
  // Losing the scale feature re-anchors on what is left at that moment: one by one then.
  if (std::find(ids.begin(), ids.end(), scale_id_) != ids.end()) {
    int n = 0;
    for (int id : ids) n += drop(id) ? 1 : 0;
    return n;
  }
  std::vector<Eigen::Index> keep;  // state entries that stay, in order
  std::vector<int> kept_ids;
  for (Eigen::Index i = 0; i < kPoseDims; ++i) keep.push_back(i);
  for (size_t k = 0; k < ids_.size(); ++k) {
    if (std::find(ids.begin(), ids.end(), ids_[k]) != ids.end()) continue;
    const Eigen::Index s = kPoseDims + 2 * static_cast<Eigen::Index>(k);
    keep.push_back(s);
    keep.push_back(s + 1);
    kept_ids.push_back(ids_[k]);
  }
  const int removed = static_cast<int>(ids_.size() - kept_ids.size());
  if (removed == 0) return 0;
  Eigen::VectorXd x = x_(keep);
  Eigen::MatrixXd P = P_(keep, keep);  // one gather of what stays, where one drop moves it all
  x_ = std::move(x);
  P_ = std::move(P);
  ids_ = std::move(kept_ids);
  return removed;
}

bool LocalMapEkf::drop(int id) {
  const Eigen::Index s = slot(id);
  if (s < 0) return false;
  const Eigen::Index n = x_.size(), tail = n - s - 2;
  x_.segment(s, tail) = x_.tail(tail).eval();
  x_.conservativeResize(n - 2);
  P_.block(s, 0, tail, n) = P_.bottomRows(tail).eval();
  P_.block(0, s, n, tail) = P_.rightCols(tail).eval();
  P_.conservativeResize(n - 2, n - 2);
  ids_.erase(std::find(ids_.begin(), ids_.end(), id));
  if (id != scale_id_) return true;
  // Re-anchor the scale: condition on the best-known remaining distance.
  scale_id_ = -1;
  double best = 0;
  for (int other : ids_) {
    const Eigen::Index o = slot(other);
    const double rel = P_(o, o) / std::max(x_(o) * x_(o), 1e-18);
    if (scale_id_ < 0 || rel < best) {
      scale_id_ = other;
      best = rel;
    }
  }
  if (scale_id_ < 0) return true;
  const Eigen::Index j = slot(scale_id_);
  if (P_(j, j) > 0) {
    const Eigen::VectorXd col = P_.col(j);
    P_ -= col * col.transpose() / col(j);
    P_.row(j).setZero();
    P_.col(j).setZero();
    P_ = 0.5 * (P_ + P_.transpose()).eval();
  }
  return true;
}

}  // namespace hl
