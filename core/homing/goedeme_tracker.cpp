#include "homing/goedeme_tracker.h"

#include <cmath>
#include <sstream>

namespace hl {

std::string GoedemeEkfOptions::check() const {
  std::ostringstream e;
  if (const std::string s = ransac.check(); !s.empty()) e << "ransac: " << s << "; ";
  if (const std::string s = map.check(); !s.empty()) e << "map: " << s << "; ";
  if (const std::string s = goal.check(); !s.empty()) e << "goal: " << s << "; ";
  if (!(init_distance_sigma > 0) || !std::isfinite(init_distance_sigma)) e << "init_distance_sigma must be positive; ";
  if (!(goal_distance_sigma > 0) || !std::isfinite(goal_distance_sigma)) e << "goal_distance_sigma must be positive; ";
  if (!(goal_angle_sigma > 0) || !std::isfinite(goal_angle_sigma)) e << "goal_angle_sigma must be positive; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

HomingVector GoedemeTracker::start(const HomingInput& in) {
  started_ = false;
  goal_bearings_.clear();
  flags_.assign(in.matches.size(), MatchFlags{});
  auto fail = [&](HomingStatus s, std::string why) {
    HomingVector v = failure(s, std::move(why), in.matches.size());
    v.flags = flags_;
    return v;
  };
  const auto obs = goedemeObservations(in, o_.ransac, &flags_);
  if (static_cast<int>(obs.size()) < o_.ransac.min_matches)
    return fail(HomingStatus::TooFewMatches, std::to_string(obs.size()) + " matches with bearing and elevation, need " +
                                                 std::to_string(o_.ransac.min_matches));
  const auto fit = goedemeRansac(obs, o_.ransac);
  if (!fit || fit->inliers < o_.ransac.min_inliers)
    return fail(HomingStatus::Degenerate, "no two-point hypothesis with enough inliers");
  if (rotationOnlyInliers(obs, *fit, o_.ransac) >= fit->inliers)
    return fail(HomingStatus::Degenerate, "a rotation without translation explains the matches (at home?)");
  // Triangulate the inliers into the map (polar about the start = present pose).
  std::vector<MapFeature> features;
  int scale_id = -1;
  double best_parallax = -1;
  const double vb = o_.map.bearing_sigma * o_.map.bearing_sigma;
  for (size_t k = 0; k < obs.size(); ++k) {
    if (!fit->inlier[k]) {
      flags_[obs[k].match].set(MatchFlag::Outlier);
      continue;
    }
    const auto d = triangulate(obs[k], fit->hypothesis, o_.ransac.min_parallax);
    if (!d || d->x() <= 0 || d->y() <= 0) continue;  // consistent, but too near the baseline to map
    const int id = static_cast<int>(obs[k].match);
    const double dp = d->x(), sd = o_.init_distance_sigma * dp;
    features.push_back({id, dp, obs[k].present_bearing, sd * sd, vb});
    goal_bearings_.emplace_back(id, obs[k].goal_bearing);
    flags_[obs[k].match].set(MatchFlag::Used);
    const double parallax =
        std::abs(std::sin(obs[k].present_bearing - obs[k].goal_bearing - fit->hypothesis.heading_change));
    if (parallax > best_parallax) {
      best_parallax = parallax;
      scale_id = id;
    }
  }
  map_.initialize(features, scale_id);
  const Eigen::Vector2d g = fit->hypothesis.goal;
  initial_length_ = g.norm();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov(0, 0) = std::pow(o_.goal_distance_sigma * initial_length_, 2);
  cov(1, 1) = cov(2, 2) = o_.goal_angle_sigma * o_.goal_angle_sigma;
  goal_.initialize({initial_length_, std::atan2(g.y(), g.x()), fit->hypothesis.heading_change}, cov);
  goal_.refine(map_, goal_bearings_);
  started_ = true;
  return current();
}

void GoedemeTracker::step(const TrackedFrame& frame) {
  if (!started_) return;
  map_.predict(frame.dt, frame.turn_rate);
  std::vector<std::pair<int, double>> z;
  std::vector<int> lost;
  for (int id : map_.ids()) {
    const auto i = static_cast<size_t>(id);
    if (i < frame.bearings.size() && frame.bearings[i] && std::isfinite(*frame.bearings[i]))
      z.emplace_back(id, *frame.bearings[i]);
    else
      lost.push_back(id);
  }
  map_.update(z);
  map_.drop(lost);
  for (int id : lost) flags_[static_cast<size_t>(id)].clear(MatchFlag::Used);
  goal_.refine(map_, goal_bearings_);
}

HomingVector GoedemeTracker::current() const {
  if (!started_) return failure(HomingStatus::Degenerate, "tracker not started", flags_.size());
  if (map_.ids().size() < 2) {
    HomingVector v = failure(HomingStatus::TooFewMatches, "fewer than 2 tracked features left", flags_.size());
    v.flags = flags_;
    return v;
  }
  const Eigen::Vector3d p = map_.pose();
  const Eigen::Vector2d r = goal_.position() - p.head<2>();
  HomingVector v;
  v.direction = wrap(std::atan2(r.y(), r.x()) - p.z());  // map-frame bearing less the heading: wrap it
  v.heading_change = wrap(goal_.heading() - p.z());
  v.relative_distance = r.norm() / initial_length_;
  v.flags = flags_;
  return v;
}

}  // namespace hl
