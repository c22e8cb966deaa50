#include "homing/rigid_fit.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "geometry/angles.h"
#include "homing/pair_sampler.h"

namespace hl {

Eigen::Vector2d PlanarMotion::apply(const Eigen::Vector2d& p) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * p.x() - s * p.y() + t.x(), s * p.x() + c * p.y() + t.y()};
}

std::optional<PlanarMotion> fitPlanarMotion(const std::vector<Eigen::Vector2d>& h,
                                            const std::vector<Eigen::Vector2d>& c) {
  if (h.size() < 2 || h.size() != c.size()) return std::nullopt;
  Eigen::Vector2d mh = Eigen::Vector2d::Zero(), mc = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < h.size(); ++i) {
    mh += h[i];
    mc += c[i];
  }
  mh /= static_cast<double>(h.size());
  mc /= static_cast<double>(c.size());
  // 2D Kabsch: the rotation maximising sum (c_i - mc) . R (h_i - mh) has the closed form
  // theta = atan2(sum cross, sum dot); this equals Umeyama's SVD solution without scale.
  double sdot = 0, scross = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    const Eigen::Vector2d a = h[i] - mh, b = c[i] - mc;
    sdot += a.dot(b);
    scross += a.x() * b.y() - a.y() * b.x();
  }
  if (std::hypot(sdot, scross) < 1e-12) return std::nullopt;
  PlanarMotion m;
  m.theta = std::atan2(scross, sdot);
  m.t = mc - PlanarMotion{m.theta, Eigen::Vector2d::Zero()}.apply(mh);
  return m;
}

