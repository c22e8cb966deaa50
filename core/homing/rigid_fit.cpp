#include "homing/rigid_fit.h"

#include <cmath>
#include <sstream>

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

}  // namespace hl
