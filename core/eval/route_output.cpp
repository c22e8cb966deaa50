#include "eval/route_output.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "eval/experiment_output.h"
#include "eval/playback_output.h"
#include "eval/result_json.h"
#include "geometry/angles.h"
#include "util/number_format.h"

namespace hl {

namespace {

using Json = nlohmann::ordered_json;

std::string stepDeg(double rad) { return formatFixed(rad2deg(rad), 3); }
std::string stepMetres(double m) { return formatFixed(m, 4); }

double endDistance(const RouteRun& run) {
  return run.route.empty() ? 0.0
                           : std::hypot(run.final_pose.x - run.route.back().x, run.final_pose.y - run.route.back().y);
}

// The run in the shape trackSvg draws: the route's end is the "home".
PlaybackRun asPlayback(const RouteRun& run) {
  PlaybackRun p;
  p.method = "perfect memory";
  p.environment = run.environment;
  if (!run.route.empty()) p.home = run.route.back();
  p.start = run.start;
  p.final_pose = run.final_pose;
  p.final_error = endDistance(run);
  p.path = run.path;
  for (const RouteStep& s : run.steps) {
    PlaybackStep step;
    step.step = s.step;
    step.pose = s.pose;
    step.collided = s.collided;
    p.steps.push_back(step);
  }
  return p;
}

}  // namespace

std::string routeStepsCsv(const RouteRun& run) {
  std::ostringstream o;
  o << "step,x_m,y_m,heading_deg,snapshot,heading_change_deg,difference,route_distance_m,along_m,collided,memory_ms\n";
  for (const RouteStep& s : run.steps)
    o << s.step << "," << stepMetres(s.pose.x) << "," << stepMetres(s.pose.y) << "," << stepDeg(s.pose.heading) << ","
      << s.snapshot << "," << stepDeg(s.heading_change) << "," << formatFixed(s.difference, 6) << ","
      << stepMetres(s.route.distance) << "," << stepMetres(s.route.along) << "," << (s.collided ? 1 : 0) << ","
      << formatFixed(s.seconds * 1e3, 3) << "\n";
  return o.str();
}

std::string routeOutcomeText(const RouteRun& run) {
  return run.stop_reason + ", " + formatFixed(endDistance(run), 2) + " m from the route's end, mean " +
         formatFixed(run.mean_route_distance, 2) + " m from the route (max " + formatFixed(run.max_route_distance, 2) +
         " m), " + std::to_string(run.steps.size()) + " steps";
}

std::string routeRunJson(const RouteRun& run, const std::string& options) {
  Json route = Json::array();
  for (const Pose& p : run.route) route.push_back(poseJson(p));
  Json j{{"method", "perfect-memory"},
         {"environment", run.environment},
         {"start", poseJson(run.start)},
         {"final", poseJson(run.final_pose)},
         {"stop_reason", run.stop_reason},
         {"reached_end", run.reached_end},
         {"end_distance_m", endDistance(run)},
         {"route_length_m", run.route_length},
         {"mean_route_distance_m", run.mean_route_distance},
         {"max_route_distance_m", run.max_route_distance},
         {"steps", run.steps.size()},
         {"path_length_m", run.path_length},
         {"collisions", run.collisions},
         {"outcome", routeOutcomeText(run)},
         {"route", route}};
  embedOptions(j, options, "routeRunJson");
  return j.dump(2) + "\n";
}

void writeRouteRun(const std::filesystem::path& dir, const RouteRun& run, const Environment& env,
                   const std::string& options) {
  const PlaybackRun shape = asPlayback(run);
  ExperimentOutput out;
  out.files.push_back({"route.csv", routeStepsCsv(run)});
  out.files.push_back({"run.json", routeRunJson(run, options)});
  out.files.push_back({"track.svg", trackSvg({&shape}, env, "perfect memory in " + run.environment, run.route)});
  writeExperimentOutput(dir, out);
}

}  // namespace hl
