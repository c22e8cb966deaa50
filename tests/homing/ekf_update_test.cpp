// The local map EKF's update against the textbook EKF written out in full (Goedemé et al. 2005
// section IV-B.1; the Cholesky form is in docs/algorithms.md section 4.2).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <utility>
#include <vector>

#include "homing/local_map_ekf.h"
#include "util/random.h"

namespace hl {
namespace {

// The update (one Cholesky factor, P - W^T W) against the textbook EKF written out in full:
// K = P H^T (H P H^T + R)^-1, x + K nu, and the Joseph form (I - K H) P (I - K H)^T + K R K^T.
TEST(LocalMapEkf, UpdateIsTheTextbookKalmanUpdate) {
  SplitMixRng rng(16);
  std::vector<MapFeature> f;
  for (int i = 0; i < 9; ++i) f.push_back({i, rng.uniform(2, 8), rng.uniform(-kPi, kPi), 0.05, 2e-4});
  LocalMapEkf ekf;
  ekf.initialize(f, 3);  // feature 3 fixes the scale: its distance row is zero
  ekf.predict(0.5, 0.1);
  std::vector<std::pair<int, double>> z;
  for (int i = 0; i < 9; i += (i == 4 ? 2 : 1))  // feature 5 unseen
    z.emplace_back(i, wrap(*ekf.predictBearing(i) + rng.gaussian(deg2rad(1.0))));
  const Eigen::VectorXd x = ekf.state();
  const Eigen::MatrixXd P = ekf.covariance();
  const auto n = x.size(), m = static_cast<Eigen::Index>(z.size());
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m, n);
  Eigen::VectorXd nu(m);
  for (Eigen::Index r = 0; r < m; ++r) {
    const Eigen::Index s = ekf.slot(z[static_cast<size_t>(r)].first);
    const BearingJacobian j = polarBearing(x.head<3>(), x(s), x(s + 1));
    H.block<1, 3>(r, 0) = j.d_pose;
    H.block<1, 2>(r, s) = j.d_feature;
    nu(r) = wrap(z[static_cast<size_t>(r)].second - j.bearing);
  }
  const double r2 = ekf.options().bearing_sigma * ekf.options().bearing_sigma;
  const Eigen::MatrixXd R = r2 * Eigen::MatrixXd::Identity(m, m);
  const Eigen::MatrixXd K = P * H.transpose() * (H * P * H.transpose() + R).inverse();
  const Eigen::MatrixXd IKH = Eigen::MatrixXd::Identity(n, n) - K * H;
  const Eigen::MatrixXd joseph = IKH * P * IKH.transpose() + K * R * K.transpose();
  Eigen::VectorXd expected = x + K * nu;
  expected(2) = wrap(expected(2));
  for (Eigen::Index s = LocalMapEkf::kPoseDims + 1; s < n; s += 2) expected(s) = wrap(expected(s));

  ekf.update(z);
  EXPECT_LT((ekf.state() - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((ekf.covariance() - joseph).cwiseAbs().maxCoeff(), 1e-12 * P.cwiseAbs().maxCoeff());
  EXPECT_EQ(ekf.covariance(), ekf.covariance().transpose());  // exactly symmetric
  const Eigen::Index scale = ekf.slot(3);
  EXPECT_EQ(ekf.covariance().row(scale).norm(), 0.0);  // the scale distance stays fixed
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(ekf.covariance()).eigenvalues().minCoeff(), -1e-15);
}

}  // namespace
}  // namespace hl
