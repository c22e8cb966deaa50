#include "arrays.h"

#include <cstring>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace hl::py {

namespace pyb = pybind11;

pyb::array imageArray(const cv::Mat& m) {
  if (m.empty()) return pyb::array();
  cv::Mat src;  // a new buffer for the RGB copy: the caller's image stays as it was
  if (m.type() == CV_8UC3)
    cv::cvtColor(m, src, cv::COLOR_BGR2RGB);
  else
    src = m;
  std::vector<pyb::ssize_t> shape{src.rows, src.cols};
  if (src.channels() > 1) shape.push_back(src.channels());
  pyb::array out;
  if (src.depth() == CV_8U)
    out = pyb::array_t<std::uint8_t>(shape);
  else if (src.depth() == CV_32F)
    out = pyb::array_t<float>(shape);
  else if (src.depth() == CV_16U)
    out = pyb::array_t<std::uint16_t>(shape);
  else
    throw std::invalid_argument("image type " + std::to_string(src.type()) + " has no numpy form here");
  const size_t row = src.cols * src.elemSize();
  auto* dst = static_cast<char*>(out.mutable_data());
  for (int r = 0; r < src.rows; ++r) std::memcpy(dst + r * row, src.ptr(r), row);
  return out;
}

pyb::array_t<double> table(const std::vector<double>& values, size_t cols) {
  if (cols == 0 || values.size() % cols != 0)
    throw std::logic_error("table: " + std::to_string(values.size()) + " values in rows of " + std::to_string(cols));
  const auto rows = static_cast<pyb::ssize_t>(cols ? values.size() / cols : 0);
  pyb::array_t<double> out({rows, static_cast<pyb::ssize_t>(cols)});
  if (!values.empty()) std::memcpy(out.mutable_data(), values.data(), values.size() * sizeof(double));
  return out;
}

}  // namespace hl::py
