#include "eval/grid_field.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "eval/field_report.h"
#include "geometry/angles.h"
#include "homing/comparison.h"
#include "homing/preset_fields.h"
#include "homing/registry.h"
#include "jobs/parallel.h"
#include "pipeline/compare_pair.h"
#include "util/errors.h"
#include "util/statistics.h"

namespace hl {

namespace {

// Two positions closer than this are the same place (no direction to home is defined).
constexpr double kSamePlace = 1e-9;

// Round-trip text of a double (17 significant digits: fingerprints must see every bit).
std::string exact(double v) {
  std::ostringstream o;
  o.imbue(std::locale::classic());
  o.precision(17);
  o << v;
  return o.str();
}

struct Pair {
  const Snapshot* home = nullptr;
  const Snapshot* current = nullptr;
};

// The pair list of the header: homes in the given order, then their currents.
std::vector<Pair> pairList(const Dataset& ds, const std::vector<std::string>& homes) {
  std::set<std::string> seen;
  std::vector<Pair> pairs;
  for (const std::string& id : homes) {
    const std::vector<std::string> currents = gridFieldCurrents(ds, id);
    if (!seen.insert(id).second) throw std::invalid_argument("grid field: home '" + id + "' is given twice");
    for (const std::string& c : currents) pairs.push_back({ds.find(id), ds.find(c)});
  }
  return pairs;
}

// Pairs are computed in blocks of kTile homes x kTile currents, block after block along a
// row of kTile homes. Each view a row needs (its homes, their currents) is prepared (decoded,
// its features read or extracted and packed) by the first pair that needs it, shared by the
// others running at the same time and released after the row's last pair that uses it: a
// field of one home prepares every view once, `--home all` on n views prepares each once per
// row, ceil(n / kTile) times instead of n, and holds about kTile homes and the currents of the
// blocks being worked on.
// Waiting is safe: prepareView runs no parallelFor of ours (OpenCV's loops run in OpenCV's
// own TBB arena), so the preparing worker is never handed a pair that waits for it.
constexpr long long kTile = 16;

class PreparedViews {
 public:
  using Entry = std::shared_ptr<const PreparedView>;
  using Key = std::pair<long long, const Snapshot*>;  // row of homes, snapshot

  PreparedViews(const Dataset& ds, const FeatureOptions& o, FeatureCache* cache)
      : ds_(ds), options_(o), cache_(cache) {}

  void willUse(long long row, const Snapshot* s) { ++slots_[{row, s}].uses_left; }

  Entry get(long long row, const Snapshot* s) {
    std::shared_future<Entry> ready;
    std::promise<Entry> mine;
    bool prepare = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      Slot& slot = slots_[{row, s}];
      prepare = !slot.ready.valid();
      if (prepare) slot.ready = mine.get_future().share();
      ready = slot.ready;
    }
    if (!prepare) return ready.get();  // prepared, or being prepared by another worker
    try {
      mine.set_value(std::make_shared<const PreparedView>(prepareView(ds_, *s, options_, cache_)));
    } catch (...) {
      mine.set_exception(std::current_exception());  // every waiting pair fails the same way
    }
    return ready.get();
  }

  void done(long long row, const Snapshot* s) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = slots_.find({row, s});
    if (--it->second.uses_left == 0) slots_.erase(it);
  }

 private:
  struct Slot {
    int uses_left = 0;
    std::shared_future<Entry> ready;
  };
  const Dataset& ds_;
  const FeatureOptions& options_;
  FeatureCache* cache_;
  std::mutex mutex_;
  std::map<Key, Slot> slots_;
};

// The header line of fieldRowsCsv() (the journal stores the rows without it).
const std::string& csvHeader() {
  static const std::string header = fieldRowsCsv({});
  return header;
}

// One pair: extract and match once, run every method, one row per method.
std::vector<FieldRow> computePair(const Dataset& ds, const Pair& p, long long index, const GridFieldOptions& o,
                                  const PreparedView& home, const PreparedView& current) {
  const PairComparison compared = comparePair(ds, home, *p.home, current, *p.current, o.features, o.methods, o.homing);
  const PairMatches& m = compared.pair;
  const std::vector<MethodResult>& results = compared.results;
  const Pose& cur = *p.current->ground_truth;
  const HomingTruth truth = *compared.truth;
  std::vector<FieldRow> rows;
  for (const MethodResult& r : results) {
    FieldRow row;
    row.pair = index;
    row.home = p.home->id;
    row.current = p.current->id;
    row.cell = *p.current->cell;
    row.position = Eigen::Vector2d(cur.x, cur.y);
    row.method = r.method;
    row.status = r.vector.status;
    row.kept = m.result.kept();
    row.used = r.vector.used;
    row.truth = wrap(truth.direction + cur.heading);
    if (r.vector.ok() && r.vector.has_direction) {  // ridf: a compass, no direction
      row.direction = wrap(r.vector.direction + cur.heading);
      row.error = angularError(*row.direction, row.truth);
    }
    if (r.vector.ok() && r.vector.heading_change && r.errors && r.errors->heading_change) {
      row.heading_change = wrap(*r.vector.heading_change);
      row.compass_error = *r.errors->heading_change;
    }
    row.method_seconds = r.vector.seconds;
    row.match_seconds = m.extract_seconds + m.match_seconds;
    rows.push_back(std::move(row));
  }
  return rows;
}

