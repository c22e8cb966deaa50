#include "playback/route_following.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "geometry/angles.h"
#include "holistic/perfect_memory.h"
#include "playback/robot.h"

namespace hl {

namespace {

bool positiveFinite(double v) { return std::isfinite(v) && v > 0; }

Eigen::Vector2d xy(const Pose& p) { return {p.x, p.y}; }

}  // namespace

std::string RouteFollowOptions::check() const {
  if (!positiveFinite(spacing)) return "route.spacing_m must be positive";
  if (!positiveFinite(step_length)) return "route.step_length_m must be positive";
  if (max_steps < 1) return "route.max_steps must be at least 1";
  if (!positiveFinite(end_radius)) return "route.end_radius_m must be positive";
  if (!positiveFinite(lost_distance)) return "route.lost_distance_m must be positive";
  return {};
}

std::vector<Pose> routePoses(const std::vector<Eigen::Vector2d>& waypoints, double spacing) {
  if (waypoints.size() < 2) throw std::invalid_argument("a route needs at least two waypoints");
  if (!positiveFinite(spacing)) throw std::invalid_argument("the route's spacing must be positive");
  std::vector<double> at{0.0};  // arc length at each waypoint
  for (size_t k = 0; k < waypoints.size(); ++k) {
    if (!waypoints[k].allFinite())
      throw std::invalid_argument("route waypoint " + std::to_string(k + 1) + " is not finite");
    if (k == 0) continue;
    const double len = (waypoints[k] - waypoints[k - 1]).norm();
    if (!(len > 1e-9))
      throw std::invalid_argument("route waypoint " + std::to_string(k + 1) + " repeats the one before");
    at.push_back(at.back() + len);
  }
  // One panorama is rendered and kept per pose: a route of more than kMaxRoutePoses is a mistake.
  if (at.back() / spacing > static_cast<double>(kMaxRoutePoses))
    throw std::invalid_argument("the route is " + std::to_string(at.back()) + " m long: more than " +
                                std::to_string(kMaxRoutePoses) + " snapshots at this spacing");
  auto poseAt = [&](double s) {
    size_t k = 0;
    while (k + 2 < waypoints.size() && s >= at[k + 1]) ++k;
    const Eigen::Vector2d d = waypoints[k + 1] - waypoints[k];
    const Eigen::Vector2d p = waypoints[k] + (s - at[k]) / (at[k + 1] - at[k]) * d;
    Pose out;
    out.x = p.x();
    out.y = p.y();
    out.heading = std::atan2(d.y(), d.x());
    return out;
  };
  std::vector<Pose> out{poseAt(0.0)};
  const double total = at.back();
  for (long n = 1; static_cast<double>(n) * spacing < total - 0.5 * spacing; ++n)
    out.push_back(poseAt(static_cast<double>(n) * spacing));
  out.push_back(poseAt(total));  // the end itself, at most 1.5 spacings after the pose before
  return out;
}

RouteDistance routeDistance(const std::vector<Pose>& route, const Eigen::Vector2d& p) {
  RouteDistance best{std::numeric_limits<double>::infinity(), 0.0};
  if (route.size() == 1) return {(xy(route[0]) - p).norm(), 0.0};
  double along = 0.0;
  for (size_t k = 0; k + 1 < route.size(); ++k) {
    const Eigen::Vector2d a = xy(route[k]), d = xy(route[k + 1]) - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    const double dist = (a + t * d - p).norm();
    if (dist < best.distance) best = {dist, along + t * std::sqrt(len2)};
    along += std::sqrt(len2);
  }
  return best;
}

RouteRun runRouteFollowing(const Environment& env, const std::vector<Observation>& route_views,
                           const std::vector<Pose>& route, const Pose& start, const RidfOptions& ridf,
                           const RouteFollowOptions& options, const JobContext& ctx) {
  if (std::string e = options.check(); !e.empty()) throw std::invalid_argument(e);
  if (std::string e = ridf.check(); !e.empty()) throw std::invalid_argument("ridf: " + e);
  if (route.size() < 2 || route_views.size() != route.size())
    throw std::invalid_argument("route following needs at least two route poses, each with its view");
  std::vector<HolisticImage> snapshots;
  snapshots.reserve(route_views.size());
  for (const Observation& o : route_views) snapshots.push_back(preparePanorama(o.view, ridf.prep));
  const PerfectMemory memory(std::move(snapshots), ridf.metric);

  RouteRun run;
  run.environment = env.describe();
  run.route = route;
  run.start = start;
  run.route_length = pathLength(route);
  Rng rng(1);  // the environment's sensors; route following reads only the view
  Robot robot(env, start, MotionNoise{}, rng);
  const Eigen::Vector2d end = xy(route.back());
  double sum = 0.0;
  for (int k = 0;; ++k) {
    const Pose here = robot.truth();
    if ((xy(here) - end).norm() <= options.end_radius) {
      run.stop_reason = "end-reached";
      run.reached_end = true;
      break;
    }
    if (k == options.max_steps) {
      run.stop_reason = "max-steps";
      break;
    }
    ctx.throwIfCancelled();
    ctx.report(static_cast<double>(k) / options.max_steps, "route step " + std::to_string(k + 1));
    RouteStep step;
    step.step = k;
    step.route = routeDistance(route, xy(here));
    const Observation obs = env.observe(here, rng);
    if (env.fixedHeading()) robot.setHeading(obs.view_pose.heading);  // a grid: the shown cell's heading
    step.pose = robot.truth();
    const auto t0 = std::chrono::steady_clock::now();
    const MemoryMatch m = memory.best(preparePanorama(obs.view, ridf.prep));
    step.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    step.snapshot = m.snapshot;
    step.heading_change = m.ridf.heading_change;
    step.difference = m.ridf.value;
    sum += step.route.distance;
    run.max_route_distance = std::max(run.max_route_distance, step.route.distance);
    if (step.route.distance > options.lost_distance) {
      run.steps.push_back(step);
      run.stop_reason = "lost";
      break;
    }
    const MoveResult moved = robot.move(step.heading_change, options.step_length);
    step.collided = moved.collided;
    run.steps.push_back(step);
    if (moved.collided) {
      ++run.collisions;
      run.stop_reason = "collision";
      break;
    }
    if (moved.left_area) {
      run.stop_reason = "left-area";
      break;
    }
  }
  run.final_pose = robot.truth();
  run.path = robot.path();
  run.path_length = pathLength(run.path);
  if (!run.steps.empty()) run.mean_route_distance = sum / static_cast<double>(run.steps.size());
  ctx.report(1.0, "done");
  return run;
}

}  // namespace hl
