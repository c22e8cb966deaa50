#pragma once
// The workbench's computations as plain functions over core values: each runs on a worker
// thread (JobRunner), touches no widget, and throws with a message naming the file or field
// on bad input (the runner turns that into an error dialog).
//
//   PairJob p = matchPairJob(ds, home, current, features, cache.get(), ctx);
//   auto rows = methodsJob(*p.input, hl::methodNames(), homing, p.truth);

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "eval/grid_field.h"
#include "eval/idf_map.h"
#include "eval/playback_request.h"
#include "features/feature_cache.h"
#include "geometry/pose.h"
#include "holistic/image_difference.h"
#include "homing/comparison.h"
#include "homing/holistic_methods.h"
#include "homing/homing_input.h"
#include "jobs/progress.h"
#include "pipeline/pair_matching.h"
#include "playback/environment.h"
#include "playback/playback.h"

namespace hl::gui {

// Two views matched, ready for the methods.
struct PairJob {
  std::shared_ptr<const PairMatches> pair;
  std::shared_ptr<const HomingInput> input;
  Snapshot home_snapshot, current_snapshot;  // copies (a playback step's: its pose and IMU)
  std::optional<HomingTruth> truth;          // both snapshots have ground truth
  std::optional<double> current_heading;     // rad, world: to draw robot-frame vectors on the map
  int home = -1, current = -1;               // snapshot indices; -1 for a playback step's rendered view
  int step = -1;                             // playback step, or -1
  // The rotational IDF of the pair (the ridf method's preparation and metric), or why there is none.
  std::optional<RidfCurve> ridf;
  std::string ridf_note;
};

// Fills job.ridf from the pair's panoramas, or job.ridf_note with the reason there is none.
void addRidfCurve(PairJob& job, const RidfOptions& options);

// The IDF of every grid cell to `home` (core/eval/idf_map.h), for the image-difference panel.
IdfMap idfMapJob(const std::shared_ptr<const Dataset>& ds, int home, const std::string& view,
                 const RidfOptions& options, const JobContext& ctx);

// Loads the chosen view of both snapshots, extracts (through the cache, may be null) and matches;
// with `test_views`, also the current cell's grid neighbours (for did).
PairJob matchPairJob(const std::shared_ptr<const Dataset>& ds, int home, int current, const FeatureOptions& options,
                     FeatureCache* cache, const JobContext& ctx, bool test_views = false);

// Every method named on one input (core runMethods).
// Checks for cancellation between methods.
std::vector<MethodResult> methodsJob(const HomingInput& input, const std::vector<std::string>& methods,
                                     const HomingOptions& options, const std::optional<HomingTruth>& truth,
                                     const JobContext& ctx = {});

// One home's vector field for one method over the grid (a core FieldRun without outputs),
// journalled in the cache's folder (fields/) so a field cut short resumes when asked again.
std::vector<FieldRow> fieldJob(const std::shared_ptr<const Dataset>& ds, const std::string& home,
                               const std::string& method, const PlaybackOptions& options, FeatureCache* cache,
                               const JobContext& ctx);

// Where a GUI playback runs and from where to where.
struct PlaybackJob {
  std::shared_ptr<const PlaybackRun> run;
  // Declared before the environment so it outlives it: a GridEnvironment holds a reference.
  std::shared_ptr<const Dataset> dataset;          // the dataset the environment reads (grid runs)
  std::shared_ptr<const Environment> environment;  // for step views (world runs re-render)
  std::shared_ptr<const Observation> home;         // the home observation the run matched against
  std::vector<MapSegment> map;
  SonarConfig sonar;
  std::string options_json;  // what made the run (run.json's "options"), so a saved run can be rebuilt
};

PlaybackJob playbackJob(const PlaybackRequest& request, const std::shared_ptr<const Dataset>& ds, FeatureCache* cache,
                        const JobContext& ctx);

// The current view of one step of a playback run matched against its home again, so the
// correspondence view and the results follow the playback cursor.
PairJob playbackStepJob(const PlaybackJob& playback, int step, const FeatureOptions& options, FeatureCache* cache,
                        const JobContext& ctx);

}  // namespace hl::gui
