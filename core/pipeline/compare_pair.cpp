#include "pipeline/compare_pair.h"

#include <stdexcept>
#include <utility>

#include "homing/registry.h"
#include "pipeline/test_views.h"

namespace hl {

namespace {

// A matched pair with its homing input and, when both have ground truth, its truth.
PairComparison withInput(PairMatches pair, const Snapshot& home, const Snapshot& current, const Dataset& ds,
                         bool test_views) {
  PairComparison c;
  c.pair = std::move(pair);
  c.input = homingInput(c.pair, home, current, ds);
  if (test_views && c.input.current_panorama)
    c.input.test_views = gridTestViews(ds, current, c.pair.current_view.spec.name);
  if (home.ground_truth && current.ground_truth) c.truth = homingTruth(*current.ground_truth, *home.ground_truth);
  return c;
}

void checkMethods(const std::vector<std::string>& methods, const HomingOptions& homing) {
  for (const auto& m : methods)
    if (const std::string e = checkMethodOptions(m, homing); !e.empty()) throw std::invalid_argument(e);
}

}  // namespace

PairComparison matchPair(const Dataset& ds, const Snapshot& home, const Snapshot& current,
                         const FeatureOptions& features, FeatureCache* cache, bool test_views) {
  if (const std::string e = features.check(); !e.empty()) throw std::invalid_argument(e);
  return withInput(matchSnapshots(ds, home, current, features, cache), home, current, ds, test_views);
}

PairComparison comparePair(const Dataset& ds, const Snapshot& home, const Snapshot& current,
                           const FeatureOptions& features, FeatureCache* cache, const std::vector<std::string>& methods,
                           const HomingOptions& homing) {
  checkMethods(methods, homing);
  PairComparison c = matchPair(ds, home, current, features, cache, needsTestViews(methods));
  c.results = runMethods(c.input, methods, homing, c.truth);
  return c;
}

PairComparison comparePair(const Dataset& ds, const PreparedView& home_view, const Snapshot& home,
                           const PreparedView& current_view, const Snapshot& current, const FeatureOptions& features,
                           const std::vector<std::string>& methods, const HomingOptions& homing) {
  checkMethods(methods, homing);
  PairComparison c =
      withInput(matchPrepared(home_view, current_view, features), home, current, ds, needsTestViews(methods));
  c.results = runMethods(c.input, methods, homing, c.truth);
  return c;
}

}  // namespace hl
