#pragma once
// The feature options every command that extracts or matches shares (--features,
// --max-features, --colour, --view, --cache/--no-cache and, for matching, --matcher,
// --ratio, --no-mutual, --geometric, --colour-distance), bound to one struct.
//
//   FeatureFlags features;
//   addFeatureOptions(app, features, /*with_matching=*/true);
//   if (auto rc = parseArgs(app, args, io)) return *rc;
//   auto cache = openCache(features);                       // nullptr with --no-cache
//   PairMatches p = matchSnapshots(ds, h, c, features.options(), cache.get());
#include <memory>
#include <string>

#include "features/extractor.h"
#include "features/feature_cache.h"
#include "features/matcher.h"
#include "features/pair_matching.h"

namespace CLI {
class App;
}

namespace hl::cli {

struct FeatureFlags {
  ExtractorOptions extractor;
  MatchOptions match;
  std::string view;        // --view: a dataset view by name; "" = the command's default
  std::string cache_path;  // --cache: "" = FeatureCache::defaultPath()
  bool no_cache = false;   // --no-cache: extract everything, read and write no cache

  FeatureOptions options() const { return {extractor, match, view}; }
};

// Adds the options to `app`; the matching ones only `with_matching`. `view_help` describes
// --view for this command (what "" means differs: the first view, or every view).
void addFeatureOptions(CLI::App& app, FeatureFlags& flags, bool with_matching,
                       const std::string& view_help = "dataset view to use, by name (default: the first)");

// The cache the flags ask for: nullptr with --no-cache, else the --cache file or the default.
// Throws std::runtime_error naming the path if it cannot be opened.
std::unique_ptr<FeatureCache> openCache(const FeatureFlags& flags);

}  // namespace hl::cli
