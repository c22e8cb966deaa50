#pragma once
// Homing vector fields over a grid database (docs/evaluation.md "Metrics"): for each chosen home
// snapshot, every method's homing vector at every other cell, turned into the world frame
// and compared with the true direction to home. `hominglab-cli field` and the GUI's map view
// call this; report functions are in field_report.h.
//
//   hl::GridFieldOptions o;  o.methods = {"argyros", "alv"};
//   hl::Journal journal("field.csv.journal", hl::gridFieldFingerprint(ds, {"g_0_0"}, o));
//   std::vector<hl::FieldRow> rows = hl::computeGridField(ds, {"g_0_0"}, o, &cache, &journal, ctx);
//
// Pairs are (home, current) for each home in the given order and each current of that home
// (gridFieldCurrents); pair k of that list is computed by shard (k mod shards). A home is
// any snapshot with ground truth, on the grid or not (lab-stereo's "home" lies between
// cells' images at g_1_1's position). Pairs run in parallel (`threads`); each pair extracts
// through the feature cache (so memory holds the rows and the pairs in flight, never all
// features), matches once and runs every method; a finished pair is journalled at once.
// Rows come back sorted by (pair, method order), identical for any thread count, and every
// row has been through its CSV text (field_report.h), so a fresh, a resumed and a merged
// run hold bit-identical values (times aside). World-frame direction = robot-frame
// direction + the current snapshot's true heading (a method's own compass handling is
// inside the method).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dataset/dataset.h"
#include "features/feature_cache.h"
#include "homing/homing_options.h"
#include "homing/homing_vector.h"
#include "homing/registry.h"
#include "jobs/progress.h"
#include "pipeline/pair_matching.h"
#include "util/journal.h"

namespace hl {

struct GridFieldOptions {
  std::vector<std::string> methods = drivableMethodNames();  // in output order (default: all with a direction)
  HomingOptions homing;
  FeatureOptions features;
  int threads = 0;  // pairs in parallel; 0 = all cores
  int shard = 0;    // this run's shard, 0-based (the CLI's --shard K/N has K = shard + 1)
  int shards = 1;
  std::string check() const;  // methods known and their options valid, shard in range
};

struct FieldRow {
  long long pair = 0;  // index in the pair list (see above)
  std::string home, current;
  GridCell cell;                   // current's cell
  Eigen::Vector2d position{0, 0};  // m, current's true position
  std::string method;
  HomingStatus status = HomingStatus::Ok;
  int kept = 0;                          // matches the matcher kept for the pair
  int used = 0;                          // correspondences the method used
  std::optional<double> direction;       // rad, world frame; none when the method failed
  double truth = 0.0;                    // rad, true world-frame direction to home
  std::optional<double> error;           // rad, |wrap(direction - truth)|: beta, the home-direction error
  std::optional<double> heading_change;  // rad, the method's compass estimate wrap(theta_home - theta_current)
  std::optional<double> compass_error;   // rad, |wrap(heading_change - true)|: psi, the compass error
  double method_seconds = 0.0;
  double match_seconds = 0.0;  // extraction + matching of the pair (same on its rows)
};

// Ids of the snapshots a field can use (a cell and ground truth), in table order. Throws
// DatasetError naming the dataset when it has no grid layout or fewer than two such cells.
std::vector<std::string> gridFieldSnapshots(const Dataset& ds);

// The currents of `home` in pair order: gridFieldSnapshots() but home itself and any at
// home's position (within 1e-9 m, where no direction to home exists). Throws
// std::invalid_argument when `home` is not a snapshot with ground truth.
std::vector<std::string> gridFieldCurrents(const Dataset& ds, const std::string& home);

// What makes two runs the same computation (dataset, homes, methods, options, shard):
// the journal refuses to resume a run with another fingerprint. The dataset enters by its
// name, description, grid, snapshot ids, cells, poses and file names, not by its location,
// so a copy elsewhere resumes and merges; only the chosen methods' options enter; threads
// do not. With shard = 0, shards = 1 it identifies the whole run (the shards' JSON).
std::string gridFieldFingerprint(const Dataset& ds, const std::vector<std::string>& homes, const GridFieldOptions& o);

// Throws std::invalid_argument for invalid options, no home, a home given twice or an
// unknown home id (naming it), DatasetError without a grid, hl::Cancelled when cancelled
// (finished pairs are already in the journal), std::runtime_error when a journalled pair's
// rows do not fit this run. The journal may be null (no resume); pairs it already holds are
// not recomputed. Without a cache every pair extracts both views again.
std::vector<FieldRow> computeGridField(const Dataset& ds, const std::vector<std::string>& homes,
                                       const GridFieldOptions& o, FeatureCache* cache, Journal* journal,
                                       const JobContext& ctx = {});

}  // namespace hl
