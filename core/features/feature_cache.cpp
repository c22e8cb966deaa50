#include "features/feature_cache.h"

#include <sqlite3.h>

#include <atomic>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include <opencv2/core/version.hpp>

#include "features/feature_blob.h"

namespace hl {

namespace {

// Resets a reused statement however the step that used it ends.
class StatementUse {
 public:
  explicit StatementUse(sqlite3_stmt* s) : s_(s) {}
  ~StatementUse() {
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  StatementUse(const StatementUse&) = delete;
  StatementUse& operator=(const StatementUse&) = delete;

 private:
  sqlite3_stmt* s_;
};

// Long enough for another process's batch to commit; the GUI and the CLI share files.
constexpr int kBusyTimeoutMs = 10000;

std::string envOrEmpty(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

}  // namespace

struct FeatureCache::Impl {
  std::string path;
  sqlite3* db = nullptr;
  sqlite3_stmt* find = nullptr;
  sqlite3_stmt* insert = nullptr;
  sqlite3_stmt* begin = nullptr;
  sqlite3_stmt* commit = nullptr;
  sqlite3_stmt* rollback = nullptr;
  std::mutex mutex;  // one connection, used by one thread at a time
  std::atomic<std::int64_t> hits{0}, misses{0}, stores{0}, corrupt{0};

  explicit Impl(std::string p) : path(std::move(p)) {}
  ~Impl() {
    for (sqlite3_stmt* s : {find, insert, begin, commit, rollback}) sqlite3_finalize(s);
    sqlite3_close_v2(db);
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("feature cache " + path + ": " + what +
                             (db ? std::string(": ") + sqlite3_errmsg(db) : ""));
  }
  void exec(const char* sql, const std::string& what) {
    if (sqlite3_exec(db, sql, nullptr, nullptr, nullptr) != SQLITE_OK) fail(what);
  }
  // The first column of a one-row query, as text.
  std::string queryText(const char* sql, const std::string& what) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK) fail(what);
    std::string out;
    const int rc = sqlite3_step(s);
    if (rc == SQLITE_ROW && sqlite3_column_text(s, 0)) out = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
    sqlite3_finalize(s);
    if (rc != SQLITE_ROW && rc != SQLITE_DONE) fail(what);
    return out;
  }
  int queryInt(const char* sql, const std::string& what) { return std::atoi(queryText(sql, what).c_str()); }
  sqlite3_stmt* prepare(const char* sql) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v3(db, sql, -1, SQLITE_PREPARE_PERSISTENT, &s, nullptr) != SQLITE_OK)
      fail(std::string("not a feature cache (cannot prepare '") + sql + "')");
    return s;
  }
  void step(sqlite3_stmt* s, const std::string& what) {
    StatementUse use(s);
    if (sqlite3_step(s) != SQLITE_DONE) fail(what);
  }

  void open();
  void createSchema();
  void insertRow(const std::string& key, const std::vector<std::uint8_t>& blob, std::int64_t created);
};

void FeatureCache::Impl::open() {
  if (path.empty()) throw std::runtime_error("feature cache: empty path");
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (!folder.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec)
      throw std::runtime_error("feature cache " + path + ": cannot create folder " + folder.string() + ": " +
                               ec.message());
  }
  // No SQLite mutex: ours serialises use of the connection and its reused statements.
  const int flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX;
  if (sqlite3_open_v2(path.c_str(), &db, flags, nullptr) != SQLITE_OK) fail("cannot open");
  // SQLite opens a write-protected file read-only instead of failing; we need to write.
  if (sqlite3_db_readonly(db, "main") == 1) fail("not writable");
  sqlite3_busy_timeout(db, kBusyTimeoutMs);
  // The first read of the file: a file that is not a database fails here.
  const std::string mode = queryText("PRAGMA journal_mode=WAL", "not a usable SQLite database");
  if (mode != "wal") fail("cannot use WAL journal mode (got '" + mode + "')");
  // In WAL mode NORMAL loses nothing on a process kill, only on power loss, and skips an fsync per commit.
  exec("PRAGMA synchronous=NORMAL", "cannot set synchronous=NORMAL");
  createSchema();
  find = prepare("SELECT blob FROM features WHERE key = ?1");
  insert = prepare("INSERT OR REPLACE INTO features(key, blob, created) VALUES(?1, ?2, ?3)");
  begin = prepare("BEGIN IMMEDIATE");
  commit = prepare("COMMIT");
  rollback = prepare("ROLLBACK");
}

