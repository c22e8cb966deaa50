#pragma once
// The homing vector field experiment of Schroeter & Newman 2008 section 4 (docs/evaluation.md item 3): for every
// setting of the chosen sweeps, `trials` random landmark layouts; per layout and method the
// field over the grid, its difference to the ideal field (eq. 5), its difference to the field
// of the next layout (the pairwise comparison of Figs. 3-4: layouts 2k and 2k+1 form a pair),
// and the target implied by the field (Fig. 5).
//
//   hl::BearingOnlyFieldsOptions o;  o.trials = 40;  o.sweeps = {"compass"};
//   hl::BearingOnlyFieldsResult r = hl::runBearingOnlyFields(o, ctx);   // throws hl::Cancelled when cancelled
//   for (const hl::BearingOnlyRow& row : r.rows) print(row.method, row.value, row.ideal->mean);
//
// Deterministic: simulation k of a setting uses the seed mix(mix(seed, bearingOnlySettingKey), k)
// whatever the thread count; the simulations run in parallel, each writing its own slot, and
// are summed in index order. A setting alone (runBearingOnlyFieldsSetting, the experiment's unit)
// gives the same rows, bit for bit, as within the whole run:
//
//   const auto settings = hl::bearingOnlyFieldsSettings(o);                // 29 by default
//   hl::BearingOnlyFieldsResult one = hl::runBearingOnlyFieldsSetting(o, 3, ctx);  // rows of settings[3]

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "eval/implied_target.h"
#include "experiments/bearing_only/bearing_only_simulation.h"
#include "experiments/bearing_only/bearing_only_sweeps.h"
#include "homing/homing_options.h"
#include "jobs/progress.h"
#include "util/statistics.h"

namespace hl {

// the Schroeter & Newman methods: alv, predsearch (docs/algorithms.md's squared cost), predsearch-abs (the
// absolute cost, the variant that shows Schroeter & Newman's robustness; see predsearch.h), grad-aw,
// grad-nw, grad-kw.
std::vector<std::string> bearingOnlyMethodNames();
// One of bearingOnlyMethodNames() with `o` (predsearch-abs: o.predsearch with the absolute cost).
// Throws std::invalid_argument for other names.
std::unique_ptr<HomingMethod> makeBearingOnlyMethod(const std::string& name, const HomingOptions& o);
// Whether the method is a 1-degree search (run on predsearch_trials simulations only).
bool isBearingOnlySearchMethod(const std::string& name);

struct BearingOnlyFieldsOptions {
  int trials = 400;            // simulations (random landmark layouts) per setting (Schroeter & Newman 2008: 400)
  int predsearch_trials = 20;  // of those, how many also run the PredSearchEDA variants (~150x slower)
  std::uint64_t seed = 2002;   // base seed of all simulations
  int threads = 0;             // worker threads (0 = all cores); results do not depend on it
  std::vector<std::string> methods = bearingOnlyMethodNames();  // among bearingOnlyMethodNames()
  std::vector<std::string> sweeps = bearingOnlySweepNames();    // among bearingOnlySweepNames()
  CompassReading compass_reading = CompassReading::Variance;    // the paper's compass numbers: variance or sd
  BearingOnlySimOptions sim;    // geometry: landmarks at 5-20 m, 10 x 10 m grid at 0.2 m
  ImpliedTargetOptions target;  // how the implied target is found
  HomingOptions homing;         // the methods' options (the papers' values)
  bool timings = true;          // false: every time is written as 0, so runs give identical bytes
  std::string check() const;    // empty if valid, else what is wrong
};

// One method in one setting.
struct BearingOnlyRow {
  std::string method, sweep, variable;
  double value = 0.0;                // of the swept variable
  int trials = 0;                    // simulations of this method here
  std::optional<Summary> ideal_deg;  // field difference to the ideal field, per simulation
  std::optional<Summary> pair_deg;   // field difference between the two fields of a pair
  std::optional<Summary> target_m;   // distance of the implied target from home, per simulation
  double return_ratio = 0.0;         // mean share of walks ending within target.return_radius of home
  double failed_share = 0.0;         // share of grid vectors the method could not compute
  double seconds = 0.0;              // compute time of this method's vectors (0 without timings)
  long long vectors = 0;             // vectors computed
};

struct BearingOnlyFieldsResult {
  BearingOnlyFieldsOptions options;
  std::vector<BearingOnlyRow> rows;  // sweep by sweep, value by value, method by method
  // Compute time summed over the settings (each setting's simulations, whatever thread ran
  // them): on T threads about T x the wall time; 0 without timings. A sum, so that a run
  // split into units, resumed or sharded has the same meaning.
  double seconds = 0.0;
};

// Throws std::invalid_argument for invalid options and hl::Cancelled when ctx is cancelled.
// Reports progress (from one thread at a time) through ctx.
BearingOnlyFieldsResult runBearingOnlyFields(const BearingOnlyFieldsOptions& o, const JobContext& ctx = {});

// The settings of o.sweeps, sweep by sweep and value by value: the order of the rows, and the
// bon-fields experiment's units. Throws std::invalid_argument for invalid options.
std::vector<BearingOnlySetting> bearingOnlyFieldsSettings(const BearingOnlyFieldsOptions& o);

// Setting `index` of bearingOnlyFieldsSettings(o) alone, on o.threads threads: its rows (one per
// method, as in runBearingOnlyFields) and its compute time. Throws std::invalid_argument for invalid
// options or an index out of range, hl::Cancelled when cancelled.
BearingOnlyFieldsResult runBearingOnlyFieldsSetting(const BearingOnlyFieldsOptions& o, size_t index,
                                                    const JobContext& ctx = {});

// Schroeter & Newman 2008 Fig. 2: one layout of 20 landmarks with 30 % wrong correspondences and the field
// of Gradient-NW (or of the first method when grad-nw is not among o.methods).
struct BearingOnlyExample {
  std::string method;
  BearingOnlyScenario scenario;
  VectorField field;
};
BearingOnlyExample bearingOnlyExample(const BearingOnlyFieldsOptions& o);

}  // namespace hl
