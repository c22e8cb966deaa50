#pragma once
// Everything between two snapshots and a homing method: load the chosen view of each,
// extract (through the cache), match, and convert to correspondences. The CLI's `match`
// and `home`, the GUI and the evaluation all call this one function.
//
//   hl::FeatureOptions o;  o.extractor.name = "sift-upright";
//   hl::PairMatches p = hl::matchSnapshots(ds, ds.snapshots[0], ds.snapshots[4], o, &cache);
//   hl::HomingInput in = hl::homingInput(p, home_snapshot, current_snapshot, ds);
#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "dataset/view.h"
#include "features/extractor.h"
#include "features/feature_cache.h"
#include "features/matcher.h"
#include "homing/correspondence.h"
#include "homing/homing_input.h"

namespace hl {

struct FeatureOptions {
  ExtractorOptions extractor;
  MatchOptions match;
  std::string view;  // name of the dataset view to match; "" = the first

  std::string check() const;
};

struct PairMatches {
  View home_view, current_view;
  FeatureSet home, current;
  MatchResult result;
  std::vector<Correspondence> correspondences;  // kept matches; index = position in result.matches
  double extract_seconds = 0.0, match_seconds = 0.0;
};

// Index of the view named `name` in the dataset ("" = 0). Throws std::invalid_argument
// listing the dataset's views if there is none of that name.
int viewIndex(const Dataset& ds, const std::string& name);

// Extract (through the cache, which may be null), match and convert two loaded views.
PairMatches matchViews(View home_view, View current_view, const FeatureOptions& options, FeatureCache* cache);

// One snapshot's view with its features, decoded and extracted once and matched against many
// (a field's home): matchPrepared gives what matchSnapshots gives, without doing that again.
struct PreparedView {
  View view;
  FeatureSet features;
  PackedDescriptors packed;  // packForMatching(features, options.match)
  double extract_seconds = 0.0;
};
PreparedView prepareView(const Dataset& ds, const Snapshot& s, const FeatureOptions& options, FeatureCache* cache);
// `extract_seconds` of the result counts the current view only.
PairMatches matchPrepared(const PreparedView& home, const PreparedView& current, const FeatureOptions& options);

PairMatches matchSnapshots(const Dataset& ds, const Snapshot& home, const Snapshot& current,
                           const FeatureOptions& options, FeatureCache* cache);

// The homing input of a matched pair: correspondences plus both snapshots' IMU, compass and
// the current sonar.
HomingInput homingInput(const PairMatches& pair, const Snapshot& home, const Snapshot& current, const Dataset& ds);

}  // namespace hl