// Rows of pair `index` read back from text (the journal or a fresh computation), checked
// against what that pair must hold.
std::vector<FieldRow> readPairRows(const std::string& payload, const Pair& p, long long index,
                                   const GridFieldOptions& o, const std::string& source) {
  std::vector<FieldRow> rows = parseFieldRowsCsv(csvHeader() + payload, source);
  bool ok = rows.size() == o.methods.size();
  for (size_t k = 0; ok && k < rows.size(); ++k)
    ok = rows[k].pair == index && rows[k].home == p.home->id && rows[k].current == p.current->id &&
         rows[k].method == o.methods[k];
  if (!ok)
    throw std::runtime_error(source + ": the rows of pair " + std::to_string(index) + " (" + p.home->id + " -> " +
                             p.current->id + ") do not match this run; delete the journal to start over");
  return rows;
}

}  // namespace

std::string GridFieldOptions::check() const {
  if (methods.empty()) return "methods: empty (name at least one homing method)";
  std::set<std::string> seen;
  for (const std::string& m : methods) {
    if (std::string e = checkMethodOptions(m, homing); !e.empty()) return "methods: " + e;
    if (!seen.insert(m).second) return "methods: '" + m + "' is given twice";
    if (methodInfo(m).motion == MotionKind::HeadingOnly)
      return "methods: '" + m + "' is a visual compass with no direction, so it has no vector field (see `home`)";
  }
  if (std::string e = features.check(); !e.empty()) return "features: " + e;
  if (threads < 0) return "threads: must be >= 0 (0 = all cores), got " + std::to_string(threads);
  if (shards < 1) return "shards: must be >= 1, got " + std::to_string(shards);
  if (shard < 0 || shard >= shards)
    return "shard: must be in [0, " + std::to_string(shards - 1) + "], got " + std::to_string(shard);
  return "";
}

std::vector<std::string> gridFieldSnapshots(const Dataset& ds) {
  const std::filesystem::path& file = ds.table.empty() ? ds.root : ds.table;
  if (!ds.grid)
    throw DatasetError(file, 0, "layout", "dataset has no grid layout (a vector field needs a grid database)");
  std::vector<std::string> ids;
  for (const Snapshot& s : ds.snapshots)
    if (s.cell && s.ground_truth) ids.push_back(s.id);
  if (ids.size() < 2)
    throw DatasetError(file, 0, "grid_i",
                       "a vector field needs at least two snapshots with a grid cell and ground truth, found " +
                           std::to_string(ids.size()));
  return ids;
}

std::vector<std::string> gridFieldCurrents(const Dataset& ds, const std::string& home) {
  const std::vector<std::string> cells = gridFieldSnapshots(ds);
  const Snapshot* h = ds.find(home);
  if (!h)
    throw std::invalid_argument("grid field: home '" + home + "' is not a snapshot of dataset " + ds.root.string());
  if (!h->ground_truth)
    throw std::invalid_argument("grid field: home '" + home + "' has no ground truth in dataset " + ds.root.string());
  std::vector<std::string> out;
  for (const std::string& id : cells) {
    const Pose& c = *ds.find(id)->ground_truth;
    if (id == home || std::hypot(c.x - h->ground_truth->x, c.y - h->ground_truth->y) <= kSamePlace) continue;
    out.push_back(id);
  }
  return out;
}

