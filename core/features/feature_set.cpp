#include "features/feature_set.h"

#include <cstring>

#include <opencv2/core.hpp>

namespace hl {
namespace {

// Exact equality of two matrices: same shape, type and bytes (two empty matrices are equal).
bool sameMat(const cv::Mat& a, const cv::Mat& b) {
  if (a.empty() || b.empty()) return a.empty() && b.empty();
  if (a.size() != b.size() || a.type() != b.type()) return false;
  const std::size_t row_bytes = static_cast<std::size_t>(a.cols) * a.elemSize();
  for (int r = 0; r < a.rows; ++r)
    if (std::memcmp(a.ptr(r), b.ptr(r), row_bytes) != 0) return false;
  return true;
}

bool sameKeyPoint(const cv::KeyPoint& a, const cv::KeyPoint& b) {
  return a.pt.x == b.pt.x && a.pt.y == b.pt.y && a.size == b.size && a.angle == b.angle && a.response == b.response &&
         a.octave == b.octave && a.class_id == b.class_id;
}

}  // namespace

bool FeatureSet::operator==(const FeatureSet& o) const {
  if (extractor != o.extractor || keypoints.size() != o.keypoints.size() || sub_image != o.sub_image) return false;
  for (std::size_t i = 0; i < keypoints.size(); ++i)
    if (!sameKeyPoint(keypoints[i], o.keypoints[i])) return false;
  return sameMat(descriptors, o.descriptors) && sameMat(colour, o.colour);
}

}  // namespace hl
