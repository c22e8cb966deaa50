// The local map EKF's update against the textbook EKF written out in full (Goedemé et al. 2005
// section IV-B.1; the Cholesky form is in docs/algorithms.md section 4.2).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <utility>
#include <vector>

#include "homing/dense_update.h"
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

// Both builds of the dense update (Eigen's default kernels and, on a CPU with them, AVX2 + FMA)
// against Eigen's plain expressions, at sizes around their block sizes.
TEST(DenseUpdate, BothBuildsEqualThePlainExpressionsToRounding) {
  SplitMixRng rng(17);
  for (const auto kernel : {detail::DenseKernel::Portable, detail::DenseKernel::Best}) {
    const detail::DenseUpdate u = detail::denseUpdate(kernel);
    for (const auto& [m, n] : {std::pair<long, long>{1, 4}, {7, 18}, {61, 126}, {305, 614}}) {
      Eigen::MatrixXd A(n, n), PHt(n, m), B(m, 3);
      for (long i = 0; i < A.size(); ++i) A.data()[i] = rng.uniform(-1, 1);
      for (long i = 0; i < PHt.size(); ++i) PHt.data()[i] = rng.uniform(-1, 1);
      for (long i = 0; i < B.size(); ++i) B.data()[i] = rng.uniform(-1, 1);
      const Eigen::MatrixXd P0 = A * A.transpose() + Eigen::MatrixXd::Identity(n, n);
      const Eigen::MatrixXd S0 = PHt.transpose() * PHt + Eigen::MatrixXd::Identity(m, m);
      Eigen::VectorXd nu(m);
      for (long i = 0; i < m; ++i) nu(i) = rng.uniform(-1, 1);
      const Eigen::LLT<Eigen::MatrixXd> llt(S0);
      const Eigen::MatrixXd P1 = P0 - PHt * llt.solve(PHt.transpose());
      const Eigen::VectorXd g1 = PHt * llt.solve(nu);
      const Eigen::MatrixXd B1 = llt.solve(B);

      Eigen::MatrixXd S = S0, P = P0, W = PHt, Bs = B;
      Eigen::VectorXd g(n);
      ASSERT_TRUE(u.factor(S.data(), m)) << u.name;
      u.solve(S.data(), m, Bs.data(), 3);
      u.gain(S.data(), m, PHt.data(), n, nu.data(), g.data());
      u.downdate(S.data(), m, W.data(), n, P.data());
      const double tol = 1e-12;
      EXPECT_LT((Bs - B1).cwiseAbs().maxCoeff(), tol * (1 + B1.cwiseAbs().maxCoeff())) << u.name << " m " << m;
      EXPECT_LT((g - g1).cwiseAbs().maxCoeff(), tol * (1 + g1.cwiseAbs().maxCoeff())) << u.name << " m " << m;
      EXPECT_LT((P - P1).cwiseAbs().maxCoeff(), tol * P0.cwiseAbs().maxCoeff()) << u.name << " m " << m;
      EXPECT_EQ(P, P.transpose()) << u.name;
    }
    Eigen::MatrixXd indefinite = -Eigen::MatrixXd::Identity(3, 3);
    EXPECT_FALSE(u.factor(indefinite.data(), 3)) << u.name;
  }
#if defined(__x86_64__)
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  EXPECT_STREQ(detail::denseUpdate().name, avx2 ? "avx2" : "sse2");
#endif
}

// Dropping several features in one pass equals dropping them one by one, the scale feature
// among them or not.
TEST(LocalMapEkf, DroppingSeveralAtOnceEqualsDroppingThemOneByOne) {
  SplitMixRng rng(18);
  std::vector<MapFeature> f;
  for (int i = 0; i < 10; ++i) f.push_back({i, rng.uniform(2, 8), rng.uniform(-kPi, kPi), 0.05, 2e-4});
  LocalMapEkf ekf;
  ekf.initialize(f, 4);
  for (int step = 0; step < 3; ++step) {
    ekf.predict(0.5, 0.1);
    std::vector<std::pair<int, double>> z;
    for (int i = 0; i < 10; ++i) z.emplace_back(i, wrap(*ekf.predictBearing(i) + rng.gaussian(deg2rad(1.0))));
    ekf.update(z);
  }
  for (const std::vector<int>& lost : {std::vector<int>{7, 2, 9, 42}, std::vector<int>{1, 4, 8}}) {
    LocalMapEkf batch = ekf, single = ekf;
    int in_map = 0;
    for (int id : lost) in_map += single.drop(id) ? 1 : 0;
    EXPECT_EQ(batch.drop(lost), in_map);
    EXPECT_EQ(batch.ids(), single.ids());
    EXPECT_EQ(batch.scaleFeature(), single.scaleFeature());
    EXPECT_EQ(batch.state(), single.state());
    EXPECT_EQ(batch.covariance(), single.covariance());
  }
}

}  // namespace
}  // namespace hl
