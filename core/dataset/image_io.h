#pragma once
// Reading and writing images and depth maps safely: the header is probed and absurd sizes
// are refused before anything is decoded; decode failures and size mismatches become
// DatasetError naming the file.
//
//   cv::Mat img = hl::readImage(path);                            // 8-bit grey or BGR
//   cv::Mat d = hl::readDepth(path, spec.depth, spec.imageSize()); // float metres
//   hl::writeDepth(path, d, spec.depth);                          // 16-bit PNG

#include <filesystem>
#include <optional>

#include <opencv2/core/mat.hpp>

#include "dataset/view_spec.h"

namespace hl {

// Largest accepted image side and area, checked from the header before decoding.
inline constexpr int kMaxImageSide = 16384;
inline constexpr long long kMaxImagePixels = 64LL * 1024 * 1024;

struct ImageHeader {
  int width = 0, height = 0;
  int channels = 0;        // 1 grey, 3 colour, 4 colour + alpha (0 if unknown)
  int bit_depth = 0;       // 8 or 16 (0 if unknown)
  bool big_endian = true;  // PGM/PNG sample order
  std::string format;      // "png", "pgm", "ppm", "jpeg"
};

// Parses the header only. Throws DatasetError for unreadable, unknown or absurd headers.
ImageHeader probeImage(const std::filesystem::path& path);
// Same for bytes in memory (used by the fuzz targets and by decoding); given the whole file, it
// also refuses a JPEG cut short (no end-of-image marker), which OpenCV would decode silently.
ImageHeader probeImageBytes(const std::string& bytes, const std::filesystem::path& name_for_errors);

// 8-bit grey or BGR image. Throws DatasetError.
cv::Mat readImage(const std::filesystem::path& path);

// Depth image to float metres (0 = no reading). `expected` (if non-empty) must match.
cv::Mat readDepth(const std::filesystem::path& path, const DepthEncoding& enc, cv::Size expected = {});

// Converts float metres to the 16-bit encoding (0 stays 0; values beyond the range clamp).
cv::Mat encodeDepth(const cv::Mat& metres, const DepthEncoding& enc);
cv::Mat decodeDepth(const cv::Mat& raw16, const DepthEncoding& enc);

// Writes a PNG (8-bit image or 16-bit depth) deterministically and atomically (temporary
// file renamed into place; util/atomic_file.h). Throws std::runtime_error.
void writePng(const std::filesystem::path& path, const cv::Mat& image);
// The PNG bytes writePng writes (`what` names the file in the error).
std::string encodePng(const cv::Mat& image, const std::string& what);

}  // namespace hl
