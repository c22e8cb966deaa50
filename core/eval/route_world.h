#pragma once
// A route-following run in a synthetic world, set up from waypoints (docs/evaluation.md,
// "Route following"): the route's poses every `spacing` metres, a panorama rendered at each
// (the memory), then the closed loop from `start` (playback/route_following.h).
//
//   hl::RouteWorldRequest r;  r.world = "field";  r.waypoints = {{-3, -2}, {2, -2}, {2, 3}};
//   hl::RouteWorldResult out = hl::runRouteInWorld(r, ctx);
//   hl::writeRouteRun("runs/route", out.run, *out.environment, "");

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "homing/holistic_methods.h"
#include "playback/environment.h"
#include "playback/route_following.h"

namespace hl {

struct RouteWorldRequest {
  std::string world = "field";  // worldNames()
  unsigned long long world_seed = 1;
  std::string view_size;  // panorama "WxH", "" = playback's pano size (360x75)
  WorldEnvironmentOptions world_options;
  std::vector<Eigen::Vector2d> waypoints;  // m
  std::optional<Pose> start;               // "" = the route's first pose
  RidfOptions ridf;                        // how the memory compares panoramas (the ridf method's options)
  RouteFollowOptions route;
};

struct RouteWorldResult {
  std::shared_ptr<const WorldEnvironment> environment;
  RouteRun run;
};

// Throws PlaybackRequestError (eval/playback_request.h) naming "waypoints" or "start" for a
// route pose or start inside an obstacle, "world" or "view_size" for bad ones;
// std::invalid_argument for invalid options; hl::Cancelled.
RouteWorldResult runRouteInWorld(const RouteWorldRequest& r, const JobContext& ctx = {});

// The request as run.json's "options" (flat keys plus every option of the route and ridf sections).
std::string routeWorldRequestJson(const RouteWorldRequest& r, const std::string& program);

}  // namespace hl
