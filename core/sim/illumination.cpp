#include "sim/illumination.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/core.hpp>

namespace hl {

std::vector<std::string> illuminationNames() { return {"none", "dim", "bright", "gamma", "side"}; }

std::optional<Illumination> illuminationByName(const std::string& name) {
  if (name == "none") return Illumination{};
  if (name == "dim") return Illumination{.gain = 0.6};
  if (name == "bright") return Illumination{.gain = 1.4};
  if (name == "gamma") return Illumination{.gamma = 1.8};
  if (name == "side") return Illumination{.side = 0.4};
  return std::nullopt;
}

void relight(View& view, const Illumination& light) {
  cv::Mat& im = view.image;
  if (im.empty()) return;
  if (im.depth() != CV_8U || (im.channels() != 1 && im.channels() != 3))
    throw std::invalid_argument("relight: expected an 8-bit grey or BGR image");
  // One factor per column (the side light depends on the bearing only), then a lookup per level.
  std::vector<double> column(static_cast<size_t>(im.cols), light.gain);
  if (light.side != 0.0 && view.spec.kind == ViewKind::Panorama)
    for (int u = 0; u < im.cols; ++u)
      if (const auto b = view.spec.bearing({static_cast<double>(u), 0.5 * (im.rows - 1)}))  // pixel centres
        column[static_cast<size_t>(u)] *= 1.0 + light.side * std::cos(*b - light.side_bearing);
  const int ch = im.channels();
  for (int r = 0; r < im.rows; ++r) {
    uchar* row = im.ptr<uchar>(r);
    for (int u = 0; u < im.cols; ++u)
      for (int c = 0; c < ch; ++c) {
        uchar& v = row[u * ch + c];
        const double x = std::pow(v / 255.0, light.gamma) * column[static_cast<size_t>(u)];
        v = cv::saturate_cast<uchar>(255.0 * x);
      }
  }
}

}  // namespace hl