std::string gridFieldFingerprint(const Dataset& ds, const std::vector<std::string>& homes, const GridFieldOptions& o) {
  // What identifies the dataset without its location: a copy elsewhere resumes and merges.
  std::ostringstream f;
  f << "grid-field 2\ndataset " << ds.name << '\n' << ds.description << '\n' << ds.format << ' ' << ds.format_version;
  f << "\nviews";
  for (const ViewSpec& v : ds.views) f << ' ' << v.name;
  if (ds.grid)
    f << "\ngrid " << exact(ds.grid->origin.x()) << ' ' << exact(ds.grid->origin.y()) << ' '
      << exact(ds.grid->spacing.x()) << ' ' << exact(ds.grid->spacing.y()) << ' ' << ds.grid->nx << ' ' << ds.grid->ny;
  f << "\nsnapshots " << ds.snapshots.size() << '\n';
  for (const Snapshot& s : ds.snapshots) {
    f << s.id;
    if (s.cell) f << ' ' << s.cell->i << ',' << s.cell->j;
    if (s.ground_truth)
      f << ' ' << exact(s.ground_truth->x) << ',' << exact(s.ground_truth->y) << ',' << exact(s.ground_truth->heading);
    // The sensors the methods read, which load options can replace (--compass-from-truth).
    if (s.compass) f << " compass " << exact(*s.compass);
    if (s.imu) f << " imu " << exact(s.imu->roll) << ',' << exact(s.imu->pitch);
    if (s.view_turn != 0.0) f << " turn " << exact(s.view_turn);  // --rotate-views
    for (const ViewFiles& v : s.views) f << ' ' << v.image << ' ' << v.depth;
    f << '\n';
  }
  f << "homes";
  for (const auto& h : homes) f << ' ' << h;
  f << "\nmethods";
  for (const auto& m : o.methods) f << ' ' << methodOptionsFingerprint(m, o.homing);
  f << "\nview " << o.features.view << "\nextractor " << o.features.extractor.key() << "\nmatcher "
    << o.features.match.key() << "\nshard " << o.shard << '/' << o.shards << '\n';
  return f.str();
}

std::vector<FieldRow> computeGridField(const Dataset& ds, const std::vector<std::string>& homes,
                                       const GridFieldOptions& o, FeatureCache* cache, Journal* journal,
                                       const JobContext& ctx) {
  if (std::string e = o.check(); !e.empty()) throw std::invalid_argument("GridFieldOptions: " + e);
  if (homes.empty()) throw std::invalid_argument("grid field: no home snapshot given");
  viewIndex(ds, o.features.view);  // an unknown view fails here, before any work
  const std::vector<Pair> pairs = pairList(ds, homes);
  std::vector<long long> mine;  // this shard's pairs
  for (long long k = 0; k < static_cast<long long>(pairs.size()); ++k)
    if (k % o.shards == o.shard) mine.push_back(k);

  std::vector<std::vector<FieldRow>> rows(mine.size());
  std::vector<size_t> todo;  // slots in `mine` still to compute
  const std::string journal_name = journal ? journal->path().string() : std::string("journal");
  const std::map<long long, std::string> done = journal ? journal->done() : std::map<long long, std::string>{};
  for (size_t s = 0; s < mine.size(); ++s) {
    const auto it = done.find(mine[s]);
    if (it == done.end()) {
      todo.push_back(s);
      continue;
    }
    rows[s] = readPairRows(it->second, pairs[static_cast<size_t>(mine[s])], mine[s], o, journal_name);
  }

  // Row and block of each pair, from its home's and current's positions in the dataset.
  const auto position = [&](const Snapshot* s) { return static_cast<long long>(s - ds.snapshots.data()); };
  const auto row = [&](size_t s) { return position(pairs[static_cast<size_t>(mine[s])].home) / kTile; };
  const auto block = [&](size_t s) {
    return std::make_pair(row(s), position(pairs[static_cast<size_t>(mine[s])].current) / kTile);
  };
  std::stable_sort(todo.begin(), todo.end(), [&](size_t a, size_t b) { return block(a) < block(b); });
  PreparedViews prepared(ds, o.features, cache);
  for (size_t s : todo) {
    prepared.willUse(row(s), pairs[static_cast<size_t>(mine[s])].home);
    prepared.willUse(row(s), pairs[static_cast<size_t>(mine[s])].current);
  }
  std::mutex progress_mutex;
  size_t finished = mine.size() - todo.size();
  if (!mine.empty()) ctx.report(static_cast<double>(finished) / static_cast<double>(mine.size()), "pairs");
  parallelFor(static_cast<int>(todo.size()), o.threads, [&](int t) {
    if (ctx.cancelled()) return;
    const size_t s = todo[static_cast<size_t>(t)];
    const long long k = mine[s];
    const Pair& p = pairs[static_cast<size_t>(k)];
    // Every row goes through its CSV text, so that a fresh, a resumed and a merged run hold
    // bit-identical values.
    const long long b = row(s);
    const std::string csv =
        fieldRowsCsv(computePair(ds, p, k, o, *prepared.get(b, p.home), *prepared.get(b, p.current)));
    prepared.done(b, p.home);
    prepared.done(b, p.current);
    const std::string payload = csv.substr(csvHeader().size());
    rows[s] = readPairRows(payload, p, k, o, "grid field");
    if (journal) journal->record(k, payload);
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++finished;
    ctx.report(static_cast<double>(finished) / static_cast<double>(mine.size()), "pairs");
  });
  ctx.throwIfCancelled();

  std::vector<FieldRow> out;
  for (auto& r : rows) std::move(r.begin(), r.end(), std::back_inserter(out));
  return out;
}

}  // namespace hl
