#pragma once
// Small aggregates used by several methods (HSV mean or median, circular means).
//
//   double m = hl::median(values);            // copies; values may be unsorted
//   double a = hl::circularMean(angles);      // atan2(mean sin, mean cos)
//   double b = hl::circularMedian(angles);    // robust, also correct across +-pi
//
// Angles (bearing differences, headings) must be averaged with the circular versions: the
// arithmetic mean of {179, -179} degrees is 0, the circular mean 180.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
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

}  // namespace hl
