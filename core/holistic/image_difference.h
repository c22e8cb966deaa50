#pragma once
// Image difference functions (Zeil, Hofmann & Chahl 2003): how different two panoramas of
// the same size are, and the rotational IDF (RIDF), the difference as the home image is
// turned column by column, whose minimum is a visual compass (docs/algorithms.md 7.2).
//
//   std::vector<double> curve = hl::rotationalIdf(home, current, hl::IdfMetric::Rms);
//   hl::RidfMinimum m = hl::ridfMinimum(curve, home.step());   // m.heading_change, rad

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "holistic/panorama.h"

namespace hl {

enum class IdfMetric {
  Absolute,     // mean |a - b|
  Rms,          // sqrt(mean (a - b)^2), Zeil et al.'s IDF
  Correlation,  // 1 - Pearson correlation of the pixels (insensitive to gain and offset)
};
std::string toString(IdfMetric m);  // "absolute", "rms", "correlation"
std::optional<IdfMetric> idfMetricFromString(const std::string& s);

// Both CV_32FC1 of one size; throws std::invalid_argument otherwise.
double imageDifference(const cv::Mat& a, const cv::Mat& b, IdfMetric metric);

// d[k] = imageDifference(current, home rotated by k columns), k = 0 .. columns - 1. A current
// view taken at home after a turn by -k columns matches the home rotated by k columns, so the
// minimum's k times step() is the heading change wrap(theta_home - theta_current).
std::vector<double> rotationalIdf(const HolisticImage& home, const HolisticImage& current, IdfMetric metric);

struct RidfMinimum {
  double shift = 0.0;           // columns, parabola-refined
  double heading_change = 0.0;  // rad, wrapped
  double value = 0.0;           // the curve's smallest sample
  double depth = 0.0;           // mean of the curve minus its minimum, over the mean (0 = flat)
  // Rotational catchment area (rad): the width of the valley around the minimum, over which the
  // curve rises without a dip on both sides (BoB robotics' navbench measure).
  double catchment = 0.0;
};
RidfMinimum ridfMinimum(const std::vector<double>& curve, double step);

// The RIDF with its sampling and minimum, as the GUI's image-difference panel draws it.
struct RidfCurve {
  std::vector<double> values;  // rotationalIdf: the difference at turn k * step, k = 0 .. n - 1
  double step = 0.0;           // rad per sample
  RidfMinimum minimum;
};
RidfCurve ridfCurve(const HolisticImage& home, const HolisticImage& current, IdfMetric metric);

}  // namespace hl
