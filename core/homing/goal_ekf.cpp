#include "homing/goal_ekf.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "homing/dense_update.h"

namespace hl {

std::string GoalEkfOptions::check() const {
  std::ostringstream e;
  if (!(bearing_sigma > 0) || !std::isfinite(bearing_sigma)) e << "bearing_sigma must be positive; ";
  if (iterations < 1) e << "iterations must be >= 1; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

void GoalEkf::initialize(const Eigen::Vector3d& prior, const Eigen::Matrix3d& prior_cov) {
  x0_ = x_ = prior;
  P0_ = P_ = prior_cov;
}

Eigen::Vector2d GoalEkf::position() const { return {x_(0) * std::cos(x_(1)), x_(0) * std::sin(x_(1))}; }

namespace {

// Bearing of map feature (d, theta) seen from the goal (D, theta_t, psi_t), with Jacobians
// for the goal state and the feature. The goal acts as a pose whose position is polar.
struct GoalBearing {
  double z;
  Eigen::RowVector3d d_goal;
  Eigen::RowVector2d d_feature;
};

GoalBearing goalBearing(const Eigen::Vector3d& g, double d, double theta) {
  const double ct = std::cos(g(1)), st = std::sin(g(1));
  const Eigen::Vector3d pose(g(0) * ct, g(0) * st, g(2));
  const BearingJacobian j = polarBearing(pose, d, theta);
  GoalBearing out;
  out.z = j.bearing;
  // Chain rule: (x, y) = D (cos theta_t, sin theta_t).
  out.d_goal << j.d_pose(0) * ct + j.d_pose(1) * st, g(0) * (-j.d_pose(0) * st + j.d_pose(1) * ct), j.d_pose(2);
  out.d_feature = j.d_feature;
  return out;
}

}  // namespace

void GoalEkf::refine(const LocalMapEkf& map, const std::vector<std::pair<int, double>>& goal_bearings) {
  std::vector<std::pair<Eigen::Index, double>> z;
  for (const auto& [id, b] : goal_bearings) {
    const Eigen::Index s = map.slot(id);
    if (s >= 0 && std::isfinite(b)) z.emplace_back(s, b);
  }
  x_ = x0_;
  P_ = P0_;
  if (z.empty()) return;
  const Eigen::Index m = static_cast<Eigen::Index>(z.size());
  const Eigen::VectorXd& fx = map.state();
  const Eigen::MatrixXd& fP = map.covariance();
  Eigen::Vector3d xi = x0_;
  Eigen::MatrixXd H(m, 3);
  Eigen::MatrixXd K, S(m, m);
  const detail::DenseUpdate dense = detail::denseUpdate();  // S is positive definite: bearing noise > 0
  Eigen::MatrixXd SiHP(m, 3);
  std::vector<Eigen::RowVector2d> Jf(static_cast<size_t>(m));  // d z_r / d (d, theta) of its feature
  for (int it = 0; it < o_.iterations; ++it) {
    Eigen::VectorXd nu(m);
    for (Eigen::Index r = 0; r < m; ++r) {
      const auto [s, b] = z[static_cast<size_t>(r)];
      const GoalBearing g = goalBearing(xi, fx(s), fx(s + 1));
      H.row(r) = g.d_goal;
      Jf[static_cast<size_t>(r)] = g.d_feature;
      // Iterated EKF: innovation relinearised at xi, measured from the prior.
      nu(r) = wrap(b - g.z) - g.d_goal.dot(x0_ - xi);
    }
    // Map uncertainty enters as measurement noise, Jf P_ff Jf^T, one 2 x 2 block per pair;
    // only the lower half is formed: the Cholesky factor reads nothing else.
    const Eigen::MatrixXd HP = H * P0_;
    S.noalias() = HP * H.transpose();
    for (Eigen::Index c = 0; c < m; ++c) {
      const Eigen::Index sc = z[static_cast<size_t>(c)].first;
      const Eigen::RowVector2d& jc = Jf[static_cast<size_t>(c)];
      const double* col0 = fP.col(sc).data();
      const double* col1 = fP.col(sc + 1).data();
      for (Eigen::Index r = c; r < m; ++r) {
        const Eigen::Index sr = z[static_cast<size_t>(r)].first;
        const Eigen::RowVector2d& jr = Jf[static_cast<size_t>(r)];
        S(r, c) +=
            jr(0) * (col0[sr] * jc(0) + col1[sr] * jc(1)) + jr(1) * (col0[sr + 1] * jc(0) + col1[sr + 1] * jc(1));
      }
    }
    S.diagonal().array() += o_.bearing_sigma * o_.bearing_sigma;
    if (!dense.factor(S.data(), m)) throw std::runtime_error("GoalEkf: innovation covariance not positive definite");
    SiHP = HP;
    dense.solve(S.data(), m, SiHP.data(), 3);
    K = SiHP.transpose();
    const Eigen::Vector3d next = x0_ + K * nu;
    const bool converged = (next - xi).norm() < 1e-12;
    xi = next;
    if (converged) break;
  }
  x_ = xi;
  x_(1) = wrap(x_(1));
  x_(2) = wrap(x_(2));
  P_ = (Eigen::Matrix3d::Identity() - K * H) * P0_;
  P_ = 0.5 * (P_ + P_.transpose()).eval();
}

}  // namespace hl
