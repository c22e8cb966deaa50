#pragma once
// A persistent cache of extracted features (SQLite, WAL mode), keyed by the image's content
// hash plus the extractor options and view geometry that shaped the result. A kill at any
// moment loses at most the entries not yet committed; several processes (the GUI and the
// CLI) may use one file at once. Content hashing makes one cache for all datasets safe, so
// the default lives in the user's cache folder, not in the (possibly read-only) dataset.
//
//   hl::FeatureCache cache(hl::FeatureCache::defaultPath());
//   hl::FeatureSet f = hl::cachedExtract(view, options, &cache);   // nullptr: no cache
//   std::int64_t computed = cache.stats().misses;
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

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
  // Database errors (disk full, locked beyond the busy timeout) throw std::runtime_error.
  std::optional<FeatureSet> find(const std::string& key);
  // Replaces any entry of the same key; committed (kill-safe) when it returns.
  void store(const std::string& key, const FeatureSet& features);
  // All entries in one transaction: after a kill either all of them are there or none.
  void store(const std::vector<std::pair<std::string, FeatureSet>>& entries);

  struct Stats {
    std::int64_t hits = 0, misses = 0, stores = 0;
    std::int64_t corrupt = 0;  // entries found but undecodable (also counted as misses)
  };
  Stats stats() const;
  const std::string& path() const;

  // $HOMINGLAB_CACHE, else $XDG_CACHE_HOME/hominglab/features.sqlite, else
  // $HOME/.cache/hominglab/features.sqlite. Throws std::runtime_error if none is set.
  static std::string defaultPath();
  // Version of the table layout, kept in PRAGMA user_version; other versions are refused.
  static constexpr int kSchemaVersion = 1;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Hex digest of an image's size, type and pixels (64-bit FNV-1a; collisions are not a
// security concern here, only a cache key).
std::string imageHash(const cv::Mat& image);
// The cache key of a view's features: image hash, extractor key, OpenCV version, and the
// view geometry extraction depends on (kind; strips: sub-image widths; panoramas: width,
// which decides the seam wrap).
std::string featureKey(const View& view, const ExtractorOptions& options);

// Extract through the cache: a hit returns the stored set, a miss extracts and stores it.
// Throws std::invalid_argument for invalid options or a view without an image.
FeatureSet cachedExtract(const View& view, const ExtractorOptions& options, FeatureCache* cache);

}  // namespace hl
