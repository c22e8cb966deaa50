#pragma once
// Route following by scene familiarity, closed loop (docs/algorithms.md 7.6, docs/evaluation.md):
// the route's snapshots are kept in a perfect memory (holistic/perfect_memory.h); at each
// step the robot takes a panorama, turns to the heading of the best-matching snapshot (its
// RIDF minimum) and drives `step_length` forwards. The robot knows nothing else: no
// odometry, no position, no index along the route.
//
//   std::vector<hl::Pose> route = hl::routePoses({{0, 0}, {3, 0}, {3, 2}}, 0.2);
//   std::vector<hl::Observation> views;   // env.observe(route[k], rng) for each k
//   hl::RouteRun run = hl::runRouteFollowing(env, views, route, route.front(), homing.ridf, {}, ctx);
//   print(run.reached_end, run.mean_route_distance, run.stop_reason);
//
// The evaluation, not the robot, ends the run (ground truth): "end-reached" when the robot
// comes within `end_radius` of the last route pose, "lost" when it is farther than
// `lost_distance` from the route, "collision", "left-area" (grid databases), or "max-steps".
// The distance from the route is the distance to the polyline through the route poses.
// Motion is noise-free: the memory re-aligns the heading at every step, so it is the
// views, not the odometry, that the run tests.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "homing/holistic_methods.h"  // RidfOptions: the memory compares as `ridf` does
#include "jobs/progress.h"
#include "playback/environment.h"

namespace hl {

struct RouteFollowOptions {
  double spacing = 0.2;        // m, between the route's snapshots when made from waypoints
  double step_length = 0.1;    // m, drive per step
  int max_steps = 400;         // steps (views) at most
  double end_radius = 0.5;     // m, the end is reached within this of the last route pose (playback's reach radius)
  double lost_distance = 1.0;  // m, the run ends when the robot is farther than this from the route
  std::string check() const;   // empty if valid
};

// Poses every `spacing` metres along the polyline through `waypoints` (the first and the last
// waypoint included), each facing along its segment. Throws std::invalid_argument for fewer
// than two waypoints, repeated or non-finite ones, a spacing that is not positive, or more
// than kMaxRoutePoses poses.
inline constexpr long kMaxRoutePoses = 20000;
std::vector<Pose> routePoses(const std::vector<Eigen::Vector2d>& waypoints, double spacing);

struct RouteDistance {
  double distance = 0.0;  // m, to the nearest point of the polyline
  double along = 0.0;     // m, arc length of that point from the route's start
};
RouteDistance routeDistance(const std::vector<Pose>& route, const Eigen::Vector2d& p);

struct RouteStep {
  int step = 0;
  Pose pose;                    // true pose when the view was taken
  int snapshot = -1;            // best-matching route snapshot
  double heading_change = 0.0;  // rad, the turn to that snapshot's heading
  double difference = 0.0;      // its RIDF minimum
  RouteDistance route;          // of `pose`
  bool collided = false;        // the move after this view hit something
  double seconds = 0.0;         // memory search, wall clock
};

struct RouteRun {
  std::string environment;
  std::vector<Pose> route;  // the snapshots' poses
  Pose start, final_pose;
  std::vector<RouteStep> steps;
  std::vector<Pose> path;  // every true pose, start first
  std::string stop_reason;
  bool reached_end = false;
  double route_length = 0.0;         // m, along the polyline
  double mean_route_distance = 0.0;  // m, over the steps
  double max_route_distance = 0.0;   // m
  double path_length = 0.0;          // m
  int collisions = 0;
};

// Throws std::invalid_argument for invalid options, fewer than two route poses, views that
// are not panoramas or differ from each other; hl::Cancelled between steps.
RouteRun runRouteFollowing(const Environment& env, const std::vector<Observation>& route_views,
                           const std::vector<Pose>& route, const Pose& start, const RidfOptions& ridf,
                           const RouteFollowOptions& options, const JobContext& ctx = {});

}  // namespace hl
