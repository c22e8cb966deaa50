#pragma once
// The whole way from a home and a current snapshot to every method's homing vector: load the
// chosen view of each, extract (through the cache) and match, build the homing input (matches
// plus IMU, compass and sonar), run the methods and grade them against ground truth. `home`
// and `field` in the CLI, the field run and the GUI all do it through here.
//
//   hl::PairComparison c = hl::comparePair(ds, home, current, features, &cache, {"hsv", "alv"}, homing);
//   for (const auto& r : c.results) print(r.method, r.vector.direction, c.pair.result.kept());
//
// The GUI runs the two stages apart (new matches only when feature options change):
//   hl::PairComparison c = hl::matchPair(ds, home, current, features, &cache);   // results empty
//   c.results = hl::runMethods(c.input, methods, homing, c.truth);
#include <optional>
#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "features/feature_cache.h"
#include "homing/comparison.h"
#include "homing/homing_input.h"
#include "homing/homing_options.h"
#include "pipeline/pair_matching.h"

namespace hl {

struct PairComparison {
  PairMatches pair;
  HomingInput input;
  std::optional<HomingTruth> truth;   // when both snapshots have ground truth
  std::vector<MethodResult> results;  // one per method, in the order asked for
};

// Match the pair and build its input and truth; with `test_views`, also the current cell's grid
// neighbours for DID (pipeline/test_views.h; comparePair adds them when a method needs them).
// Throws std::invalid_argument for invalid feature options and as matchSnapshots does
// (unknown view, unreadable image).
PairComparison matchPair(const Dataset& ds, const Snapshot& home, const Snapshot& current,
                         const FeatureOptions& features, FeatureCache* cache, bool test_views = false);

// matchPair, then every method. Every method name and its options are checked before any
// work (std::invalid_argument naming the method).
PairComparison comparePair(const Dataset& ds, const Snapshot& home, const Snapshot& current,
                           const FeatureOptions& features, FeatureCache* cache, const std::vector<std::string>& methods,
                           const HomingOptions& homing);
// The same with both views and features prepared (prepareView), each once for many pairs.
PairComparison comparePair(const Dataset& ds, const PreparedView& home_view, const Snapshot& home,
                           const PreparedView& current_view, const Snapshot& current, const FeatureOptions& features,
                           const std::vector<std::string>& methods, const HomingOptions& homing);

}  // namespace hl
