#include "playback/match_tracker.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/core.hpp>

#include "geometry/angles.h"
#include "pipeline/correspondences.h"

namespace hl {

namespace {

KltOptions kltOptionsFor(const ViewSpec& spec) {
  KltOptions o;
  o.wrap = spec.kind == ViewKind::Panorama;
  o.redetect_fraction = 0.0;  // only the matches matter; new corners have no home side
  return o;
}

// `image` rolled right by `px` columns (wrapping), to whole pixels.
cv::Mat rollColumns(const cv::Mat& image, int px) {
  const int w = image.cols;
  px = ((px % w) + w) % w;
  if (px == 0) return image;
  cv::Mat out(image.size(), image.type());
  image.colRange(w - px, w).copyTo(out.colRange(0, px));
  image.colRange(0, w - px).copyTo(out.colRange(px, w));
  return out;
}

}  // namespace

MatchTracker::MatchTracker(const ViewSpec& spec) : klt_(kltOptionsFor(spec)) {
  panorama_ = spec.kind == ViewKind::Panorama;
  if (panorama_) columns_per_rad_ = (spec.panorama.clockwise ? 1.0 : -1.0) * spec.panorama.width / (2.0 * kPi);
}

void MatchTracker::start(const View& view, const std::vector<Correspondence>& matches) {
  matches_ = matches;
  std::vector<cv::Point2f> seeds;
  ids_.clear();
  for (size_t k = 0; k < matches.size(); ++k) {
    seeds.emplace_back(static_cast<float>(matches[k].current.pixel.x), static_cast<float>(matches[k].current.pixel.y));
    ids_.push_back(static_cast<int>(k));
  }
  klt_.start(view.image, seeds, ids_);
  shift_ = 0.0;
  started_ = true;
}

MatchTracker::Frame MatchTracker::step(const View& view, double turn) {
  if (!started_) throw std::logic_error("MatchTracker::step before start");
  int roll = 0;
  if (panorama_) {
    // A CCW turn lowers every bearing by `turn`: features move by turn x columns_per_rad_.
    shift_ = std::fmod(shift_ + turn * columns_per_rad_, static_cast<double>(view.image.cols));
    roll = static_cast<int>(std::lround(shift_));
  }
  klt_.step(rollColumns(view.image, -roll));
  Frame f;
  const auto px = positionsAt(klt_, ids_);
  f.bearings.resize(matches_.size());
  const double w = view.image.cols;
  for (size_t k = 0; k < matches_.size(); ++k) {
    if (!px[k]) continue;
    double x = static_cast<double>(px[k]->x) + roll;
    if (panorama_) x = std::fmod(std::fmod(x + 0.5, w) + w, w) - 0.5;  // back into [-0.5, w - 0.5)
    Correspondence c;
    c.home = matches_[k].home;
    c.current = observe(view, cv::Point2d(x, px[k]->y), matches_[k].current.scale);
    c.index = static_cast<int>(k);
    f.bearings[k] = c.current.bearing;
    f.correspondences.push_back(std::move(c));
  }
  return f;
}

}  // namespace hl
