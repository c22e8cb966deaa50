// hominglab-cli extract DATASET: the features of every snapshot's views through the feature
// cache, in parallel, with progress; an interrupted or killed run resumes from the cache.
#include <chrono>
#include <cstdint>
#include <iomanip>
#include <memory>
#include <mutex>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "dataset/load.h"
#include "feature_flags.h"
#include "features/feature_blob.h"
#include "jobs/parallel.h"
#include "jobs/timing.h"
#include "parse.h"
#include "progress.h"

namespace hl::cli {

namespace {

using Clock = std::chrono::steady_clock;

// Counts finished snapshots and reports them with their rate: "45 % (77/170 snapshots, 23.1/s)".
class SnapshotCounter {
 public:
  SnapshotCounter(Io io, int total, bool quiet)
      : progress_("extract", io, quiet), report_(progress_.fn()), total_(total) {}
  void step() {
    std::lock_guard lock(mutex_);
    ++done_;
    const double t = secondsSince(start_);
    std::ostringstream what;
    what << done_ << "/" << total_ << " snapshots, " << std::fixed << std::setprecision(1) << (t > 0 ? done_ / t : 0.0)
         << "/s";
    report_(static_cast<double>(done_) / total_, what.str());
  }
  void finish() { progress_.done(); }
  int done() {
    std::lock_guard lock(mutex_);
    return done_;
  }

 private:
  Progress progress_;
  const ProgressFn report_;
  const int total_;
  const Clock::time_point start_ = Clock::now();
  std::mutex mutex_;
  int done_ = 0;
};

std::vector<int> chosenViews(const Dataset& ds, const std::string& name) {
  if (name.empty()) {
    std::vector<int> all(ds.views.size());
    for (size_t v = 0; v < all.size(); ++v) all[v] = static_cast<int>(v);
    return all;
  }
  return {viewIndex(ds, name)};  // throws std::invalid_argument listing the views
}

}  // namespace

int runExtract(const std::vector<std::string>& args, Io io) {
  CLI::App app{
      "Extract the features of every snapshot's views through the feature cache, in parallel, and print the\n"
      "snapshots, views, features, cache hits and misses and seconds. The cache keeps every finished view, so\n"
      "an interrupted (exit 130) or killed run resumes where it stopped. The result, and --digest, do not\n"
      "depend on the thread count or on what the cache held."};
  app.name(args.empty() ? "extract" : args[0]);
  std::string dataset;
  int threads = 0;
  bool quiet = false, digest = false, json = false;
  LoadFlags load;
  FeatureFlags features;
  app.add_option("DATASET", dataset, "dataset folder")->required();
  addFeatureOptions(app, features, false, "extract only this view, by name (default: every view)");
  app.add_option("--threads", threads, "worker threads (0 = all cores); the result does not depend on it")
      ->check(CLI::Range(0, 4096))
      ->capture_default_str();
  app.add_flag("--digest", digest, "also print a hash of all feature sets, in dataset order");
  app.add_flag("--json", json, "print the counts (and the digest) as one JSON object");
  app.add_flag("--quiet,-q", quiet, "no progress on stderr");
  addLoadOptions(app, load);
  if (auto rc = parseArgs(app, args, io)) return *rc;

  const Clock::time_point t0 = Clock::now();
  std::unique_ptr<SnapshotCounter> progress;
  std::unique_ptr<FeatureCache> cache;
  try {
    features.flags.apply();
    if (const std::string e = features.extractor.check(); !e.empty())
      throw std::invalid_argument("extractor options: " + e);
    const ThreadBudget budget(threads);
    const Dataset ds = load.load(dataset, io);
    const std::vector<int> views = chosenViews(ds, features.view);
    cache = openCache(features);
    const int n = static_cast<int>(ds.snapshots.size());
    const size_t per = views.size();
    // One slot per (snapshot, view), each written by one work item: the order is the dataset's.
    std::vector<std::uint64_t> digests(static_cast<size_t>(n) * per);
    std::vector<std::int64_t> counts(digests.size());
    progress = std::make_unique<SnapshotCounter>(io, n, quiet);
    const JobContext ctx(io.cancel, {});
    parallelFor(n, threads, [&](int i) {
      ctx.throwIfCancelled();
      const std::vector<View> loaded = loadViews(ds, ds.snapshots[static_cast<size_t>(i)]);
      for (size_t k = 0; k < per; ++k) {
        const FeatureSet f = cachedExtract(loaded[static_cast<size_t>(views[k])], features.extractor, cache.get());
        const size_t slot = static_cast<size_t>(i) * per + k;
        counts[slot] = static_cast<std::int64_t>(f.size());
        if (digest) {
          Fnv1a64 h;
          h.add(encodeFeatures(f));
          digests[slot] = h.value();
        }
      }
      progress->step();
    });
    progress->finish();

    std::int64_t total = 0;
    for (std::int64_t c : counts) total += c;
    const std::int64_t computed = static_cast<std::int64_t>(counts.size());
    const FeatureCache::Stats s = cache ? cache->stats() : FeatureCache::Stats{0, computed, 0, 0};
    std::string digest_hex;
    if (digest) {
      Fnv1a64 all;
      for (std::uint64_t d : digests) all.addU64(d);
      digest_hex = all.hex();
    }
    if (json) {
      nlohmann::json j{{"snapshots", n},
                       {"views", counts.size()},
                       {"features", total},
                       {"hits", s.hits},
                       {"misses", s.misses},
                       {"seconds", secondsSince(t0)},
                       {"cache", cache ? nlohmann::json(cache->path()) : nlohmann::json(nullptr)}};
      if (digest) j["digest"] = digest_hex;
      io.out << jsonText(j);
      return kExitOk;
    }
    io.out << "snapshots: " << n << "\nviews: " << counts.size() << "\nfeatures: " << total << "\nhits: " << s.hits
           << "\nmisses: " << s.misses << "\nseconds: " << std::fixed << std::setprecision(2) << secondsSince(t0)
           << "\ncache: " << (cache ? cache->path() : std::string("none")) << "\n";
    if (digest) io.out << "digest: " << digest_hex << "\n";
    return kExitOk;
  } catch (const Cancelled&) {
    if (progress) progress->finish();
    io.err << "interrupted after " << (progress ? progress->done() : 0) << " snapshots";
    if (cache) io.err << "; " << cache->stats().stores << " new views kept in " << cache->path();
    io.err << "\n";
    return kExitInterrupted;
  } catch (...) {
    if (progress) progress->finish();
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
