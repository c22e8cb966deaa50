#pragma once
// cv::Mat and tables as numpy arrays (copies: Python owns what it gets), and degrees.
#include <pybind11/numpy.h>

#include <opencv2/core.hpp>

namespace hl::py {

inline double deg(double rad) { return rad * 180.0 / 3.14159265358979323846; }

// CV_8UC1 -> (h, w) uint8; CV_8UC3 BGR -> (h, w, 3) uint8 RGB; CV_32FC1 -> (h, w) float32.
pybind11::array imageArray(const cv::Mat& m);

// n x cols doubles, row-major, from a flat vector.
pybind11::array_t<double> table(const std::vector<double>& values, size_t cols);

}  // namespace hl::py
