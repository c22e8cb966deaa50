#pragma once
// The options of a simulated dataset as one flat struct with an option table (section
// "simulate"): `hominglab-cli simulate` takes its flags from the table, docs/options.md lists
// them, and simulationRequest() turns them into the request simulateDataset() renders. The
// layout lists (home, route and listed poses) are the request's, not options.
//
//   hl::SimulationOptions o;
//   hl::setOptionText(hl::simulationOptionTable(), o, "simulate.views", "pano");
//   hl::SimulationRequest r = hl::simulationRequest(o);   // then r.homes, r.route, r.poses

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/simulate_dataset.h"
#include "util/option_table.h"

namespace hl {

struct SimulationOptions {
  std::string world = "lab";                        // one of worldNames()
  std::uint64_t seed = 1;                           // the world's textures and all noise
  std::string name;                                 // dataset name ("" = the output folder's)
  std::vector<std::string> views{"strip"};          // among strip, pano, rgbd, omni
  int strip_width = 320, strip_height = 240;        // px, each of the 5 sub-images
  int pano_width = 720, pano_height = 150;          // px
  int rgbd_width = 640, rgbd_height = 480;          // px
  int omni_size = 480;                              // px, side of the raw catadioptric image
  std::optional<std::pair<int, int>> grid;          // cells nx, ny (none: no grid unless the world has one)
  std::optional<std::pair<double, double>> origin;  // m, cell (0,0); none: centred in the open area
  double spacing_x = 0.5, spacing_y = 0.5;          // m, grid spacing
  double heading = 0, roll = 0, pitch = 0;          // rad, of grid cells (roll, pitch also of level route poses)
  std::string route_name = "route";                 // set name of the route snapshots
  double imu_noise = 0, compass_noise = 0;          // rad, standard deviations
  double sonar_noise = 0;                           // m
  int supersample = 2;                              // N x N samples per pixel
  int threads = 0;                                  // render threads (0 = all cores)
  bool grey = false, no_depth = false;              // 8-bit grey images; no depth images
};

const OptionTable<SimulationOptions>& simulationOptionTable();

// The request of these options (views, grid, noise, rendering); layouts are added by the caller.
SimulationRequest simulationRequest(const SimulationOptions& o);

}  // namespace hl