std::string RangeNoise::check() const {
  std::ostringstream e;
  if (!(sigma_m > 0) || !std::isfinite(sigma_m)) e << "sigma_m must be positive; ";
  if (!(sigma_per_m2 >= 0) || !std::isfinite(sigma_per_m2)) e << "sigma_per_m2 must be >= 0; ";
  if (!(bearing_sigma >= 0) || !std::isfinite(bearing_sigma)) e << "bearing_sigma must be >= 0; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

Eigen::Matrix2d RangeNoise::covariance(const Eigen::Vector2d& p) const {
  const double r = p.norm();
  if (!(r > 1e-9)) return Eigen::Matrix2d::Identity() * (sigma_m * sigma_m);
  const double along = sigma_m + sigma_per_m2 * r * r, across = sigma_m + bearing_sigma * r;
  const Eigen::Vector2d u = p / r;
  const Eigen::Matrix2d uu = u * u.transpose();
  return along * along * uu + across * across * (Eigen::Matrix2d::Identity() - uu);
}

namespace {

Eigen::Matrix2d rot2(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

std::vector<Eigen::Matrix2d> covariances(const std::vector<Eigen::Vector2d>& p, const RangeNoise& n) {
  std::vector<Eigen::Matrix2d> out;
  out.reserve(p.size());
  for (const auto& q : p) out.push_back(n.covariance(q));
  return out;
}

// Squared Mahalanobis length of e under S = cc + R ch R^T (2x2, positive definite: sigma_m > 0).
double mahalanobis2(const Eigen::Vector2d& e, const Eigen::Matrix2d& r, const Eigen::Matrix2d& ch,
                    const Eigen::Matrix2d& cc) {
  const Eigen::Matrix2d s = cc + r * ch * r.transpose();
  const double det = s(0, 0) * s(1, 1) - s(0, 1) * s(1, 0);
  return (s(1, 1) * e.x() * e.x() - 2.0 * s(0, 1) * e.x() * e.y() + s(0, 0) * e.y() * e.y()) / det;
}

// Gauss-Newton on (theta, tx, ty); the residual covariances follow the current rotation.
std::optional<PlanarMotion> fitWeighted(const std::vector<Eigen::Vector2d>& h, const std::vector<Eigen::Vector2d>& c,
                                        const std::vector<Eigen::Matrix2d>& ch, const std::vector<Eigen::Matrix2d>& cc,
                                        PlanarMotion m) {
  if (h.size() < 2 || h.size() != c.size()) return std::nullopt;
  for (int it = 0; it < 30; ++it) {
    const Eigen::Matrix2d r = rot2(m.theta);
    Eigen::Matrix3d hess = Eigen::Matrix3d::Zero();
    Eigen::Vector3d grad = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < h.size(); ++i) {
      const Eigen::Vector2d rh = r * h[i];
      const Eigen::Vector2d e = rh + m.t - c[i];
      Eigen::Matrix<double, 2, 3> j;
      j << -rh.y(), 1, 0,  //
          rh.x(), 0, 1;
      const Eigen::Matrix2d w = (cc[i] + r * ch[i] * r.transpose()).inverse();
      hess += j.transpose() * w * j;
      grad += j.transpose() * w * e;
    }
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(hess);
    const Eigen::Vector3d d = ldlt.vectorD();
    if (ldlt.info() != Eigen::Success || !(d.minCoeff() > 1e-12 * std::max(1.0, d.maxCoeff()))) return std::nullopt;
    const Eigen::Vector3d step = -ldlt.solve(grad);
    if (!step.allFinite()) return std::nullopt;
    m.theta += step.x();
    m.t += step.tail<2>();
    if (step.cwiseAbs().maxCoeff() < 1e-10) break;
  }
  m.theta = wrap(m.theta);
  return m;
}

}  // namespace

std::optional<PlanarMotion> fitPlanarMotionWeighted(const std::vector<Eigen::Vector2d>& h,
                                                    const std::vector<Eigen::Vector2d>& c, const RangeNoise& noise,
                                                    const PlanarMotion& start) {
  return fitWeighted(h, c, covariances(h, noise), covariances(c, noise), start);
}

std::string RigidRansacOptions::check() const {
  std::ostringstream e;
  if (iterations < 1) e << "iterations must be >= 1; ";
  if (!(threshold > 0) || !std::isfinite(threshold)) e << "threshold must be positive; ";
  if (!(threshold_per_m >= 0) || !std::isfinite(threshold_per_m)) e << "threshold_per_m must be >= 0; ";
  if (!(min_separation >= 0) || !std::isfinite(min_separation)) e << "min_separation must be >= 0; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

namespace {

// Inliers of a motion and their summed squared residual.
int countInliers(const PlanarMotion& m, const std::vector<Eigen::Vector2d>& h, const std::vector<Eigen::Vector2d>& c,
                 const std::vector<double>& range, const RigidRansacOptions& o, std::vector<bool>* inlier,
                 double* cost) {
  int n = 0;
  double sum = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    const double r = (m.apply(h[i]) - c[i]).norm();
    const double thr = o.threshold + o.threshold_per_m * (i < range.size() ? range[i] : 0.0);
    const bool in = r <= thr;
    if (inlier) (*inlier)[i] = in;
    if (in) {
      ++n;
      sum += r * r;
    }
  }
  if (cost) *cost = sum;
  return n;
}

}  // namespace

std::optional<RigidRansacResult> ransacPlanarMotion(const std::vector<Eigen::Vector2d>& h,
                                                    const std::vector<Eigen::Vector2d>& c,
                                                    const std::vector<double>& range, const RigidRansacOptions& o) {
  const int n = static_cast<int>(std::min(h.size(), c.size()));
  std::optional<PlanarMotion> best;
  int best_n = 0;
  double best_cost = 0;
  for (auto [i, j] : samplePairs(n, o.iterations, o.seed)) {
    const auto ui = static_cast<size_t>(i), uj = static_cast<size_t>(j);
    if ((h[ui] - h[uj]).norm() < o.min_separation || (c[ui] - c[uj]).norm() < o.min_separation) continue;
    const auto m = fitPlanarMotion({h[ui], h[uj]}, {c[ui], c[uj]});
    if (!m) continue;
    double cost = 0;
    const int k = countInliers(*m, h, c, range, o, nullptr, &cost);
    if (k > best_n || (k == best_n && best && cost < best_cost)) {
      best = m;
      best_n = k;
      best_cost = cost;
    }
  }
  if (!best || best_n < 2) return std::nullopt;
  RigidRansacResult r;
  r.inlier.assign(static_cast<size_t>(n), false);
  countInliers(*best, h, c, range, o, &r.inlier, nullptr);
  // Least-squares refit on the inliers, then the final inlier set from the refit.
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Eigen::Vector2d> hi, ci;
    for (size_t i = 0; i < r.inlier.size(); ++i)
      if (r.inlier[i]) {
        hi.push_back(h[i]);
        ci.push_back(c[i]);
      }
    const auto refit = fitPlanarMotion(hi, ci);
    if (!refit) break;
    std::vector<bool> in(static_cast<size_t>(n), false);
    if (countInliers(*refit, h, c, range, o, &in, nullptr) < 2) break;
    best = refit;
    r.inlier = std::move(in);
  }
  r.motion = *best;
  r.inliers = static_cast<int>(std::count(r.inlier.begin(), r.inlier.end(), true));
  return r;
}