void FeatureCache::Impl::createSchema() {
  int version = queryInt("PRAGMA user_version", "not a usable SQLite database");
  if (version == 0) {
    // IMMEDIATE: two processes creating the file at once take turns; the second sees version 1.
    exec("BEGIN IMMEDIATE", "cannot start the schema transaction");
    try {
      version = queryInt("PRAGMA user_version", "cannot read the schema version");
      if (version == 0) {
        if (queryInt("SELECT count(*) FROM sqlite_master", "cannot read the schema") != 0)
          throw std::runtime_error("feature cache " + path + ": a SQLite database but not a feature cache");
        exec("CREATE TABLE features (key TEXT PRIMARY KEY NOT NULL, blob BLOB NOT NULL, created INTEGER NOT NULL)",
             "cannot create the table");
        exec(("PRAGMA user_version=" + std::to_string(kSchemaVersion)).c_str(), "cannot set the schema version");
        version = kSchemaVersion;
      }
      exec("COMMIT", "cannot commit the schema");
    } catch (...) {
      sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
  }
  if (version != kSchemaVersion)
    throw std::runtime_error("feature cache " + path + ": schema version " + std::to_string(version) +
                             ", this build reads version " + std::to_string(kSchemaVersion));
}

void FeatureCache::Impl::insertRow(const std::string& key, const std::vector<std::uint8_t>& blob,
                                   std::int64_t created) {
  StatementUse use(insert);
  sqlite3_bind_text(insert, 1, key.data(), static_cast<int>(key.size()), SQLITE_STATIC);
  sqlite3_bind_blob64(insert, 2, blob.data(), blob.size(), SQLITE_STATIC);
  sqlite3_bind_int64(insert, 3, created);
  if (sqlite3_step(insert) != SQLITE_DONE) fail("cannot store '" + key + "'");
}

FeatureCache::FeatureCache(const std::string& path) : impl_(std::make_unique<Impl>(path)) { impl_->open(); }

FeatureCache::~FeatureCache() = default;

std::optional<FeatureSet> FeatureCache::find(const std::string& key) {
  std::vector<std::uint8_t> blob;
  bool found = false;
  {
    std::lock_guard lock(impl_->mutex);
    StatementUse use(impl_->find);
    sqlite3_bind_text(impl_->find, 1, key.data(), static_cast<int>(key.size()), SQLITE_STATIC);
    const int rc = sqlite3_step(impl_->find);
    if (rc == SQLITE_ROW) {
      const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(impl_->find, 0));
      const int n = sqlite3_column_bytes(impl_->find, 0);
      if (p) blob.assign(p, p + n);
      found = true;
    } else if (rc != SQLITE_DONE) {
      impl_->fail("cannot read '" + key + "'");
    }
  }
  // Decoding (checksum included) runs outside the lock so threads overlap there.
  std::optional<FeatureSet> f;
  if (found) {
    f = decodeFeatures(blob);
    if (!f) ++impl_->corrupt;
  }
  ++(f ? impl_->hits : impl_->misses);
  return f;
}

void FeatureCache::store(const std::string& key, const FeatureSet& features) {
  const std::vector<std::uint8_t> blob = encodeFeatures(features);
  const std::int64_t now = static_cast<std::int64_t>(std::time(nullptr));
  std::lock_guard lock(impl_->mutex);
  impl_->insertRow(key, blob, now);  // autocommit: one complete entry
  ++impl_->stores;
}

