#include "pipeline/correspondences.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hl {
namespace {

const cv::KeyPoint& keypoint(const FeatureSet& f, int i, const char* which) {
  if (i < 0 || static_cast<std::size_t>(i) >= f.size())
    throw std::invalid_argument(std::string("toCorrespondences: ") + which + " index " + std::to_string(i) +
                                " is outside the " + which + " set of " + std::to_string(f.size()) + " features");
  return f.keypoints[static_cast<std::size_t>(i)];
}

FeatureObservation observeKeypoint(const View& view, const cv::KeyPoint& k) {
  // A keypoint without a positive size (e.g. column segments) has no scale.
  const double size = static_cast<double>(k.size);
  return observe(view, cv::Point2d(k.pt),
                 size > 0.0 && std::isfinite(size) ? std::optional<double>(size) : std::nullopt);
}

}  // namespace

FeatureObservation observe(const View& view, cv::Point2d pixel, std::optional<double> scale) {
  FeatureObservation o;
  o.pixel = pixel;
  o.bearing = view.bearing(pixel);
  o.elevation = view.elevation(pixel);
  o.point = view.point(pixel);
  o.scale = scale;
  return o;
}

std::vector<Correspondence> toCorrespondences(const View& home_view, const FeatureSet& home, const View& current_view,
                                              const FeatureSet& current, const MatchResult& result) {
  std::vector<Correspondence> out;
  for (std::size_t i = 0; i < result.matches.size(); ++i) {
    const Match& m = result.matches[i];
    if (!m.kept()) continue;
    Correspondence c;
    c.home = observeKeypoint(home_view, keypoint(home, m.home, "home"));
    c.current = observeKeypoint(current_view, keypoint(current, m.current, "current"));
    c.index = static_cast<int>(i);
    out.push_back(c);
  }
  return out;
}

}  // namespace hl
