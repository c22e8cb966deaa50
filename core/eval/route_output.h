#pragma once
// A route-following run on disk (playback/route_following.h): route.csv (one row per step),
// run.json (summary, the route's poses and the options) and track.svg (the route dashed,
// the robot's path over the map, the route's end circled).
//
//   hl::writeRouteRun("runs/route-1", run, env, options_json);   // atomic, creates the folder
//
// route.csv columns: step, x_m, y_m, heading_deg, snapshot, heading_change_deg, difference,
// route_distance_m, along_m, collided, memory_ms. Fixed decimals, so the same run gives the
// same bytes except the memory_ms timing column.

#include <filesystem>
#include <string>

#include "playback/environment.h"
#include "playback/route_following.h"

namespace hl {

std::string routeStepsCsv(const RouteRun& run);
// `options`: a JSON object text embedded verbatim, "" for none; anything else throws std::invalid_argument.
std::string routeRunJson(const RouteRun& run, const std::string& options);
// "end-reached, 0.46 m from the route's end, mean 0.05 m from the route (max 0.12 m), 43 steps":
// the CLI's summary line.
std::string routeOutcomeText(const RouteRun& run);
void writeRouteRun(const std::filesystem::path& dir, const RouteRun& run, const Environment& env,
                   const std::string& options);

}  // namespace hl
