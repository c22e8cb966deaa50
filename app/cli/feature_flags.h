#pragma once
// The feature options every command that extracts or matches shares: the extractor's and
// (for matching) the matcher's option tables as flags (--features, --max-features, --colour,
// --matcher, --ratio, --no-mutual, --geometric, --colour-distance) and --set for every other
// field, plus --view and --cache/--no-cache.
//
//   FeatureFlags features;
//   addFeatureOptions(app, features, /*with_matching=*/true);
//   features.flags.add(app, presetFields(), homing, false);  // --set hsv.g_a=0.8 too
//   if (auto rc = parseArgs(app, args, io)) return *rc;
//   applyNamedPreset(preset, homing);
//   features.flags.apply();                                  // before any use of the options
//   auto cache = openCache(features);                       // nullptr with --no-cache
//   PairMatches p = matchSnapshots(ds, h, c, features.options(), cache.get());
#include <memory>
#include <string>

#include "features/extractor.h"
#include "features/feature_cache.h"
#include "features/matcher.h"
#include "option_flags.h"
#include "pipeline/pair_matching.h"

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
  OptionFlags flags;       // the tables' flags and --set; apply() after parsing

  FeatureOptions options() const { return {extractor, match, view}; }
};

// Adds the options and --set to `app`; the matcher's only `with_matching`. `view_help` describes
// --view for this command (what "" means differs: the first view, or every view).
void addFeatureOptions(CLI::App& app, FeatureFlags& flags, bool with_matching,
                       const std::string& view_help = "dataset view to use, by name (default: the first)");

// The cache the flags ask for: nullptr with --no-cache, else the --cache file or the default.
// Throws std::runtime_error naming the path if it cannot be opened.
std::unique_ptr<FeatureCache> openCache(const FeatureFlags& flags);

}  // namespace hl::cli
