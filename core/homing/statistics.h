#pragma once
// Small aggregates used by several methods (HSV mean or median, circular means).
//
//   double m = hl::median(values);            // copies; values may be unsorted
//   double a = hl::circularMean(angles);      // atan2(mean sin, mean cos)

#include <algorithm>
#include <cmath>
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

inline double circularMean(const std::vector<double>& angles) {
  double s = 0, c = 0;
  for (double a : angles) {
    s += std::sin(a);
    c += std::cos(a);
  }
  return std::atan2(s, c);
}

}  // namespace hl
