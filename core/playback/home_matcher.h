#pragma once
// Wide-baseline matching of each current view against one fixed home view, with the home's
// features extracted once (matchViews() would extract both views every step).
//
//   hl::HomeMatcher m(home_view, feature_options, &cache);     // extracts the home view
//   hl::HomeMatcher::Result r = m.match(current_view);         // r.correspondences -> HomingInput

#include <vector>

#include "dataset/view.h"
#include "features/feature_cache.h"
#include "features/feature_set.h"
#include "homing/correspondence.h"
#include "pipeline/pair_matching.h"

namespace hl {

class HomeMatcher {
 public:
  // Throws std::invalid_argument for invalid options or a home view without an image.
  HomeMatcher(View home, FeatureOptions options, FeatureCache* cache);

  struct Result {
    std::vector<Correspondence> correspondences;  // kept matches; index = position in the match result
    double extract_seconds = 0.0;                 // the current view's extraction
    double match_seconds = 0.0;                   // matching and conversion
  };
  Result match(const View& current) const;

  const View& home() const { return home_; }
  const FeatureSet& homeFeatures() const { return home_features_; }
  double homeExtractSeconds() const { return home_seconds_; }

 private:
  View home_;
  FeatureOptions options_;
  FeatureCache* cache_;
  FeatureSet home_features_;
  double home_seconds_ = 0.0;
};

}  // namespace hl
