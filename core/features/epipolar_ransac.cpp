#include "features/epipolar_ransac.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace hl {
namespace {

using Matrix9d = Eigen::Matrix<double, 9, 9>;
using Vector9d = Eigen::Matrix<double, 9, 1>;

// An epipolar normal shorter than this (E has unit norm, rays are unit) means the ray is the epipole.
constexpr double kNormEps = 1e-12;
// Second-smallest eigenvalue of A^T A relative to the largest below this: rank < 8, no unique E.
// (Eigenvalues are squared singular values, so this is a singular-value ratio of 1e-6.)
constexpr double kRankTolerance = 1e-12;

// [0, n) from one mt19937 draw by multiply-shift. std::uniform_int_distribution would do,
// but its algorithm is not specified, so its numbers differ between standard libraries;
// mt19937's own output is fixed by the standard. The bias (n / 2^32) is irrelevant here.
int uniformBelow(std::mt19937& gen, int n) {
  return static_cast<int>((static_cast<std::uint64_t>(gen()) * static_cast<std::uint64_t>(n)) >> 32);
}

// Sine of epipolarResidual: |c^T E h| / min(|E h|, |E^T c|), since c.(E h) = h.(E^T c).
double residualSine(const Eigen::Matrix3d& e, const Eigen::Vector3d& h, const Eigen::Vector3d& c) {
  const Eigen::Vector3d nc = e * h;
  const Eigen::Vector3d nh = e.transpose() * c;
  const double num = std::abs(c.dot(nc));
  const double lc = nc.norm(), lh = nh.norm();
  const double sc = lc > kNormEps ? num / lc : 0.0;
  const double sh = lh > kNormEps ? num / lh : 0.0;
  return std::min(1.0, std::max(sc, sh));
}

int countInliers(const Eigen::Matrix3d& e, const std::vector<Eigen::Vector3d>& home,
                 const std::vector<Eigen::Vector3d>& current, double max_sine, std::vector<bool>* inlier) {
  inlier->assign(home.size(), false);
  int n = 0;
  for (std::size_t i = 0; i < home.size(); ++i) {
    if (residualSine(e, home[i], current[i]) <= max_sine) {
      (*inlier)[i] = true;
      ++n;
    }
  }
  return n;
}

}  // namespace

std::string EpipolarOptions::check() const {
  if (!(threshold_deg > 0.0) || !(threshold_deg < 90.0)) return "threshold_deg: must be in (0, 90)";
  if (iterations < 1 || iterations > 1000000) return "iterations: must be in [1, 1000000]";
  return "";
}

std::string toString(EpipolarOutcome o) {
  switch (o) {
    case EpipolarOutcome::NotRun: return "not-run";
    case EpipolarOutcome::Verified: return "verified";
    case EpipolarOutcome::TooFewCandidates: return "too-few-candidates";
    case EpipolarOutcome::Degenerate: return "degenerate";
    case EpipolarOutcome::TooFewInliers: return "too-few-inliers";
  }
  return "unknown";
}