namespace {

int countWeightedInliers(const PlanarMotion& m, const std::vector<Eigen::Vector2d>& h,
                         const std::vector<Eigen::Vector2d>& c, const std::vector<Eigen::Matrix2d>& ch,
                         const std::vector<Eigen::Matrix2d>& cc, double gate, std::vector<bool>* inlier, double* cost) {
  const Eigen::Matrix2d r = rot2(m.theta);
  int n = 0;
  double sum = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    const double d2 = mahalanobis2(m.apply(h[i]) - c[i], r, ch[i], cc[i]);
    const bool in = d2 <= gate;
    if (inlier) (*inlier)[i] = in;
    if (in) {
      ++n;
      sum += d2;
    }
  }
  if (cost) *cost = sum;
  return n;
}

}  // namespace

std::optional<RigidRansacResult> ransacPlanarMotionWeighted(const std::vector<Eigen::Vector2d>& h,
                                                            const std::vector<Eigen::Vector2d>& c,
                                                            const RangeNoise& noise, double gate,
                                                            const RigidRansacOptions& o) {
  if (h.size() != c.size()) return std::nullopt;
  const int n = static_cast<int>(h.size());
  const auto ch = covariances(h, noise), cc = covariances(c, noise);
  std::optional<PlanarMotion> best;
  int best_n = 0;
  double best_cost = 0;
  for (auto [i, j] : samplePairs(n, o.iterations, o.seed)) {
    const auto ui = static_cast<size_t>(i), uj = static_cast<size_t>(j);
    if ((h[ui] - h[uj]).norm() < o.min_separation || (c[ui] - c[uj]).norm() < o.min_separation) continue;
    const auto m = fitPlanarMotion({h[ui], h[uj]}, {c[ui], c[uj]});
    if (!m) continue;
    double cost = 0;
    const int k = countWeightedInliers(*m, h, c, ch, cc, gate, nullptr, &cost);
    if (k > best_n || (k == best_n && best && cost < best_cost)) {
      best = m;
      best_n = k;
      best_cost = cost;
    }
  }
  if (!best || best_n < 2) return std::nullopt;
  RigidRansacResult r;
  r.inlier.assign(static_cast<size_t>(n), false);
  countWeightedInliers(*best, h, c, ch, cc, gate, &r.inlier, nullptr);
  // Weighted refit on the inliers and a new inlier set from it, until the set settles.
  for (int pass = 0; pass < 10; ++pass) {
    std::vector<Eigen::Vector2d> hi, ci;
    std::vector<Eigen::Matrix2d> chi, cci;
    for (size_t i = 0; i < r.inlier.size(); ++i)
      if (r.inlier[i]) {
        hi.push_back(h[i]);
        ci.push_back(c[i]);
        chi.push_back(ch[i]);
        cci.push_back(cc[i]);
      }
    const auto refit = fitWeighted(hi, ci, chi, cci, *best);
    if (!refit) break;
    std::vector<bool> in(static_cast<size_t>(n), false);
    if (countWeightedInliers(*refit, h, c, ch, cc, gate, &in, nullptr) < 2) break;
    best = refit;
    const bool settled = in == r.inlier;
    r.inlier = std::move(in);
    if (settled) break;
  }
  r.motion = *best;
  r.inliers = static_cast<int>(std::count(r.inlier.begin(), r.inlier.end(), true));
  return r;
}

}  // namespace hl
