#include "pipeline/compare_pair.h"

#include <stdexcept>

#include "homing/registry.h"

namespace hl {

PairComparison matchPair(const Dataset& ds, const Snapshot& home, const Snapshot& current,
                         const FeatureOptions& features, FeatureCache* cache) {
  if (const std::string e = features.check(); !e.empty()) throw std::invalid_argument(e);
  PairComparison c;
  c.pair = matchSnapshots(ds, home, current, features, cache);
  c.input = homingInput(c.pair, home, current, ds);
  if (home.ground_truth && current.ground_truth) c.truth = homingTruth(*current.ground_truth, *home.ground_truth);
  return c;
}

namespace {

void checkMethods(const std::vector<std::string>& methods, const HomingOptions& homing) {
  for (const auto& m : methods)
    if (const std::string e = checkMethodOptions(m, homing); !e.empty()) throw std::invalid_argument(e);
}

}  // namespace

PairComparison comparePair(const Dataset& ds, const Snapshot& home, const Snapshot& current,
                           const FeatureOptions& features, FeatureCache* cache, const std::vector<std::string>& methods,
                           const HomingOptions& homing) {
  checkMethods(methods, homing);
  PairComparison c = matchPair(ds, home, current, features, cache);
  c.results = runMethods(c.input, methods, homing, c.truth);
  return c;
}

PairComparison comparePair(const Dataset& ds, const PreparedView& home_view, const Snapshot& home,
                           const Snapshot& current, const FeatureOptions& features, FeatureCache* cache,
                           const std::vector<std::string>& methods, const HomingOptions& homing) {
  checkMethods(methods, homing);
  PairComparison c;
  c.pair = matchPrepared(home_view, prepareView(ds, current, features, cache), features);
  c.input = homingInput(c.pair, home, current, ds);
  if (home.ground_truth && current.ground_truth) c.truth = homingTruth(*current.ground_truth, *home.ground_truth);
  c.results = runMethods(c.input, methods, homing, c.truth);
  return c;
}

}  // namespace hl
