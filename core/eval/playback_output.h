#pragma once
// A playback run on disk: the trajectory CSV (one row per homing step), a JSON summary with
// the options, and an SVG plot of the track over the environment's map.
//
//   hl::writePlaybackRun("runs/rhsv-1", run, env, options_json);   // atomic, creates the folder
//
// trajectory.csv columns: step, x_m, y_m, heading_deg, odom_x_m, odom_y_m, odom_heading_deg,
// source, status, used, matches, direction_deg, distance_m, relative_distance,
// heading_change_deg, rotate_deg, drive_m, travel_deg, collided, error_m, extract_ms, match_ms,
// track_ms, method_ms, step_ms, sonar_m (16 values joined by ';'). Absent values are empty
// fields. Angles and poses are those of the step's view (direction, travel: robot frame).
// Fixed decimals (0.1 mm, 0.001 deg), so the same run gives the same bytes, except the five
// *_ms timing columns: wall-clock times, which differ between runs.

#include <filesystem>
#include <string>

#include "playback/environment.h"
#include "playback/playback.h"

namespace hl {

std::string trajectoryCsv(const PlaybackRun& run);
// Summary: method, environment, home, start, final pose, final_error_m, steps, path_length_m,
// collisions, stop_reason, initial_ms, mean per-step times; `options` is embedded verbatim
// (a JSON object text, e.g. the command line's options), "" for none; anything else throws
// std::invalid_argument.
std::string playbackJson(const PlaybackRun& run, const std::string& options);
// The map (grey), the track (one polyline through `path`, steps as dots, collisions as red
// crosses), home (circle) and start (square). Several runs may share one plot. `route`, when
// not empty, is drawn under the runs: a dashed line through its poses, a dot at each
// (route following, eval/route_output.h).
std::string trackSvg(const std::vector<const PlaybackRun*>& runs, const Environment& env, const std::string& title,
                     const std::vector<Pose>& route = {});

// trajectory.csv, run.json and track.svg in `dir`, each written atomically.
void writePlaybackRun(const std::filesystem::path& dir, const PlaybackRun& run, const Environment& env,
                      const std::string& options);

}  // namespace hl
