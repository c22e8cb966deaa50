#pragma once
// A synthetic dataset as a request: the world, the views, the layout (home poses, a grid of
// cells, a route, listed poses), sensor noise and rendering; planned into snapshots with exact
// ground truth and written in the native format. `hominglab-cli simulate` fills one of these.
//
//   hl::SimulationRequest r;  r.world = "room-grid";  r.views = {hl::simPanoramaSpec(720, 150)};
//   r.grey = true;  r.no_depth = true;
//   size_t n = hl::simulateDataset(r, "out/room", /*overwrite=*/false, ctx);   // Cancelled: nothing written
//
// Snapshot k's noise comes from Rng(hashCombine(seed, k)), so the same request gives the same
// bytes at any thread count.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "geometry/pose.h"
#include "jobs/progress.h"
#include "sim/render.h"
#include "sim/sensors.h"
#include "sim/world.h"

namespace hl {

struct SimulatedPose {
  std::string id, set;
  Pose pose;
  std::optional<GridCell> cell;
  std::optional<double> timestamp;
};

struct SimulationRequest {
  std::string world = "lab";
  std::uint64_t seed = 1;  // the world's textures and all noise
  std::string name, description;
  std::vector<ViewSpec> views;
  bool grey = false;                 // 8-bit grey images instead of colour
  bool no_depth = false;             // no depth images (views that need depth are refused)
  std::vector<SimulatedPose> homes;  // set "home" (ids given)
  // Grid: nx x ny cells at `spacing`; origin (cell 0,0) centred in the world's open area when
  // not given. use_world_grid: the world's own grid (room-grid) when no other layout is given.
  std::optional<GridLayout> grid;
  bool grid_origin_given = false;
  bool use_world_grid = false;
  double heading = 0, roll = 0, pitch = 0;  // rad: of grid cells; roll and pitch also of level route poses
  std::vector<SimulatedPose> route;         // in order, set route_name, timestamps 0, 1, ...
  std::string route_name = "route";
  std::vector<SimulatedPose> poses;  // set "current"
  SensorNoise noise;
  RenderOptions render;
};

// The snapshots to render, in order: homes, grid cells row by row, route, listed poses.
// Throws std::invalid_argument when there is nothing to render or a view needs depth that
// no_depth removes; sets the dataset's grid in *meta (when given).
std::vector<SimulatedPose> simulationPlan(const SimulationRequest& r, const World& world, Dataset* meta = nullptr);

// Renders every planned snapshot and writes the dataset (atomically: an interrupted run
// leaves nothing). Returns the number of snapshots. `progress` per snapshot.
size_t simulateDataset(const SimulationRequest& r, const std::filesystem::path& out, bool overwrite,
                       const JobContext& ctx);

}  // namespace hl
