#include "widgets/false_colour.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace hl {

namespace {

// OpenCV's turbo map sampled once into a lookup table (RGB order for Qt).
const std::array<QRgb, 256>& turboTable() {
  static const std::array<QRgb, 256> table = [] {
    cv::Mat ramp(1, 256, CV_8UC1);
    for (int i = 0; i < 256; ++i) ramp.at<uchar>(0, i) = static_cast<uchar>(i);
    cv::Mat bgr;
    cv::applyColorMap(ramp, bgr, cv::COLORMAP_TURBO);
    std::array<QRgb, 256> t{};
    for (int i = 0; i < 256; ++i) {
      const auto p = bgr.at<cv::Vec3b>(0, i);
      t[static_cast<size_t>(i)] = qRgb(p[2], p[1], p[0]);
    }
    return t;
  }();
  return table;
}

}  // namespace

bool isDepthReading(float metres) { return std::isfinite(metres) && metres > 0.0f; }

std::optional<DepthRange> autoDepthRange(const cv::Mat& metres) {
  if (metres.empty() || metres.type() != CV_32FC1) return std::nullopt;
  std::vector<float> values;
  values.reserve(metres.total());
  for (int r = 0; r < metres.rows; ++r) {
    const float* row = metres.ptr<float>(r);
    for (int c = 0; c < metres.cols; ++c)
      if (isDepthReading(row[c])) values.push_back(row[c]);
  }
  if (values.empty()) return std::nullopt;
  const auto at = [&](double q) {
    const auto k = static_cast<std::ptrdiff_t>(q * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), values.begin() + k, values.end());
    return static_cast<double>(values[static_cast<size_t>(k)]);
  };
  DepthRange r{at(0.01), at(0.99)};
  if (!r.valid()) {
    // A flat map: widen so that it still has a legend and a colour.
    r.near = std::max(0.0, r.near - 0.5);
    r.far = r.near + 1.0;
  }
  return r;
}

QRgb falseColour(double t) {
  if (!std::isfinite(t)) t = 0.0;
  const double c = std::clamp(t, 0.0, 1.0);
  return turboTable()[static_cast<size_t>(std::lround(c * 255.0))];
}

QRgb depthColour(double metres, const DepthRange& range) {
  if (!range.valid()) return falseColour(0.0);
  return falseColour((metres - range.near) / (range.far - range.near));
}

std::vector<double> niceTicks(double lo, double hi, int max_count) {
  std::vector<double> ticks;
  if (!(hi > lo) || max_count < 2 || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double raw = (hi - lo) / (max_count - 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * mag;
  for (const double m : {1.0, 2.0, 5.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) {
    ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
    if (static_cast<int>(ticks.size()) >= max_count) break;  // guards against rounding surprises
  }
  return ticks;
}

}  // namespace hl
