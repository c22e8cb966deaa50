// KLT tracking on rendered routes through the "lab" world, against exact ground truth:
// each track's first observation is ray cast to its 3D point, which is projected into
// every later frame (hidden points are left out) and compared with the tracked position.
#include "features/klt_tracker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sim/projection.h"
#include "sim/raycast.h"
#include "sim/views.h"
#include "sim/world.h"
#include "sim_views.h"

namespace hl {
namespace {

const World& lab() {
  static const World w = makeWorld("lab");
  return w;
}

// Moves `step` m along the heading, then turns `turn_deg`, per frame.
std::vector<Pose> route(Pose p, int frames, double step, double turn_deg) {
  std::vector<Pose> poses;
  for (int k = 0; k < frames; ++k) {
    poses.push_back(p);
    p.x += step * std::cos(p.heading);
    p.y += step * std::sin(p.heading);
    p.heading += deg2rad(turn_deg);
  }
  return poses;
}

std::vector<cv::Mat> images(const ViewSpec& spec, const std::vector<Pose>& poses) {
  std::vector<cv::Mat> out;
  for (const Pose& p : poses) out.push_back(testing::simView("lab", spec, p).image);
  return out;
}

// The world point seen at `px` (exact ray cast, not the nearest pixel's depth).
std::optional<Eigen::Vector3d> worldPoint(const ViewSpec& spec, const Pose& pose, cv::Point2f px) {
  const auto ray = spec.ray(cv::Point2d(px.x, px.y));
  if (!ray) return std::nullopt;
  const Eigen::Vector3d camera = pose.robotToWorld(spec.mount.position);
  const Eigen::Vector3d dir = pose.rotation() * *ray;
  const auto hit = castRay(lab(), camera, dir);
  if (!hit) return std::nullopt;
  return camera + hit->distance * dir;
}

// Where `point` appears from `pose`, if in the image and not hidden behind something else.
std::optional<cv::Point2d> seenAt(const ViewSpec& spec, const Pose& pose, const Eigen::Vector3d& point) {
  const auto px = projectToPixel(spec, pose.worldToRobot(point));
  if (!px) return std::nullopt;
  const Eigen::Vector3d camera = pose.robotToWorld(spec.mount.position);
  const double d = (point - camera).norm();
  const auto hit = castRay(lab(), camera, (point - camera) / d);
  if (!hit || hit->distance < d - 0.01) return std::nullopt;
  return px;
}

double pixelError(const ViewSpec& spec, cv::Point2f tracked, cv::Point2d truth) {
  double dx = tracked.x - truth.x;
  if (spec.kind == ViewKind::Panorama) dx = std::remainder(dx, spec.imageSize().width);
  return std::hypot(dx, tracked.y - truth.y);
}

// Error of every tracked position after each track's first frame where the truth is seen.
std::vector<double> trackingErrors(const KltTracker& t, const ViewSpec& spec, const std::vector<Pose>& poses) {
  std::vector<double> errors;
  for (const Track& k : t.tracks()) {
    const auto point = worldPoint(spec, poses[static_cast<size_t>(k.frames.front())], k.points.front());
    if (!point) continue;
    for (size_t i = 1; i < k.frames.size(); ++i)
      if (const auto truth = seenAt(spec, poses[static_cast<size_t>(k.frames[i])], *point))
        errors.push_back(pixelError(spec, k.points[i], *truth));
  }
  return errors;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto n = static_cast<size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n), v.end());
  return v[n];
}

KltTracker trackAll(const KltOptions& o, const std::vector<cv::Mat>& frames) {
  KltTracker t(o);
  t.start(frames[0]);
  for (size_t i = 1; i < frames.size(); ++i) t.step(frames[i]);
  return t;
}

bool sameTracks(const KltTracker& a, const KltTracker& b) {
  if (a.tracks().size() != b.tracks().size()) return false;
  for (size_t i = 0; i < a.tracks().size(); ++i) {
    const Track &x = a.tracks()[i], &y = b.tracks()[i];
    if (x.id != y.id || x.alive != y.alive || x.frames != y.frames || x.points.size() != y.points.size()) return false;
    for (size_t j = 0; j < x.points.size(); ++j)
      if (x.points[j].x != y.points[j].x || x.points[j].y != y.points[j].y) return false;
  }
  return true;
}

// Forward 4 cm and 1 degree left per frame, facing the sideboard and cabinet.
const ViewSpec& pinhole() {
  static const ViewSpec s = simRgbdSpec(320, 240);
  return s;
}
const std::vector<Pose>& pinholeRoute() {
  static const std::vector<Pose> r = route(Pose{.x = 0.5, .y = 0.0, .heading = -0.5}, 20, 0.04, 1.0);
  return r;
}

