#include "homing/goedeme_ransac.h"

#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/LU>

#include "homing/pair_sampler.h"

namespace hl {

namespace {

Eigen::Vector2d unit(double a) { return {std::cos(a), std::sin(a)}; }

// w(psi) = u(theta_p) - rho u(theta_g + psi): the goal direction this match implies.
Eigen::Vector2d goalRay(const GoedemeObservation& z, double psi) {
  return unit(z.present_bearing) - z.ratio * unit(z.goal_bearing + psi);
}

}  // namespace

std::string GoedemeRansacOptions::check() const {
  std::ostringstream e;
  if (iterations < 1) e << "iterations must be >= 1; ";
  if (!(inlier_tolerance > 0) || !std::isfinite(inlier_tolerance)) e << "inlier_tolerance must be positive; ";
  if (!(min_elevation >= 0 && min_elevation < kPi / 2)) e << "min_elevation must be in [0, 90) deg; ";
  if (!(min_parallax >= 0 && min_parallax < kPi / 2)) e << "min_parallax must be in [0, 90) deg; ";
  if (min_matches < 2) e << "min_matches must be >= 2; ";
  if (min_inliers < 2) e << "min_inliers must be >= 2; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

std::vector<GoedemeObservation> goedemeObservations(const HomingInput& in, const GoedemeRansacOptions& o,
                                                    std::vector<MatchFlags>* flags) {
  std::vector<GoedemeObservation> out;
  for (size_t i = 0; i < in.matches.size(); ++i) {
    const auto& m = in.matches[i];
    const auto bp = bearingOf(m.current), bg = bearingOf(m.home);
    const auto ep = elevationOf(m.current), eg = elevationOf(m.home);
    if (!bp || !bg) continue;
    const bool usable = ep && eg && std::abs(*ep) >= o.min_elevation && std::abs(*eg) >= o.min_elevation &&
                        std::abs(*ep) < kPi / 2 && std::abs(*eg) < kPi / 2 && (*ep > 0) == (*eg > 0);
    if (!usable) {
      if (flags) (*flags)[i].set(MatchFlag::NoDepth);
      continue;
    }
    out.push_back({i, *bp, *bg, std::tan(*ep) / std::tan(*eg)});
  }
  return out;
}

std::vector<GoalHypothesis> solveTwoPoint(const GoedemeObservation& a, const GoedemeObservation& b) {
  const double ri = a.ratio, rj = b.ratio;
  const double A =
      std::sin(b.present_bearing - a.present_bearing) + ri * rj * std::sin(b.goal_bearing - a.goal_bearing);
  const double B =
      -rj * std::sin(b.goal_bearing - a.present_bearing) - ri * std::sin(b.present_bearing - a.goal_bearing);
  const double C =
      -rj * std::cos(b.goal_bearing - a.present_bearing) + ri * std::cos(b.present_bearing - a.goal_bearing);
  const double R = std::hypot(B, C);
  std::vector<GoalHypothesis> out;
  if (!(R > 1e-12)) return out;
  const double c = -A / R;
  if (std::abs(c) > 1.0 + 1e-9) return out;
  const double phi0 = std::atan2(C, B), off = std::acos(std::clamp(c, -1.0, 1.0));
  for (double psi : {phi0 + off, phi0 - off}) {
    const Eigen::Vector2d wi = goalRay(a, psi), wj = goalRay(b, psi);
    if (wi.norm() < 1e-9 || wj.norm() < 1e-9 || wi.dot(wj) <= 0) continue;  // no motion, or negative depth
    GoalHypothesis h;
    h.goal = (wi.normalized() + wj.normalized()).normalized();
    h.heading_change = wrap(psi);
    if (!out.empty() && std::abs(wrap(out[0].heading_change - h.heading_change)) < 1e-12) continue;  // double root
    out.push_back(h);
  }
  return out;
}

std::optional<Eigen::Vector2d> triangulate(const GoedemeObservation& z, const GoalHypothesis& h, double min_parallax) {
  const double gamma = z.goal_bearing + h.heading_change;
  if (std::abs(std::sin(z.present_bearing - gamma)) < std::sin(min_parallax)) return std::nullopt;
  Eigen::Matrix2d m;
  m.col(0) = unit(z.present_bearing);
  m.col(1) = -unit(gamma);
  return Eigen::Vector2d(m.inverse() * h.goal);  // (d_present, d_goal), either may be negative
}

double goedemeResidual(const GoedemeObservation& z, const GoalHypothesis& h, double tolerance) {
  const Eigen::Vector2d w = goalRay(z, h.heading_change), g = h.goal.normalized();
  if (w.dot(g) < -tolerance) return std::numeric_limits<double>::infinity();  // negative depth
  return std::abs(w.x() * g.y() - w.y() * g.x());
}

namespace {

// Inliers of a hypothesis: count, summed squared residual, and optionally the verdicts.
int score(const GoalHypothesis& h, const std::vector<GoedemeObservation>& obs, const GoedemeRansacOptions& o,
          double* err_sum, std::vector<bool>* inlier) {
  int n = 0;
  double sum = 0;
  for (size_t k = 0; k < obs.size(); ++k) {
    const double r = goedemeResidual(obs[k], h, o.inlier_tolerance);
    const bool in = r < o.inlier_tolerance;
    if (in) sum += r * r;
    if (inlier) (*inlier)[k] = in;
    n += in ? 1 : 0;
  }
  if (err_sum) *err_sum = sum;
  return n;
}

}  // namespace

int rotationOnlyInliers(const std::vector<GoedemeObservation>& obs, const GoedemeFit& fit,
                        const GoedemeRansacOptions& o) {
  // With no translation g = d_k w_k(psi) = 0 for every match: the rotation is the circular
  // mean of the bearing changes over the fit's inliers, and a match agrees when |w_k| is small.
  double s = 0, c = 0;
  for (size_t k = 0; k < obs.size(); ++k)
    if (fit.inlier[k]) {
      s += std::sin(obs[k].present_bearing - obs[k].goal_bearing);
      c += std::cos(obs[k].present_bearing - obs[k].goal_bearing);
    }
  const double psi = std::atan2(s, c);
  int n = 0;
  for (const auto& z : obs) n += goalRay(z, psi).norm() < o.inlier_tolerance ? 1 : 0;
  return n;
}

std::optional<GoedemeFit> goedemeRansac(const std::vector<GoedemeObservation>& obs, const GoedemeRansacOptions& o) {
  std::optional<GoalHypothesis> best;
  int best_n = 0;
  double best_err = 0;
  for (auto [i, j] : samplePairs(static_cast<int>(obs.size()), o.iterations, o.seed)) {
    for (const auto& h : solveTwoPoint(obs[static_cast<size_t>(i)], obs[static_cast<size_t>(j)])) {
      double err = 0;
      const int n = score(h, obs, o, &err, nullptr);
      if (n > best_n || (n == best_n && best && err < best_err)) {
        best = h;
        best_n = n;
        best_err = err;
      }
    }
  }
  if (!best) return std::nullopt;
  GoedemeFit fit;
  fit.hypothesis = *best;
  fit.inlier.assign(obs.size(), false);
  fit.inliers = score(*best, obs, o, nullptr, &fit.inlier);
  return fit;
}

HomingVector GoedemeRansacMethod::run(const HomingInput& in) const {
  std::vector<MatchFlags> flags(in.matches.size());
  const auto obs = goedemeObservations(in, o_, &flags);
  auto fail = [&](HomingStatus s, std::string why) {
    HomingVector v = failure(s, std::move(why), in.matches.size());
    v.flags = flags;
    return v;
  };
  if (static_cast<int>(obs.size()) < o_.min_matches)
    return fail(HomingStatus::TooFewMatches, std::to_string(obs.size()) + " matches with bearing and elevation, need " +
                                                 std::to_string(o_.min_matches));
  const auto fit = goedemeRansac(obs, o_);
  if (!fit) return fail(HomingStatus::Degenerate, "no two-point hypothesis (no motion, or degenerate geometry)");
  if (fit->inliers < o_.min_inliers)
    return fail(HomingStatus::Degenerate, "best hypothesis has " + std::to_string(fit->inliers) + " inliers");
  if (rotationOnlyInliers(obs, *fit, o_) >= fit->inliers)
    return fail(HomingStatus::Degenerate, "a rotation without translation explains the matches (at home?)");
  for (size_t k = 0; k < obs.size(); ++k) {
    flags[obs[k].match].set(fit->inlier[k] ? MatchFlag::Used : MatchFlag::Outlier);
  }
  HomingVector v;
  v.direction = std::atan2(fit->hypothesis.goal.y(), fit->hypothesis.goal.x());
  v.heading_change = fit->hypothesis.heading_change;
  v.flags = std::move(flags);
  return v;
}

}  // namespace hl
