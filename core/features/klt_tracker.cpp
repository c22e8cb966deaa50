#include "features/klt_tracker.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace hl {

namespace {

constexpr int kBlockSize = 3;     // Shi-Tomasi structure tensor window
constexpr int kBorder = 3;        // px kept free of corners: reflected borders fake corners
constexpr int kSubPixHalf = 3;    // cornerSubPix half window (7 x 7)
constexpr float kSubPixMove = 3;  // px; a refinement moving further left its corner: keep the detection

cv::Mat toGrey(const cv::Mat& image) {
  if (image.empty()) throw std::invalid_argument("KltTracker: image is empty");
  if (image.depth() != CV_8U) throw std::invalid_argument("KltTracker: image must be 8-bit");
  cv::Mat grey;
  switch (image.channels()) {
    case 1: grey = image; break;
    case 3: cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY); break;
    case 4: cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY); break;
    default: throw std::invalid_argument("KltTracker: image must have 1, 3 or 4 channels");
  }
  return grey;
}

// x into [-0.5, width - 0.5) (panorama columns).
float wrapColumn(double x, int width) {
  const double w = width;
  auto r = static_cast<float>(x - w * std::floor((x + 0.5) / w));
  if (r >= static_cast<float>(w - 0.5)) r -= static_cast<float>(w);
  return r;
}

}  // namespace

std::string KltOptions::check() const {
  if (max_corners < 1) return "max_corners must be >= 1";
  if (!(quality_level > 0 && quality_level <= 1)) return "quality_level must be in (0, 1]";
  if (!(min_distance >= 0 && std::isfinite(min_distance))) return "min_distance must be finite and >= 0";
  if (window < 3 || window % 2 == 0) return "window must be odd and >= 3";
  if (levels < 0 || levels > 8) return "levels must be 0..8";
  if (max_iterations < 1) return "max_iterations must be >= 1";
  if (!(epsilon > 0 && std::isfinite(epsilon))) return "epsilon must be finite and > 0";
  if (!(forward_backward_px > 0 && std::isfinite(forward_backward_px)))
    return "forward_backward_px must be finite and > 0";
  if (!(redetect_fraction >= 0 && redetect_fraction <= 1)) return "redetect_fraction must be in [0, 1]";
  return "";
}

KltTracker::KltTracker(KltOptions options) : options_(options) {
  if (const std::string err = options_.check(); !err.empty()) throw std::invalid_argument("KltOptions: " + err);
}

int KltTracker::pad() const {
  if (!options_.wrap) return 0;
  // The coarsest level's window must see wrapped content, not the pyramid's reflected border.
  return std::min(size_.width, (options_.window / 2 + 2) << options_.levels);
}

cv::Mat KltTracker::prepare(const cv::Mat& image) const {
  const cv::Mat grey = toGrey(image);
  if (!options_.wrap) return grey;
  cv::Mat padded;
  cv::copyMakeBorder(grey, padded, 0, 0, pad(), pad(), cv::BORDER_WRAP);
  return padded;
}

