#include "eval/route_world.h"

#include <nlohmann/json.hpp>

#include "eval/playback_request.h"
#include "eval/result_json.h"
#include "homing/preset_fields.h"
#include "playback/playback_option_table.h"
#include "sim/world.h"
#include "util/number_format.h"
#include "util/option_json.h"
#include "util/random.h"

namespace hl {

namespace {

std::string atPoint(const Pose& p) { return "(" + formatFixed(p.x, 3) + ", " + formatFixed(p.y, 3) + ")"; }

}  // namespace

RouteWorldResult runRouteInWorld(const RouteWorldRequest& r, const JobContext& ctx) {
  if (std::string e = r.route.check(); !e.empty()) throw std::invalid_argument(e);
  if (std::string e = r.world_options.check(); !e.empty()) throw std::invalid_argument(e);
  std::vector<Pose> route;
  try {
    route = routePoses(r.waypoints, r.route.spacing);
  } catch (const std::invalid_argument& e) {
    throw PlaybackRequestError("waypoints", e.what());
  }
  World world;
  try {
    world = makeWorld(r.world, r.world_seed);
  } catch (const std::invalid_argument& e) {
    throw PlaybackRequestError("world", e.what());
  }
  auto env =
      std::make_shared<WorldEnvironment>(std::move(world), playbackViewSpec("pano", r.view_size), r.world_options);
  const Pose start = r.start.value_or(route.front());
  for (const Pose& p : route)
    if (env->blocked({p.x, p.y}))
      throw PlaybackRequestError("waypoints", "the route passes through an obstacle of " + env->describe() + " at " +
                                                  atPoint(p) + " (robot radius " +
                                                  formatFixed(env->options().robot_radius, 2) + " m)");
  if (env->blocked({start.x, start.y}))
    throw PlaybackRequestError("start", atPoint(start) + " is inside an obstacle of " + env->describe());
  // The memory: one panorama per route pose, sensors from the home noise stream (playback's).
  std::vector<Observation> views;
  Rng rng(hashCombine(1, kHomeNoiseStream));
  for (const Pose& p : route) {
    ctx.throwIfCancelled();
    views.push_back(env->observe(p, rng));
  }
  RouteWorldResult out;
  out.run = runRouteFollowing(*env, views, route, start, r.ridf, r.route, ctx);
  out.environment = std::move(env);
  return out;
}

std::string routeWorldRequestJson(const RouteWorldRequest& r, const std::string& program) {
  nlohmann::ordered_json waypoints = nlohmann::ordered_json::array();
  for (const Eigen::Vector2d& w : r.waypoints) waypoints.push_back({w.x(), w.y()});
  nlohmann::ordered_json j{{"program", program},
                           {"world", r.world},
                           {"world_seed", r.world_seed},
                           {"view", "pano"},
                           {"view_size", r.view_size.empty() ? playbackViewSize("pano") : r.view_size},
                           {"waypoints", waypoints}};
  if (r.start) j["start_pose"] = poseJson(*r.start);
  nlohmann::ordered_json all = optionsJson(optionValues(routeOptionTable(), r.route));
  const nlohmann::ordered_json world = optionsJson(optionValues(worldEnvironmentOptionTable(), r.world_options));
  for (const auto& [k, v] : world.items()) all[k] = v;
  HomingOptions homing;
  homing.ridf = r.ridf;
  const nlohmann::ordered_json h = optionsJson(optionValues(presetFields(), homing));
  if (h.contains("ridf")) all["ridf"] = h["ridf"];
  j["all"] = std::move(all);
  return j.dump(2);
}

}  // namespace hl
