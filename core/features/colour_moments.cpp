#include "features/colour_moments.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/core.hpp>

namespace hl {
namespace {

// Normalised centred cross moment from raw sums over n pixels; 0 if either channel is flat.
float crossMoment(double n, double sp, double sq, double spp, double sqq, double spq) {
  const double vp = spp - sp * sp / n;
  const double vq = sqq - sq * sq / n;
  const double cpq = spq - sp * sq / n;
  // Below a quarter grey level of spread per pixel the channel is flat: its sign would be noise.
  const double flat = 0.0625 * n;
  if (vp <= flat || vq <= flat) return 0.0f;
  return static_cast<float>(std::clamp(cpq / std::sqrt(vp * vq), -1.0, 1.0));
}

}  // namespace

cv::Rect colourPatch(const cv::KeyPoint& k, cv::Size image) {
  const int r = std::max(3, static_cast<int>(std::lround(0.5 * k.size)));
  const int cx = static_cast<int>(std::lround(k.pt.x));
  const int cy = static_cast<int>(std::lround(k.pt.y));
  return cv::Rect(cx - r, cy - r, 2 * r + 1, 2 * r + 1) & cv::Rect(0, 0, image.width, image.height);
}

cv::Mat colourMoments(const cv::Mat& bgr, const std::vector<cv::Rect>& patches) {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("colourMoments: image must be CV_8UC3 (BGR)");
  cv::Mat out(static_cast<int>(patches.size()), kColourMomentDims, CV_32F, cv::Scalar(0));
  const cv::Rect all(0, 0, bgr.cols, bgr.rows);
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const cv::Rect p = patches[i] & all;
    if (p.area() < 2) continue;
    double s[3] = {0, 0, 0}, ss[3] = {0, 0, 0};  // per channel B, G, R
    double bg = 0, br = 0, gr = 0;
    for (int y = p.y; y < p.y + p.height; ++y) {
      const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(y);
      for (int x = p.x; x < p.x + p.width; ++x) {
        const double b = row[x][0], g = row[x][1], r = row[x][2];
        s[0] += b, s[1] += g, s[2] += r;
        ss[0] += b * b, ss[1] += g * g, ss[2] += r * r;
        bg += b * g, br += b * r, gr += g * r;
      }
    }
    const double n = static_cast<double>(p.area());
    float* o = out.ptr<float>(static_cast<int>(i));
    o[0] = crossMoment(n, s[2], s[1], ss[2], ss[1], gr);  // RG
    o[1] = crossMoment(n, s[2], s[0], ss[2], ss[0], br);  // RB
    o[2] = crossMoment(n, s[1], s[0], ss[1], ss[0], bg);  // GB
  }
  return out;
}

cv::Mat colourMoments(const cv::Mat& bgr, const std::vector<cv::KeyPoint>& keypoints) {
  std::vector<cv::Rect> patches;
  patches.reserve(keypoints.size());
  for (const cv::KeyPoint& k : keypoints) patches.push_back(colourPatch(k, bgr.size()));
  return colourMoments(bgr, patches);
}

}  // namespace hl
