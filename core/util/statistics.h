#pragma once
// Statistics: means and medians (plain and circular, used by the methods, e.g. HSV's mean or
// median rotation), spread, percentiles, summaries, Welch's t-test (Fang & Lyons 2018 reports
// Welch p-values) and angular errors.
//
//   double m = hl::median(values);            // copies; values may be unsorted
//   double a = hl::circularMean(angles);      // atan2(mean sin, mean cos)
//   double b = hl::circularMedian(angles);    // robust, also correct across +-pi
//
// Angles (bearing differences, headings) must be averaged with the circular versions: the
// arithmetic mean of {179, -179} degrees is 0, the circular mean 180.
//
//   std::vector<double> a = {...}, b = {...};
//   double p90 = hl::percentile(a, 90.0);               // linear interpolation (see below)
//   std::optional<hl::Summary> s = hl::summarize(a);    // n, mean, sd, median, p90, min, max
//   if (auto w = hl::welchTTest(a, b)) print(w->t, w->df, w->p);
//   double e = hl::angularError(phi, phi_true);         // |wrap(phi - phi_true)| in [0, pi]

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <optional>
#include <vector>

namespace hl {

inline double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// Median; the mean of the two middle values for an even count. 0 for an empty vector.
inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  const double hi = v[mid];
  if (v.size() % 2 == 1) return hi;
  const double lo = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lo + hi);
}

// In (-pi, pi]; 0 for an empty vector or angles that cancel (resultant below 1e-9 per angle).
inline double circularMean(const std::vector<double>& angles) {
  double s = 0, c = 0;
  for (double a : angles) {
    s += std::sin(a);
    c += std::cos(a);
  }
  if (std::hypot(s, c) < 1e-9 * static_cast<double>(angles.size()) || angles.empty()) return 0.0;
  const double m = std::atan2(s, c);
  return m <= -std::numbers::pi ? m + 2 * std::numbers::pi : m;
}

// The median of the angles unwrapped around their circular mean, wrapped to (-pi, pi]:
// the ordinary median whenever the angles lie within a half circle of the mean, which is
// the case for any cluster of bearing differences worth aggregating.
inline double circularMedian(const std::vector<double>& angles) {
  if (angles.empty()) return 0.0;
  constexpr double pi = std::numbers::pi;
  const double centre = circularMean(angles);
  std::vector<double> offsets;
  offsets.reserve(angles.size());
  for (double a : angles) offsets.push_back(std::remainder(a - centre, 2 * pi));  // in [-pi, pi]
  double m = std::remainder(centre + median(std::move(offsets)), 2 * pi);
  return m <= -pi ? m + 2 * pi : m;
}

// Sample variance (denominator n - 1); 0 for fewer than two values.
double variance(const std::vector<double>& v);
double standardDeviation(const std::vector<double>& v);

// The p-th percentile, p in [0, 100], by linear interpolation between the closest ranks
// (Hyndman and Fan type 7, NumPy's and Excel PERCENTILE.INC's default): with the values
// sorted x_0 <= ... <= x_{n-1} and h = (n - 1) p / 100, x_floor(h) + (h - floor(h)) *
// (x_floor(h)+1 - x_floor(h)). Throws std::invalid_argument for an empty vector, a p outside
// [0, 100] or a non-finite value.
double percentile(std::vector<double> v, double p);

struct Summary {
  size_t n = 0;       // values
  double mean = 0.0;  // arithmetic mean
  double sd = 0.0;    // sample standard deviation (0 for one value)
  double median = 0.0;
  double p90 = 0.0;  // 90th percentile (type 7)
  double min = 0.0;
  double max = 0.0;
};
// std::nullopt for no values; throws std::invalid_argument for a non-finite value.
std::optional<Summary> summarize(const std::vector<double>& v);

// The regularised incomplete beta function I_x(a, b) for a, b > 0 and x in [0, 1]
// (continued fraction evaluated with the modified Lentz method, with the symmetry
// I_x(a, b) = 1 - I_{1-x}(b, a) where the fraction converges slowly). Accurate to ~1e-12.
// Throws std::invalid_argument outside the domain.
double regularizedIncompleteBeta(double a, double b, double x);

// Two-sided p-value of Student's t distribution with df > 0 degrees of freedom (df need not
// be an integer): P(|T| >= |t|) = I_{df / (df + t^2)}(df / 2, 1 / 2).
double studentTwoSidedP(double t, double df);

struct WelchResult {
  double t = 0.0;   // (mean_a - mean_b) / sqrt(var_a / n_a + var_b / n_b)
  double df = 0.0;  // Welch-Satterthwaite degrees of freedom
  double p = 1.0;   // two-sided p-value
};
// Welch's unequal-variance t-test of the means of a and b. std::nullopt when either sample
// has fewer than two values or both have zero variance (t undefined).
std::optional<WelchResult> welchTTest(const std::vector<double>& a, const std::vector<double>& b);

// |wrap(a - b)| in [0, pi]: the angular error of a direction a against the true b.
double angularError(double a, double b);

}  // namespace hl