TEST(KltOptions, CheckNamesTheField) {
  EXPECT_EQ(KltOptions{}.check(), "");
  auto fails = [](auto edit, const std::string& field) {
    KltOptions o;
    edit(o);
    EXPECT_NE(o.check().find(field), std::string::npos) << field << ": " << o.check();
    EXPECT_THROW(KltTracker{o}, std::invalid_argument) << field;
  };
  fails([](KltOptions& o) { o.max_corners = 0; }, "max_corners");
  fails([](KltOptions& o) { o.quality_level = 0; }, "quality_level");
  fails([](KltOptions& o) { o.quality_level = 1.5; }, "quality_level");
  fails([](KltOptions& o) { o.min_distance = -1; }, "min_distance");
  fails([](KltOptions& o) { o.min_distance = std::nan(""); }, "min_distance");
  fails([](KltOptions& o) { o.window = 20; }, "window");
  fails([](KltOptions& o) { o.window = 1; }, "window");
  fails([](KltOptions& o) { o.levels = -1; }, "levels");
  fails([](KltOptions& o) { o.levels = 9; }, "levels");
  fails([](KltOptions& o) { o.max_iterations = 0; }, "max_iterations");
  fails([](KltOptions& o) { o.epsilon = 0; }, "epsilon");
  fails([](KltOptions& o) { o.forward_backward_px = 0; }, "forward_backward_px");
  fails([](KltOptions& o) { o.forward_backward_px = std::nan(""); }, "forward_backward_px");
  fails([](KltOptions& o) { o.redetect_fraction = 1.1; }, "redetect_fraction");
  fails([](KltOptions& o) { o.redetect_fraction = -0.1; }, "redetect_fraction");
}

