#pragma once
// JPEG decoding through libjpeg with our own error manager: libjpeg's "Corrupt JPEG data: ..."
// warnings (which OpenCV prints bare on stderr while it returns the damaged image) make the
// image an error naming the file. Pixels match cv::imdecode(IMREAD_UNCHANGED): grey or BGR;
// 4-component (CMYK) files are left to OpenCV after this check.
//
//   cv::Mat img = hl::decodeJpeg(bytes, "dir/img.jpg");   // DatasetError(file, 0, "data", ...)

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace hl {

cv::Mat decodeJpeg(const std::string& bytes, const std::filesystem::path& name);

}  // namespace hl
