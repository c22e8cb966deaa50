#include "playback/home_matcher.h"

#include <chrono>
#include <stdexcept>

#include "features/matcher.h"
#include "jobs/timing.h"
#include "pipeline/correspondences.h"

namespace hl {

namespace {}  // namespace

HomeMatcher::HomeMatcher(View home, FeatureOptions options, FeatureCache* cache)
    : home_(std::move(home)), options_(std::move(options)), cache_(cache) {
  if (const std::string e = options_.check(); !e.empty()) throw std::invalid_argument("features: " + e);
  const auto t0 = std::chrono::steady_clock::now();
  home_features_ = cachedExtract(home_, options_.extractor, cache_);
  home_seconds_ = secondsSince(t0);
}

HomeMatcher::Result HomeMatcher::match(const View& current) const {
  Result r;
  const auto t0 = std::chrono::steady_clock::now();
  const FeatureSet cur = cachedExtract(current, options_.extractor, cache_);
  r.extract_seconds = secondsSince(t0);
  const auto t1 = std::chrono::steady_clock::now();
  const MatchResult m = matchFeatures(home_, home_features_, current, cur, options_.match);
  r.correspondences = toCorrespondences(home_, home_features_, current, cur, m);
  r.match_seconds = secondsSince(t1);
  return r;
}

}  // namespace hl