void FeatureCache::store(const std::vector<std::pair<std::string, FeatureSet>>& entries) {
  if (entries.empty()) return;
  std::vector<std::vector<std::uint8_t>> blobs;
  blobs.reserve(entries.size());
  for (const auto& e : entries) blobs.push_back(encodeFeatures(e.second));
  const std::int64_t now = static_cast<std::int64_t>(std::time(nullptr));
  std::lock_guard lock(impl_->mutex);
  impl_->step(impl_->begin, "cannot start a transaction");
  try {
    for (std::size_t i = 0; i < entries.size(); ++i) impl_->insertRow(entries[i].first, blobs[i], now);
    impl_->step(impl_->commit, "cannot commit");
  } catch (...) {
    StatementUse use(impl_->rollback);
    sqlite3_step(impl_->rollback);
    throw;
  }
  impl_->stores += static_cast<std::int64_t>(entries.size());
}

FeatureCache::Stats FeatureCache::stats() const {
  return {impl_->hits.load(), impl_->misses.load(), impl_->stores.load(), impl_->corrupt.load()};
}

const std::string& FeatureCache::path() const { return impl_->path; }

std::string FeatureCache::defaultPath() {
  if (std::string p = envOrEmpty("HOMINGLAB_CACHE"); !p.empty()) return p;
  const std::string xdg = envOrEmpty("XDG_CACHE_HOME");
  // The XDG spec: a relative XDG_CACHE_HOME is invalid and ignored.
  if (!xdg.empty() && std::filesystem::path(xdg).is_absolute())
    return (std::filesystem::path(xdg) / "hominglab" / "features.sqlite").string();
  const std::string home = envOrEmpty("HOME");
  if (home.empty()) throw std::runtime_error("feature cache: no default path (set HOMINGLAB_CACHE or HOME)");
  return (std::filesystem::path(home) / ".cache" / "hominglab" / "features.sqlite").string();
}

std::string imageHash(const cv::Mat& image) {
  if (image.dims > 2) throw std::invalid_argument("imageHash: image has more than 2 dimensions");
  Fnv1a64 h;
  h.addU64(static_cast<std::uint64_t>(image.rows));
  h.addU64(static_cast<std::uint64_t>(image.cols));
  h.addU64(static_cast<std::uint64_t>(image.type()));
  const std::size_t row_bytes = static_cast<std::size_t>(image.cols) * image.elemSize();
  for (int r = 0; r < image.rows; ++r) h.add(image.ptr(r), row_bytes);  // rows: views into larger Mats work
  return h.hex();
}

std::string featureKey(const View& view, const ExtractorOptions& options) {
  // OpenCV's version is part of the key: its detectors' output may change between releases.
  std::string key = imageHash(view.image) + "|" + options.key() + "|opencv " CV_VERSION "|" + toString(view.spec.kind);
  if (view.spec.kind == ViewKind::Panorama) {
    key += " width " + std::to_string(view.spec.panorama.width);
  } else if (view.spec.kind == ViewKind::StereoStrip) {
    key += " sub-images";
    for (const PinholeIntrinsics& s : view.spec.strip.sub_images) key += " " + std::to_string(s.width);
  }
  return key;
}

FeatureSet cachedExtract(const View& view, const ExtractorOptions& options, FeatureCache* cache) {
  if (!cache) return extractFeatures(view, options);
  if (const std::string e = options.check(); !e.empty()) throw std::invalid_argument("extractor options: " + e);
  if (view.image.empty())
    throw std::invalid_argument("view '" + view.spec.name + "': no image to extract features from");
  const std::string key = featureKey(view, options);
  if (std::optional<FeatureSet> hit = cache->find(key)) return std::move(*hit);
  FeatureSet f = extractFeatures(view, options);
  cache->store(key, f);
  return f;
}

}  // namespace hl