void KltTracker::start(const cv::Mat& image, const std::vector<cv::Point2f>& seeds, const std::vector<int>& ids) {
  if (!ids.empty() && ids.size() != seeds.size())
    throw std::invalid_argument("KltTracker::start: ids must be empty or one per seed");
  const cv::Mat grey = toGrey(image);
  const int w = grey.cols, h = grey.rows;
  std::vector<int> seed_ids = ids;
  if (seed_ids.empty()) {
    seed_ids.resize(seeds.size());
    std::iota(seed_ids.begin(), seed_ids.end(), 0);
  }
  std::vector<size_t> order(seeds.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return seed_ids[a] < seed_ids[b]; });
  std::vector<Track> tracks;
  tracks.reserve(seeds.size());
  for (size_t k = 0; k < order.size(); ++k) {
    const size_t i = order[k];
    if (seed_ids[i] < 0) throw std::invalid_argument("KltTracker::start: ids must be >= 0");
    if (k > 0 && seed_ids[i] == seed_ids[order[k - 1]])
      throw std::invalid_argument("KltTracker::start: repeated id " + std::to_string(seed_ids[i]));
    cv::Point2f p = seeds[i];
    const bool finite = std::isfinite(p.x) && std::isfinite(p.y);
    if (finite && options_.wrap) p.x = wrapColumn(p.x, w);
    if (!finite || p.x < -0.5f || p.x > static_cast<float>(w) - 0.5f || p.y < -0.5f ||
        p.y > static_cast<float>(h) - 0.5f)
      throw std::invalid_argument("KltTracker::start: seed " + std::to_string(i) + " is outside the image");
    tracks.push_back(Track{seed_ids[i], {0}, {p}, true});
  }

  tracks_ = std::move(tracks);
  size_ = grey.size();
  frame_ = 0;
  next_id_ = tracks_.empty() ? 0 : tracks_.back().id + 1;
  work_ = prepare(grey);
  pyramid_.clear();
  cv::buildOpticalFlowPyramid(work_, pyramid_, cv::Size(options_.window, options_.window), options_.levels);
  if (seeds.empty()) detect();
}

int KltTracker::step(const cv::Mat& image) {
  if (frame_ < 0) throw std::logic_error("KltTracker::step: call start() first");
  if (!image.empty() && image.size() != size_)
    throw std::invalid_argument("KltTracker::step: image size differs from the start image");
  cv::Mat work = prepare(image);
  const cv::Size win(options_.window, options_.window);
  std::vector<cv::Mat> pyramid;
  cv::buildOpticalFlowPyramid(work, pyramid, win, options_.levels);

  std::vector<size_t> alive;
  std::vector<cv::Point2f> p0;
  const auto shift = static_cast<float>(pad());
  for (size_t i = 0; i < tracks_.size(); ++i) {
    if (!tracks_[i].alive) continue;
    alive.push_back(i);
    p0.push_back(tracks_[i].points.back() + cv::Point2f(shift, 0));
  }
  ++frame_;
  if (!p0.empty()) {
    const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, options_.max_iterations,
                                    options_.epsilon);
    std::vector<cv::Point2f> p1, back;
    std::vector<uchar> forward_ok, backward_ok;
    std::vector<float> err;
    cv::calcOpticalFlowPyrLK(pyramid_, pyramid, p0, p1, forward_ok, err, win, options_.levels, criteria);
    cv::calcOpticalFlowPyrLK(pyramid, pyramid_, p1, back, backward_ok, err, win, options_.levels, criteria);
    // Inside: the image rows; the columns of the (padded) working image, mapped back below.
    const float max_x = static_cast<float>(options_.wrap ? work.cols : size_.width) - 1;
    const float max_y = static_cast<float>(size_.height) - 1;
    const auto fb2 = static_cast<float>(options_.forward_backward_px * options_.forward_backward_px);
    for (size_t k = 0; k < alive.size(); ++k) {
      Track& t = tracks_[alive[k]];
      const cv::Point2f& q = p1[k];
      const cv::Point2f d = back[k] - p0[k];
      const bool ok = forward_ok[k] && backward_ok[k] && std::isfinite(q.x) && std::isfinite(q.y) &&
                      std::isfinite(d.x) && std::isfinite(d.y) && d.dot(d) <= fb2 && q.x >= 0 && q.x <= max_x &&
                      q.y >= 0 && q.y <= max_y;
      if (!ok) {
        t.alive = false;
        continue;
      }
      t.frames.push_back(frame_);
      t.points.push_back(options_.wrap ? cv::Point2f(wrapColumn(q.x - shift, size_.width), q.y) : q);
    }
  }
  work_ = std::move(work);
  pyramid_ = std::move(pyramid);

  const int n_alive = static_cast<int>(aliveIds().size());
  if (static_cast<double>(n_alive) < options_.redetect_fraction * options_.max_corners) detect();
  return static_cast<int>(aliveIds().size());
}

