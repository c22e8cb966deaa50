#include "holistic/image_difference.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <opencv2/core.hpp>

#include "geometry/angles.h"

namespace hl {

namespace {

void checkPair(const cv::Mat& a, const cv::Mat& b) {
  if (a.type() != CV_32FC1 || b.type() != CV_32FC1 || a.size() != b.size() || a.empty())
    throw std::invalid_argument("image difference needs two grey float images of one size");
}

// 1 - Pearson correlation from the sums; a flat image correlates with nothing (1).
double correlationDistance(double sab, double ma, double mb, double sa, double sb, double n) {
  if (!(sa > 0 && sb > 0)) return 1.0;
  return 1.0 - (sab / n - ma * mb) / (sa * sb);
}

}  // namespace

std::string toString(IdfMetric m) {
  switch (m) {
    case IdfMetric::Absolute: return "absolute";
    case IdfMetric::Rms: return "rms";
    case IdfMetric::Correlation: return "correlation";
  }
  return "?";
}

std::optional<IdfMetric> idfMetricFromString(const std::string& s) {
  for (IdfMetric m : {IdfMetric::Absolute, IdfMetric::Rms, IdfMetric::Correlation})
    if (toString(m) == s) return m;
  return std::nullopt;
}

double imageDifference(const cv::Mat& a, const cv::Mat& b, IdfMetric metric) {
  checkPair(a, b);
  const double n = static_cast<double>(a.total());
  switch (metric) {
    case IdfMetric::Absolute: return cv::norm(a, b, cv::NORM_L1) / n;
    case IdfMetric::Rms: return cv::norm(a, b, cv::NORM_L2) / std::sqrt(n);
    case IdfMetric::Correlation: {
      cv::Scalar ma, sa, mb, sb;
      cv::meanStdDev(a, ma, sa);
      cv::meanStdDev(b, mb, sb);
      return correlationDistance(a.dot(b), ma[0], mb[0], sa[0], sb[0], n);
    }
  }
  return 0.0;
}

std::vector<double> rotationalIdf(const HolisticImage& home, const HolisticImage& current, IdfMetric metric) {
  checkPair(home.pixels, current.pixels);
  const int w = home.columns();
  // The home twice side by side: its rotation by k is the window starting at w - k.
  cv::Mat twice;
  cv::hconcat(home.pixels, home.pixels, twice);
  std::vector<double> d(static_cast<size_t>(w));
  const double n = static_cast<double>(current.pixels.total());
  cv::Scalar mh, sh, mc, sc;
  if (metric == IdfMetric::Correlation) {  // mean and spread do not change with the rotation
    cv::meanStdDev(home.pixels, mh, sh);
    cv::meanStdDev(current.pixels, mc, sc);
  }
  for (int k = 0; k < w; ++k) {
    const cv::Mat rotated = twice.colRange(w - k, 2 * w - k);
    switch (metric) {
      case IdfMetric::Absolute: d[size_t(k)] = cv::norm(rotated, current.pixels, cv::NORM_L1) / n; break;
      case IdfMetric::Rms: d[size_t(k)] = cv::norm(rotated, current.pixels, cv::NORM_L2) / std::sqrt(n); break;
      case IdfMetric::Correlation:
        d[size_t(k)] = correlationDistance(rotated.dot(current.pixels), mh[0], mc[0], sh[0], sc[0], n);
        break;
    }
  }
  return d;
}

RidfMinimum ridfMinimum(const std::vector<double>& curve, double step) {
  RidfMinimum m;
  if (curve.empty()) return m;
  const int w = static_cast<int>(curve.size());
  const int k = static_cast<int>(std::min_element(curve.begin(), curve.end()) - curve.begin());
  const double l = curve[size_t((k + w - 1) % w)], c = curve[size_t(k)], r = curve[size_t((k + 1) % w)];
  const double den = l - 2 * c + r;
  const double offset = den > 0 ? std::clamp(0.5 * (l - r) / den, -0.5, 0.5) : 0.0;
  m.shift = k + offset;
  m.heading_change = wrap(m.shift * step);
  m.value = c;
  const double mean = std::accumulate(curve.begin(), curve.end(), 0.0) / w;
  m.depth = mean > 0 ? (mean - c) / mean : 0.0;
  int left = 0, right = 0;
  while (left + right < w - 1 && curve[size_t((k - left - 1 + 2 * w) % w)] >= curve[size_t((k - left + w) % w)]) ++left;
  while (left + right < w - 1 && curve[size_t((k + right + 1) % w)] >= curve[size_t((k + right) % w)]) ++right;
  m.catchment = (left + right) * step;
  return m;
}

RidfCurve ridfCurve(const HolisticImage& home, const HolisticImage& current, IdfMetric metric) {
  RidfCurve c;
  c.values = rotationalIdf(home, current, metric);
  c.step = home.step();
  c.minimum = ridfMinimum(c.values, c.step);
  return c;
}

}  // namespace hl
