#pragma once
// PNG decoding through libpng with our own error handlers: a corrupt file's error names the
// file (OpenCV's decoder let libpng print "libpng error: IDAT: ..." to stderr with no name)
// and libpng's warnings stay off stderr. Pixels match cv::imdecode(IMREAD_UNCHANGED): 8- or
// 16-bit, grey, grey + alpha, BGR or BGRA; palettes and grey below 8 bits expanded to 8 bits.
//
//   cv::Mat img = hl::decodePng(bytes, "dir/img.png");   // DatasetError(file, 0, "data", ...)

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace hl {

cv::Mat decodePng(const std::string& bytes, const std::filesystem::path& name);

}  // namespace hl
