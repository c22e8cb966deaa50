#include "util/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "geometry/angles.h"

namespace hl {

namespace {

void requireFinite(const std::vector<double>& v, const char* what) {
  for (double x : v)
    if (!std::isfinite(x)) throw std::invalid_argument(std::string(what) + ": values must be finite");
}

// The continued fraction of I_x(a, b) (without its prefactor), modified Lentz method.
double betaContinuedFraction(double a, double b, double x) {
  constexpr int kMaxIterations = 100000;
  constexpr double kEpsilon = 1e-15;
  constexpr double kTiny = 1e-300;  // keeps the Lentz divisions away from zero
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= kMaxIterations; ++m) {
    const double md = m, m2 = 2.0 * md;
    // Even step: d_{2m} = m (b - m) x / ((a + 2m - 1)(a + 2m)).
    double aa = md * (b - md) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    // Odd step: d_{2m+1} = -(a + m)(a + b + m) x / ((a + 2m)(a + 2m + 1)).
    aa = -(a + md) * (qab + md) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1.0) < kEpsilon) return h;
  }
  throw std::runtime_error("regularizedIncompleteBeta: continued fraction did not converge for a=" + std::to_string(a) +
                           ", b=" + std::to_string(b) + ", x=" + std::to_string(x));
}

}  // namespace

double variance(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return s / static_cast<double>(v.size() - 1);
}

double standardDeviation(const std::vector<double>& v) { return std::sqrt(variance(v)); }

double percentile(std::vector<double> v, double p) {
  if (v.empty()) throw std::invalid_argument("percentile: no values");
  if (!(p >= 0.0 && p <= 100.0)) throw std::invalid_argument("percentile: p must be in [0, 100]");
  requireFinite(v, "percentile");
  std::sort(v.begin(), v.end());
  const double h = static_cast<double>(v.size() - 1) * p / 100.0;
  const auto lo = static_cast<size_t>(std::floor(h));
  if (lo + 1 >= v.size()) return v.back();
  return v[lo] + (h - static_cast<double>(lo)) * (v[lo + 1] - v[lo]);
}

std::optional<Summary> summarize(const std::vector<double>& v) {
  if (v.empty()) return std::nullopt;
  requireFinite(v, "summarize");
  Summary s;
  s.n = v.size();
  s.mean = mean(v);
  s.sd = standardDeviation(v);
  s.median = median(v);
  s.p90 = percentile(v, 90.0);
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  s.min = *lo;
  s.max = *hi;
  return s;
}

double regularizedIncompleteBeta(double a, double b, double x) {
  if (!(a > 0.0) || !(b > 0.0) || !std::isfinite(a) || !std::isfinite(b))
    throw std::invalid_argument("regularizedIncompleteBeta: a and b must be positive and finite");
  if (!(x >= 0.0 && x <= 1.0)) throw std::invalid_argument("regularizedIncompleteBeta: x must be in [0, 1]");
  if (x == 0.0) return 0.0;
  if (x == 1.0) return 1.0;
  // Prefactor x^a (1 - x)^b / B(a, b), in logarithms to survive large a and b.
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  // The fraction converges fast below the mean (a + 1) / (a + b + 2); above it use the symmetry.
  if (x < (a + 1.0) / (a + b + 2.0)) return std::clamp(front * betaContinuedFraction(a, b, x) / a, 0.0, 1.0);
  return std::clamp(1.0 - front * betaContinuedFraction(b, a, 1.0 - x) / b, 0.0, 1.0);
}

double studentTwoSidedP(double t, double df) {
  if (!(df > 0.0) || std::isnan(t)) throw std::invalid_argument("studentTwoSidedP: df must be positive, t a number");
  if (std::isinf(t)) return 0.0;
  if (std::isinf(df)) return std::erfc(std::abs(t) / std::sqrt(2.0));  // the normal limit
  return regularizedIncompleteBeta(0.5 * df, 0.5, df / (df + t * t));
}

std::optional<WelchResult> welchTTest(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() < 2 || b.size() < 2) return std::nullopt;
  requireFinite(a, "welchTTest");
  requireFinite(b, "welchTTest");
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  const double sa = variance(a) / na, sb = variance(b) / nb;  // squared standard errors
  if (!(sa + sb > 0.0)) return std::nullopt;
  WelchResult r;
  r.t = (mean(a) - mean(b)) / std::sqrt(sa + sb);
  r.df = (sa + sb) * (sa + sb) / (sa * sa / (na - 1.0) + sb * sb / (nb - 1.0));
  r.p = studentTwoSidedP(r.t, r.df);
  return r;
}

double angularError(double a, double b) { return std::abs(wrap(a - b)); }

}  // namespace hl
