#include "feature_flags.h"

#include <CLI/CLI.hpp>

#include "features/feature_option_tables.h"

namespace hl::cli {

void addFeatureOptions(CLI::App& app, FeatureFlags& f, bool with_matching, const std::string& view_help) {
  app.add_option("--view", f.view, view_help);
  f.flags.add(app, extractorOptionTable(), f.extractor);
  if (with_matching) f.flags.add(app, matchOptionTable(), f.match);
  f.flags.addSet(app);
  auto* cache = app.add_option("--cache", f.cache_path,
                               "feature cache file (default: $HOMINGLAB_CACHE, else "
                               "$XDG_CACHE_HOME/hominglab/features.sqlite, else ~/.cache/hominglab/features.sqlite)");
  app.add_flag("--no-cache", f.no_cache, "extract everything again; read and write no cache")->excludes(cache);
}

std::unique_ptr<FeatureCache> openCache(const FeatureFlags& f) {
  if (f.no_cache) return nullptr;
  return std::make_unique<FeatureCache>(f.cache_path.empty() ? FeatureCache::defaultPath() : f.cache_path);
}

}  // namespace hl::cli