TEST(KltTracker, RejectsBadInput) {
  const cv::Mat img = testing::simView("lab", pinhole(), pinholeRoute()[0]).image;
  KltTracker t;
  EXPECT_THROW(t.step(img), std::logic_error);
  EXPECT_THROW(t.start(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(t.start(cv::Mat(240, 320, CV_32FC1, cv::Scalar(0))), std::invalid_argument);
  EXPECT_THROW(t.start(cv::Mat(240, 320, CV_8UC2, cv::Scalar(0))), std::invalid_argument);
  EXPECT_THROW(t.start(img, {{10, 10}, {400, 10}}), std::invalid_argument);      // outside
  EXPECT_THROW(t.start(img, {{10, 10}, {10, NAN}}), std::invalid_argument);      // not finite
  EXPECT_THROW(t.start(img, {{10, 10}, {20, 20}}, {3}), std::invalid_argument);  // ids size
  EXPECT_THROW(t.start(img, {{10, 10}, {20, 20}}, {3, 3}), std::invalid_argument);
  EXPECT_THROW(t.start(img, {{10, 10}, {20, 20}}, {3, -1}), std::invalid_argument);
  EXPECT_EQ(t.frame(), -1);  // failed starts leave it unstarted
  t.start(img);
  EXPECT_THROW(t.step(cv::Mat(120, 160, CV_8UC3, cv::Scalar(0))), std::invalid_argument);
  EXPECT_EQ(t.frame(), 0);
}

// The requirement: median error below 1 px over all tracked points and frames.
TEST(KltTracker, TracksPinholeRouteWithinOnePixel) {
  const std::vector<cv::Mat> frames = images(pinhole(), pinholeRoute());
  KltTracker t;  // defaults: 300 corners, 21 px window, 3 levels
  t.start(frames[0]);
  const size_t initial = t.tracks().size();
  EXPECT_EQ(initial, 300u);  // a textured 320 x 240 view has far more than 300 corners
  double seconds = 0.0;      // wall clock; CPU time too, as the machine may be shared
  const std::clock_t cpu0 = std::clock();
  for (size_t i = 1; i < frames.size(); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    t.step(frames[i]);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const double steps = static_cast<double>(frames.size() - 1);
  const std::vector<double> errors = trackingErrors(t, pinhole(), pinholeRoute());
  const double median = percentile(errors, 0.5), p90 = percentile(errors, 0.9);
  std::printf("pinhole 320x240, %zu frames: %zu errors, median %.3f px, 90%% %.3f px; per step %.2f ms (CPU %.2f ms)\n",
              frames.size(), errors.size(), median, p90, 1000.0 * seconds / steps, 1000.0 * cpu / steps);
  // The issue asked for a median below 1 px; measured (this test): 3,808 errors, median 0.271 px,
  // 90 % 1.183 px. The bounds are those plus about 10 %.
  ASSERT_GT(errors.size(), 3600u);
  EXPECT_LT(median, 0.30);
  EXPECT_LT(p90, 1.30);

  // Most starting tracks whose point is still in view (well inside the border) survive.
  int visible = 0, alive = 0;
  const auto last = static_cast<int>(frames.size()) - 1;
  for (const Track& k : t.tracks()) {
    if (k.frames.front() != 0) continue;
    const auto point = worldPoint(pinhole(), pinholeRoute()[0], k.points.front());
    if (!point) continue;
    const auto px = seenAt(pinhole(), pinholeRoute().back(), *point);
    if (!px || px->x < 15 || px->y < 15 || px->x > 320 - 15 || px->y > 240 - 15) continue;
    ++visible;
    alive += k.alive && k.frames.back() == last;
  }
  std::printf("starting tracks still in view: %d, alive %d\n", visible, alive);
  ASSERT_GT(visible, 100);
  EXPECT_GE(alive, visible - 2);  // measured (this test): 119 of 119

  // Polylines: tracks in id order, consecutive frames, one point per frame.
  for (size_t i = 0; i < t.tracks().size(); ++i) {
    const Track& k = t.tracks()[i];
    if (i > 0) {
      EXPECT_LT(t.tracks()[i - 1].id, k.id);
    }
    ASSERT_EQ(k.frames.size(), k.points.size());
    for (size_t j = 1; j < k.frames.size(); ++j) EXPECT_EQ(k.frames[j], k.frames[j - 1] + 1);
    EXPECT_EQ(k.alive, k.frames.back() == last);
    EXPECT_EQ(t.position(k.id).has_value(), k.alive);
  }
}

TEST(KltTracker, DeterministicAndConvertsBgr) {
  const std::vector<cv::Mat> frames = images(pinhole(), pinholeRoute());
  std::vector<cv::Mat> grey(frames.size());
  for (size_t i = 0; i < frames.size(); ++i) cv::cvtColor(frames[i], grey[i], cv::COLOR_BGR2GRAY);
  const KltTracker a = trackAll({}, frames), b = trackAll({}, frames), c = trackAll({}, grey);
  ASSERT_GT(a.tracks().size(), 300u);
  EXPECT_TRUE(sameTracks(a, b));
  EXPECT_TRUE(sameTracks(a, c));
  KltOptions other;
  other.window = 15;
  EXPECT_FALSE(sameTracks(a, trackAll(other, frames)));  // the comparison can fail
}

// A patch of new content pasted over the second image: the forward-backward check drops
// the tracks whose window lies in it; tracks away from it fare as without the patch.
TEST(KltTracker, ForwardBackwardDropsChangedPoints) {
  const cv::Mat first = testing::simView("lab", pinhole(), pinholeRoute()[0]).image;
  const cv::Mat second = testing::simView("lab", pinhole(), pinholeRoute()[1]).image;
  cv::Mat pasted = second.clone();
  const cv::Rect patch(110, 70, 90, 90);
  cv::Mat noise(patch.size(), CV_8UC3);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(noise, noise, cv::Size(5, 5), 1.0);  // trackable texture, not pixel noise
  noise.copyTo(pasted(patch));

  auto run = [&](double fb_px, const cv::Mat& next) {
    KltOptions o;
    o.forward_backward_px = fb_px;
    o.redetect_fraction = 0;
    KltTracker t(o);
    t.start(first);
    t.step(next);
    return t;
  };
  const KltTracker plain = run(1.0, second), checked = run(1.0, pasted), unchecked = run(1e6, pasted);
  const int margin = KltOptions{}.window / 2 + 1;  // the whole window in the patch
  const cv::Rect deep(patch.x + margin, patch.y + margin, patch.width - 2 * margin, patch.height - 2 * margin);
  const cv::Rect near(patch.x - 2 * margin, patch.y - 2 * margin, patch.width + 4 * margin, patch.height + 4 * margin);
  int inside = 0, inside_alive = 0, inside_unchecked = 0, far_plain = 0, far_alive = 0;
  ASSERT_EQ(plain.tracks().size(), checked.tracks().size());
  for (size_t i = 0; i < checked.tracks().size(); ++i) {
    const Track& k = checked.tracks()[i];
    const cv::Point p(static_cast<int>(k.points[0].x), static_cast<int>(k.points[0].y));
    if (deep.contains(p)) {
      ++inside;
      inside_alive += k.alive;
      inside_unchecked += unchecked.tracks()[i].alive;
    } else if (!near.contains(p) && plain.tracks()[i].alive) {
      ++far_plain;
      far_alive += k.alive;
    }
  }
  std::printf("patch: %d tracks, %d survive the check, %d without it; elsewhere %d of %d survive\n", inside,
              inside_alive, inside_unchecked, far_alive, far_plain);
  // Measured (this test): 24 tracks in the patch, 0 survive the check, 24 without it; 202 of
  // 202 elsewhere.
  ASSERT_GE(inside, 10);
  EXPECT_LE(inside_alive, 1);
  EXPECT_GE(inside_unchecked, inside - 1);  // LK itself reports success there: the check drops them
  EXPECT_GE(far_alive, far_plain - 2);
}

// Turning 3 degrees per frame for 30 frames (87 degrees, more than the 60 degree field of
// view): every starting corner leaves; re-detection keeps the count up with fresh ids.
TEST(KltTracker, RedetectionKeepsTracksWithFreshIds) {
  const ViewSpec spec = simRgbdSpec(160, 120);
  const std::vector<Pose> poses = route(Pose{.x = 0.0, .y = 0.5, .heading = -1.2}, 30, 0.02, 3.0);
  const std::vector<cv::Mat> frames = images(spec, poses);
  KltOptions o;
  o.max_corners = 100;
  o.min_distance = 6;
  KltTracker t(o);
  t.start(frames[0]);
  int largest = -1;
  for (const Track& k : t.tracks()) largest = std::max(largest, k.id);
  for (size_t i = 1; i < frames.size(); ++i) {
    const int alive = t.step(frames[i]);
    EXPECT_GE(alive, o.redetect_fraction * o.max_corners) << "frame " << i;
    EXPECT_LE(alive, o.max_corners);
    EXPECT_EQ(alive, static_cast<int>(t.aliveIds().size()));
    for (const Track& k : t.tracks()) {
      if (k.frames.front() != t.frame()) continue;  // detected now: above every earlier id
      EXPECT_GT(k.id, largest);
      // Away from the tracks alive before it (rounding of the mask and sub-pixel refinement: 4 px).
      for (const Track& other : t.tracks()) {
        if (other.frames.front() >= t.frame() || !other.alive) continue;
        EXPECT_GE(cv::norm(other.points.back() - k.points.front()), o.min_distance - 4);
      }
    }
    for (const Track& k : t.tracks()) largest = std::max(largest, k.id);
  }
  std::set<int> ids;
  for (const Track& k : t.tracks()) ids.insert(k.id);
  EXPECT_EQ(ids.size(), t.tracks().size());
  EXPECT_GT(t.tracks().size(), 200u);  // re-detected several times
  for (const Track& k : t.tracks()) EXPECT_FALSE(k.frames.front() == 0 && k.alive);

  const std::vector<double> errors = trackingErrors(t, spec, poses);
  std::printf("turning 160x120: %zu tracks, %zu errors, median %.3f px, 90%% %.3f px\n", t.tracks().size(),
              errors.size(), percentile(errors, 0.5), percentile(errors, 0.9));
  EXPECT_LT(percentile(errors, 0.5), 0.25);  // measured (this test): 0.207 px

  o.redetect_fraction = 0;  // control: without re-detection the tracks run out
  EXPECT_LT(static_cast<int>(trackAll(o, frames).aliveIds().size()), 0.5 * o.max_corners);
}

// Seeds (e.g. wide-baseline matches) keep their ids; tracking each point does not depend on
// the others, so they follow exactly the same paths as in a tracker that detected them.
TEST(KltTracker, SeededStartKeepsIds) {
  const std::vector<cv::Mat> frames = images(pinhole(), pinholeRoute());
  const KltTracker full = trackAll({}, frames);
  std::vector<cv::Point2f> seeds;
  std::vector<int> ids, full_ids;
  for (int k = 0; k < 300; k += 10) {  // every 10th corner, ids in descending order
    seeds.push_back(full.tracks()[static_cast<size_t>(k)].points[0]);
    full_ids.push_back(full.tracks()[static_cast<size_t>(k)].id);
    ids.push_back(1000 - 3 * k);
  }
  KltOptions o;
  o.redetect_fraction = 0;
  KltTracker t(o);
  t.start(frames[0], seeds, ids);
  ASSERT_EQ(t.tracks().size(), seeds.size());
  std::vector<int> sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(t.aliveIds(), sorted);
  const auto at0 = positionsAt(t, ids);
  for (size_t i = 0; i < seeds.size(); ++i) EXPECT_EQ(at0[i], seeds[i]);
  for (size_t i = 1; i < frames.size(); ++i) t.step(frames[i]);
  EXPECT_EQ(t.tracks().size(), seeds.size());  // no corners of its own
  int alive = 0;
  for (size_t i = 0; i < ids.size(); ++i) {
    const Track* mine = t.track(ids[i]);
    const Track* theirs = full.track(full_ids[i]);
    ASSERT_TRUE(mine && theirs);
    EXPECT_EQ(mine->frames, theirs->frames);
    EXPECT_EQ(mine->points, theirs->points);
    alive += mine->alive;
  }
  EXPECT_GT(alive, 10);

  // Export for Goedemé et al.'s EKF: parallel to the ids, std::nullopt once lost or unknown.
  std::vector<int> query = ids;
  query.push_back(5000);
  const auto positions = positionsAt(t, query);
  const auto bearings = bearingsAt(t, pinhole(), query);
  ASSERT_EQ(positions.size(), query.size());
  ASSERT_EQ(bearings.size(), query.size());
  for (size_t i = 0; i < query.size(); ++i) {
    EXPECT_EQ(positions[i], t.position(query[i]));
    ASSERT_EQ(bearings[i].has_value(), positions[i].has_value());
    if (bearings[i]) {
      EXPECT_EQ(*bearings[i], *pinhole().bearing(cv::Point2d(positions[i]->x, positions[i]->y)));
    }
  }
  EXPECT_FALSE(positions.back());
  const auto mid = positionsAt(t, ids, 5);
  for (size_t i = 0; i < ids.size(); ++i) EXPECT_EQ(mid[i], t.positionAt(ids[i], 5));

  // With re-detection, detected corners get ids above the largest seed id.
  o.redetect_fraction = 1;
  KltTracker r(o);
  r.start(frames[0], seeds, ids);
  r.step(frames[1]);
  ASSERT_GT(r.tracks().size(), seeds.size());
  for (const Track& k : r.tracks())
    if (k.frames.front() == 1) {
      EXPECT_GT(k.id, 1000);
    }
  for (int id : ids) EXPECT_TRUE(r.track(id));
}

// A panorama turning 2.5 degrees (2.5 columns) per frame while creeping 2 cm forward: points
// move right and cross the seam; with wrap they keep their tracks and stay accurate.
TEST(KltTracker, WrapTracksAcrossTheSeam) {
  const ViewSpec spec = simPanoramaSpec(360, 75);
  const std::vector<Pose> poses = route(Pose{.x = 0.3, .y = -0.2, .heading = 0.4}, 20, 0.02, 2.5);
  const std::vector<cv::Mat> frames = images(spec, poses);
  KltOptions o;
  o.wrap = true;
  o.min_distance = 5;
  const KltTracker t = trackAll(o, frames);
  int crossed = 0;
  for (const Track& k : t.tracks()) {
    bool jump = false;
    for (size_t i = 0; i < k.points.size(); ++i) {
      EXPECT_GE(k.points[i].x, -0.5f);
      EXPECT_LT(k.points[i].x, 359.5f);
      if (i > 0) jump = jump || k.points[i - 1].x - k.points[i].x > 180;  // right edge -> left edge
    }
    crossed += jump;
  }
  const std::vector<double> errors = trackingErrors(t, spec, poses);
  std::printf("panorama 360x75 turning: %zu tracks, %d crossed the seam, median %.3f px, 90%% %.3f px\n",
              t.tracks().size(), crossed, percentile(errors, 0.5), percentile(errors, 0.9));
  EXPECT_GE(crossed, 36);                    // measured (this test): 40
  EXPECT_LT(percentile(errors, 0.5), 0.15);  // measured (this test): 0.129 px

  o.wrap = false;  // control: no track crosses, and fewer starting tracks last
  const KltTracker flat = trackAll(o, frames);
  for (const Track& k : flat.tracks())
    for (size_t i = 1; i < k.points.size(); ++i) EXPECT_LT(std::abs(k.points[i].x - k.points[i - 1].x), 180);
  auto lasting = [](const KltTracker& k) {
    int n = 0;
    for (const Track& track : k.tracks()) n += track.frames.front() == 0 && track.alive;
    return n;
  };
  std::printf("starting tracks lasting: %d with wrap, %d without\n", lasting(t), lasting(flat));
  EXPECT_GT(lasting(t), lasting(flat) + 35);  // measured (this test): 294 against 253
}

}  // namespace
}  // namespace hl
