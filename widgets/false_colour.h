#pragma once
// False colour for depth maps: a fixed perceptual colour map (turbo) over a range in metres,
// with "no reading" pixels in a neutral grey that the map never produces.
//
//   hl::DepthRange r = hl::autoDepthRange(view.depth);      // robust to a few outliers
//   QRgb c = hl::depthColour(1.7, r);                        // colour of 1.7 m
//   std::vector<double> ticks = hl::niceTicks(r.near, r.far, 6);

#include <optional>
#include <vector>

#include <QColor>
#include <opencv2/core/mat.hpp>

namespace hl {

struct DepthRange {
  double near = 0.0;  // m, drawn with the first colour of the map
  double far = 1.0;   // m, drawn with the last colour
  bool valid() const { return far > near; }
};

// Colour of pixels without a depth reading (0, negative, NaN or infinite).
inline constexpr QRgb kNoReadingColour = 0xffa0a0a0;

// True for the values a depth map uses for "no reading".
bool isDepthReading(float metres);

// The 1st to 99th percentile of the readings of a CV_32FC1 map, so that a few stray pixels
// do not flatten the colours. nullopt when the map has no readings at all.
std::optional<DepthRange> autoDepthRange(const cv::Mat& metres);

// Colour for `t` in [0, 1] (clamped), and for a depth in metres within `range` (clamped).
QRgb falseColour(double t);
QRgb depthColour(double metres, const DepthRange& range);

// Round tick values (1, 2 or 5 times a power of ten apart) covering [lo, hi], at most `max_count`.
std::vector<double> niceTicks(double lo, double hi, int max_count);

}  // namespace hl
