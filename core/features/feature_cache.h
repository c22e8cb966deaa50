#pragma once
// A persistent cache of extracted features (SQLite, WAL mode), keyed by the image's content
// hash plus the extractor options and view geometry that shaped the result. A kill at any
// moment loses at most the entries not yet committed; several processes (the GUI and the
// CLI) may use one file at once.
//
//   hl::FeatureCache cache(hl::FeatureCache::defaultPath());
//   hl::FeatureSet f = hl::cachedExtract(view, options, &cache);   // nullptr: no cache
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "dataset/view.h"
#include "features/extractor.h"
#include "features/feature_set.h"

namespace hl {

class FeatureCache {
 public:
  // Opens or creates the file (and its folder). Throws std::runtime_error naming the path.
  explicit FeatureCache(const std::string& path);
  ~FeatureCache();
  FeatureCache(const FeatureCache&) = delete;
  FeatureCache& operator=(const FeatureCache&) = delete;

  // Thread-safe. A corrupt or unreadable entry is treated as a miss (and overwritten later).
  std::optional<FeatureSet> find(const std::string& key);
  void store(const std::string& key, const FeatureSet& features);

  struct Stats {
    std::int64_t hits = 0, misses = 0, stores = 0;
  };
  Stats stats() const;
  const std::string& path() const;

  // $HOMINGLAB_CACHE, else $XDG_CACHE_HOME/hominglab/features.sqlite, else ~/.cache/hominglab/...
  static std::string defaultPath();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Hex digest of an image's size, type and pixels (64-bit FNV-1a; collisions are not a
// security concern here, only a cache key).
std::string imageHash(const cv::Mat& image);
// The cache key of a view's features: image hash, extractor key, and the view geometry
// extraction depends on (kind, sub-image layout).
std::string featureKey(const View& view, const ExtractorOptions& options);

// Extract through the cache: a hit returns the stored set, a miss extracts and stores it.
FeatureSet cachedExtract(const View& view, const ExtractorOptions& options, FeatureCache* cache);

}  // namespace hl