void KltTracker::detect() {
  const int width = size_.width;
  const int shift = pad();
  const std::vector<int> alive = aliveIds();
  const int wanted = options_.max_corners - static_cast<int>(alive.size());
  if (wanted <= 0) return;

  // Corners only in the image proper (the centre band when padded), away from alive tracks
  // (and their wrapped copies, which sit across the seam from the band).
  cv::Mat mask(work_.size(), CV_8UC1, cv::Scalar(0));
  const int x0 = options_.wrap ? shift : kBorder;
  const int x1 = options_.wrap ? shift + width : width - kBorder;
  if (x1 <= x0 || size_.height <= 2 * kBorder) return;
  mask(cv::Rect(x0, kBorder, x1 - x0, size_.height - 2 * kBorder)).setTo(255);
  const int radius = static_cast<int>(std::ceil(options_.min_distance));
  if (radius > 0) {
    for (int id : alive) {
      const cv::Point2f p = *position(id);
      for (int copy = -1; copy <= 1; ++copy) {
        if (copy != 0 && !options_.wrap) continue;
        const cv::Point c(static_cast<int>(std::lround(p.x + static_cast<float>(shift + copy * width))),
                          static_cast<int>(std::lround(p.y)));
        cv::circle(mask, c, radius, cv::Scalar(0), cv::FILLED);
      }
    }
  }

  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(work_, corners, wanted, options_.quality_level, options_.min_distance, mask, kBlockSize);
  if (corners.empty()) return;
  std::vector<cv::Point2f> refined = corners;
  cv::cornerSubPix(work_, refined, cv::Size(kSubPixHalf, kSubPixHalf), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 0.01));
  for (size_t i = 0; i < corners.size(); ++i) {
    const cv::Point2f d = refined[i] - corners[i];
    cv::Point2f p =
        std::isfinite(d.x) && std::isfinite(d.y) && d.dot(d) <= kSubPixMove * kSubPixMove ? refined[i] : corners[i];
    if (options_.wrap) p.x = wrapColumn(p.x - static_cast<float>(shift), width);
    tracks_.push_back(Track{next_id_++, {frame_}, {p}, true});
  }
}

const Track* KltTracker::track(int id) const {
  const auto it = std::lower_bound(tracks_.begin(), tracks_.end(), id, [](const Track& t, int v) { return t.id < v; });
  return it != tracks_.end() && it->id == id ? &*it : nullptr;
}

std::vector<int> KltTracker::aliveIds() const {
  std::vector<int> ids;
  for (const Track& t : tracks_)
    if (t.alive) ids.push_back(t.id);
  return ids;
}

std::optional<cv::Point2f> KltTracker::position(int id) const {
  const Track* t = track(id);
  if (!t || !t->alive) return std::nullopt;
  return t->points.back();
}

std::optional<cv::Point2f> KltTracker::positionAt(int id, int f) const {
  const Track* t = track(id);
  if (!t || t->frames.empty() || f < t->frames.front() || f > t->frames.back()) return std::nullopt;
  return t->points[static_cast<size_t>(f - t->frames.front())];
}

std::vector<std::optional<cv::Point2f>> positionsAt(const KltTracker& t, const std::vector<int>& ids,
                                                    std::optional<int> f) {
  const int frame = f.value_or(t.frame());
  std::vector<std::optional<cv::Point2f>> out;
  out.reserve(ids.size());
  for (int id : ids) out.push_back(t.positionAt(id, frame));
  return out;
}

std::vector<std::optional<double>> bearingsAt(const KltTracker& t, const ViewSpec& spec, const std::vector<int>& ids,
                                              std::optional<int> f) {
  std::vector<std::optional<double>> out;
  out.reserve(ids.size());
  for (const auto& p : positionsAt(t, ids, f)) out.push_back(p ? spec.bearing(cv::Point2d(p->x, p->y)) : std::nullopt);
  return out;
}

}  // namespace hl
