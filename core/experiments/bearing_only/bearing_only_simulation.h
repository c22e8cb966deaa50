#pragma once
// The 2D bearing-only landmark simulation of Schroeter & Newman 2008 section 4.1 (docs/evaluation.md item 3):
// N point landmarks uniform in bearing around the home position (the origin) at distances
// U(D_min, D_max), a square grid of robot positions around home, and at every position the
// homing vector of each method from the landmarks' bearings and a compass. Built on the
// synthetic correspondence generator of core/homing (homing/synthetic.h): randomLandmarks()
// places the landmarks and makeSyntheticPair() takes the home snapshot (bearings, noisy home
// compass and the wrong correspondences); each current bearing is observe()'s bearing,
// computed without the image projection, which the bearing-only methods do not use.
//
//   hl::BearingOnlySimOptions o;  o.landmarks = 25;  o.compass_sigma = hl::deg2rad(10);
//   hl::BearingOnlyScenario s = hl::makeBearingOnlyScenario(o, /*seed=*/7);
//   auto alv = hl::makeMethod("alv");
//   std::vector<hl::VectorField> f = hl::computeFields(s, {alv.get()}, /*seed=*/8);
//   double aae = hl::fieldDifference(f[0], hl::idealField(s.grid, {0, 0})).value();
//
// Modelling choices (the paper leaves them open; each documented where made):
// - Schroeter & Newman 2008 has no occlusion and no range limit in its simulation: every landmark is seen
//   from everywhere (only a position within 1 mm of a landmark loses it).
// - Wrong correspondences belong to the scenario, as in Schroeter & Newman 2008 Fig. 2 (squares mark the
//   wrongly matched landmarks): a fixed share of the home landmarks is matched with another
//   landmark at every grid position (makeSyntheticPair's assignment, drawn once).
// - Compass noise: the home compass is read once with the home snapshot; the current compass
//   is read anew, independently, at every position. The robot's true heading is 0 at every
//   position (the methods are compass-aligned, so only the compass error matters), and the
//   method's robot-frame direction is the direction the robot drives (its compass error
//   included), i.e. the field a robot would follow.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dataset/dataset.h"
#include "eval/vector_field.h"
#include "homing/homing_method.h"
#include "homing/synthetic.h"
#include "jobs/progress.h"

namespace hl {

struct BearingOnlySimOptions {
  int landmarks = 25;           // N, uniform in bearing around home
  double min_distance = 5.0;    // m, D_min of the landmark distances from home
  double max_distance = 20.0;   // m, D_max
  double grid_size = 10.0;      // m, side of the square grid of positions centred on home
  double grid_step = 0.2;       // m, grid resolution (10 m at 0.2 m: 51 x 51 cells)
  double compass_sigma = 0.0;   // rad, standard deviation of every compass reading
  double wrong_fraction = 0.0;  // share of correspondences whose current side is another landmark
  std::string check() const;    // empty if valid, else what is wrong
};

// The grid of BearingOnlySimOptions: square, centred on home (the origin), row-major cells. Throws
// std::invalid_argument for invalid options.
GridLayout bearingOnlyGrid(const BearingOnlySimOptions& o);

struct BearingOnlyScenario {
  BearingOnlySimOptions options;
  GridLayout grid;
  std::vector<Eigen::Vector3d> landmarks;  // world, at the camera height (a planar layout)
  SyntheticPair home;                      // home snapshot: matches' home side, home compass, wrong flags
  SyntheticViewOptions view;               // the panorama that observes the current bearings
  ViewSpec spec;                           // syntheticViewSpec(view)
};

// A fresh random scenario; the same options and seed give the same scenario.
BearingOnlyScenario makeBearingOnlyScenario(const BearingOnlySimOptions& o, std::uint64_t seed);

// The homing input at `position` (true heading 0): the home side of every match with the
// current bearing (and elevation, 0) of its (possibly wrong) landmark as observe() would
// give it, and a fresh compass reading from `rng`.
// Refills `in` so that its storage is reused from cell to cell.
void bearingOnlyInput(const BearingOnlyScenario& s, const Eigen::Vector2d& position, SplitMixRng& rng, HomingInput& in);

// Per method, its homing vector field over the scenario's grid in the world frame (the home
// cell and failed cells have no direction). `seed` drives the current compass readings, so
// every method sees the same inputs. `seconds` (if given) accumulates each method's compute
// time and `evaluations` the number of vectors computed. Checks `ctx` once per grid row.
struct FieldTimes {
  std::vector<double> seconds;  // per method
  long long evaluations = 0;    // vectors per method
};
std::vector<VectorField> computeFields(const BearingOnlyScenario& s, const std::vector<const HomingMethod*>& methods,
                                       std::uint64_t seed, FieldTimes* times = nullptr, const JobContext& ctx = {});

}  // namespace hl