bool essentialFromRays(const std::vector<Eigen::Vector3d>& home, const std::vector<Eigen::Vector3d>& current,
                       const std::vector<int>& which, Eigen::Matrix3d* essential) {
  if (which.size() < static_cast<std::size_t>(kEpipolarMinMatches)) return false;
  // Normal equations of A e = 0 with one row c (x) h per pair (e = E row-major). Unit rays
  // are already well scaled, so Hartley's normalisation has nothing left to do.
  Matrix9d m = Matrix9d::Zero();
  for (int i : which) {
    const Eigen::Vector3d& h = home[static_cast<std::size_t>(i)];
    const Eigen::Vector3d& c = current[static_cast<std::size_t>(i)];
    Vector9d a;
    a << c.x() * h.x(), c.x() * h.y(), c.x() * h.z(), c.y() * h.x(), c.y() * h.y(), c.y() * h.z(), c.z() * h.x(),
        c.z() * h.y(), c.z() * h.z();
    m.noalias() += a * a.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Matrix9d> eig(m);
  if (eig.info() != Eigen::Success) return false;
  const Vector9d& values = eig.eigenvalues();  // ascending
  if (!(values(8) > 0.0) || !(values(1) > kRankTolerance * values(8))) return false;
  const Vector9d v = eig.eigenvectors().col(0);
  Eigen::Matrix3d e;
  e << v(0), v(1), v(2), v(3), v(4), v(5), v(6), v(7), v(8);
  // Nearest essential matrix: equal non-zero singular values, the third zero.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(e, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d projected =
      svd.matrixU() * Eigen::Vector3d(1.0, 1.0, 0.0).asDiagonal() * svd.matrixV().transpose() / std::sqrt(2.0);
  if (!projected.allFinite()) return false;
  *essential = projected;
  return true;
}

double epipolarResidual(const Eigen::Matrix3d& essential, const Eigen::Vector3d& home, const Eigen::Vector3d& current) {
  return std::asin(residualSine(essential, home, current));
}

EpipolarFit verifyEpipolar(const std::vector<Eigen::Vector3d>& home, const std::vector<Eigen::Vector3d>& current,
                           const EpipolarOptions& options) {
  if (const std::string e = options.check(); !e.empty()) throw std::invalid_argument("epipolar options: " + e);
  if (home.size() != current.size())
    throw std::invalid_argument("verifyEpipolar: " + std::to_string(home.size()) + " home rays but " +
                                std::to_string(current.size()) + " current rays");
  const int n = static_cast<int>(home.size());
  EpipolarFit fit;
  fit.inlier.assign(home.size(), true);
  fit.inliers = n;
  if (n < kEpipolarMinMatches) {
    fit.outcome = EpipolarOutcome::TooFewCandidates;
    return fit;
  }

  const double max_sine = std::sin(options.threshold_deg * 3.14159265358979323846 / 180.0);
  const double cap = max_sine * max_sine;
  std::mt19937 gen(options.seed);
  std::vector<int> order(home.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<int> sample(static_cast<std::size_t>(kEpipolarMinMatches));
  double best_cost = std::numeric_limits<double>::infinity();
  Eigen::Matrix3d best = Eigen::Matrix3d::Zero();
  bool found = false;
  for (int it = 0; it < options.iterations; ++it) {
    // Partial Fisher-Yates: 8 distinct indices.
    for (int k = 0; k < kEpipolarMinMatches; ++k) {
      const int j = k + uniformBelow(gen, n - k);
      std::swap(order[static_cast<std::size_t>(k)], order[static_cast<std::size_t>(j)]);
      sample[static_cast<std::size_t>(k)] = order[static_cast<std::size_t>(k)];
    }
    Eigen::Matrix3d e;
    if (!essentialFromRays(home, current, sample, &e)) continue;
    double cost = 0.0;  // MSAC: inliers by fit, outliers at the cap
    for (int i = 0; i < n && cost < best_cost; ++i) {
      const double s = residualSine(e, home[static_cast<std::size_t>(i)], current[static_cast<std::size_t>(i)]);
      cost += std::min(s * s, cap);
    }
    if (cost < best_cost) {
      best_cost = cost;
      best = e;
      found = true;
    }
  }
  if (!found) {
    fit.outcome = EpipolarOutcome::Degenerate;
    return fit;
  }

  std::vector<bool> inlier;
  int count = countInliers(best, home, current, max_sine, &inlier);
  if (count >= kEpipolarMinMatches) {  // least-squares refit on the inliers
    std::vector<int> members;
    for (int i = 0; i < n; ++i)
      if (inlier[static_cast<std::size_t>(i)]) members.push_back(i);
    Eigen::Matrix3d refit;
    std::vector<bool> refit_inlier;
    if (essentialFromRays(home, current, members, &refit)) {
      const int refit_count = countInliers(refit, home, current, max_sine, &refit_inlier);
      if (refit_count >= count) {
        best = refit;
        count = refit_count;
        inlier.swap(refit_inlier);
      }
    }
  }
  if (count < kEpipolarMinMatches) {
    fit.outcome = EpipolarOutcome::TooFewInliers;
    return fit;
  }
  fit.outcome = EpipolarOutcome::Verified;
  fit.inlier = std::move(inlier);
  fit.inliers = count;
  fit.essential = best;
  return fit;
}

}  // namespace hl
