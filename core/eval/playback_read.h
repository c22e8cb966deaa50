#pragma once
// Reading a playback run back from the folder writePlaybackRun (playback_output.h) wrote, so
// the GUI can replay a saved run and tools can compare runs without rerunning them.
//
//   hl::PlaybackRun run = hl::readPlaybackRun("runs/rhsv-1");   // trajectory.csv + run.json
//   std::string options = hl::readPlaybackOptionsJson("runs/rhsv-1");  // "" if none saved
//
// What comes back is what the files hold, at their printed precision (0.1 mm, 0.001 deg,
// 0.001 ms, relative distance 1e-4; the JSON's numbers exactly):
// - steps: step, pose and odometry (x, y, heading; roll, pitch and height are the start's,
//   which runPlayback keeps for the whole run; the JSON has no height, so z is 0), source,
//   the vector's status, used, direction (0 when failed), distance, relative_distance,
//   heading_change and seconds (= method_seconds), matches, sonar, travel, rotate, drive,
//   collided, error and the five timings. The vector's reason and flags are not saved.
// - method, environment, home, start, final pose, final_error, path_length, collisions,
//   stop_reason, reached_home, reach_radius_m and initial_seconds from run.json (a run.json
//   without the two reach keys, written before they existed, takes the radius of its options
//   or the default and computes reached; a reached_home that contradicts the error fails).
// - path: the step poses followed by the final pose. RHSV's short steps between views are not
//   saved, so for RHSV runs this is a coarser polyline than the run's own path (path_length
//   stays the JSON's, measured along the full path).
// Malformed input throws hl::DatasetError naming the file, the line and the column (CSV) or
// the key (JSON, e.g. "final.x_m"); a missing file is a DatasetError naming it.

#include <filesystem>
#include <string>

#include "playback/playback.h"

namespace hl {

PlaybackRun readPlaybackRun(const std::filesystem::path& dir);

// The options object embedded in run.json as compact JSON text (key order kept), "" if none.
std::string readPlaybackOptionsJson(const std::filesystem::path& dir);

}  // namespace hl
