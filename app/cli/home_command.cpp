// hominglab-cli home DATASET --home ID --current ID --method NAME|all: match the pair's
// views, run the methods, and print each homing vector with its errors against ground truth.
#include <algorithm>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "dataset/load.h"
#include "feature_flags.h"
#include "geometry/angles.h"
#include "homing/comparison.h"
#include "homing/preset.h"
#include "homing/preset_fields.h"
#include "homing/registry.h"
#include "hominglab/version.h"
#include "parse.h"
#include "pipeline/compare_pair.h"
#include "pipeline/pair_matching.h"
#include "snapshot_lookup.h"
#include "util/number_format.h"

namespace hl::cli {

namespace {

std::string fixed(std::optional<double> v, int precision, double scale = 1.0) {
  return v ? formatFixed(*v * scale, precision) : "-";
}

void printTable(const std::vector<MethodResult>& rows, bool truth, std::ostream& o) {
  o << std::left << std::setw(16) << "method" << std::setw(17) << "status" << std::right << std::setw(6) << "used"
    << std::setw(10) << "dir_deg" << std::setw(10) << "dist_m" << std::setw(10) << "head_deg" << std::setw(10)
    << "time_ms";
  if (truth) o << std::setw(12) << "err_dir_deg" << std::setw(13) << "err_head_deg" << std::setw(12) << "err_dist_m";
  o << "\n";
  const double deg = rad2deg(1.0);
  for (const auto& r : rows) {
    const HomingVector& v = r.vector;
    o << std::left << std::setw(16) << r.method << std::setw(17) << toString(v.status) << std::right << std::setw(6)
      << v.used << std::setw(10) << fixed(v.ok() ? std::optional(v.direction) : std::nullopt, 1, deg) << std::setw(10)
      << fixed(v.distance, 3) << std::setw(10) << fixed(v.heading_change, 1, deg) << std::setw(10)
      << fixed(v.seconds, 2, 1000.0);
    if (truth) {
      const auto& e = r.errors;
      o << std::setw(12) << fixed(e ? e->direction : std::nullopt, 1, deg) << std::setw(13)
        << fixed(e ? e->heading_change : std::nullopt, 1, deg) << std::setw(12)
        << fixed(e ? e->distance : std::nullopt, 3);
    }
    if (!v.ok()) o << "  " << v.reason;
    o << "\n";
  }
}

nlohmann::json optionalJson(std::optional<double> v, double scale = 1.0) {
  return v ? nlohmann::json(*v * scale) : nlohmann::json(nullptr);
}

nlohmann::json toJson(const MethodResult& r) {
  const double deg = rad2deg(1.0);
  const HomingVector& v = r.vector;
  nlohmann::json j{{"method", r.method},
                   {"status", toString(v.status)},
                   {"reason", v.reason},
                   {"used", v.used},
                   {"direction_deg", v.ok() ? nlohmann::json(v.direction * deg) : nlohmann::json(nullptr)},
                   {"distance_m", optionalJson(v.distance)},
                   {"relative_distance", optionalJson(v.relative_distance)},
                   {"heading_change_deg", optionalJson(v.heading_change, deg)},
                   {"seconds", v.seconds}};
  if (r.errors) {
    j["error"] = {{"direction_deg", optionalJson(r.errors->direction, deg)},
                  {"heading_change_deg", optionalJson(r.errors->heading_change, deg)},
                  {"distance_m", optionalJson(r.errors->distance)}};
  }
  return j;
}

Dataset withTruthTilt(Dataset ds) {
  for (auto& s : ds.snapshots)
    if (s.ground_truth) s.imu = s.ground_truth->tilt;
  return ds;
}

struct ErrorSummary {
  std::vector<double> direction, heading;
  int failed = 0;
};

std::string summary(std::vector<double> v) {
  if (v.empty()) return "-";
  std::sort(v.begin(), v.end());
  double mean = 0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  const double median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << rad2deg(median) << " / " << rad2deg(mean) << " / " << rad2deg(v.back());
  return o.str();
}

int allPairs(const Dataset& ds, const std::vector<std::string>& names, const HomingOptions& options,
             const FeatureFlags& features, bool json, Io io) {
  std::vector<const Snapshot*> snaps;
  for (const auto& s : ds.snapshots)
    if (s.ground_truth) snaps.push_back(&s);
  if (snaps.size() < 2)
    throw std::invalid_argument("--all-pairs: dataset " + ds.root.string() +
                                " has fewer than two snapshots with ground truth");
  auto cache = openCache(features);
  std::map<std::string, ErrorSummary> sums;
  nlohmann::json rows = nlohmann::json::array();
  if (!json)
    io.out << std::left << std::setw(10) << "home" << std::setw(10) << "current" << std::setw(16) << "method"
           << std::right << std::setw(7) << "kept" << std::setw(6) << "used" << std::setw(10) << "true_dir"
           << std::setw(10) << "err_dir" << std::setw(11) << "true_head" << std::setw(10) << "err_head"
           << "\n";
  for (const Snapshot* h : snaps)
    for (const Snapshot* c : snaps) {
      if (h == c) continue;
      if (io.cancel && io.cancel->load()) throw Cancelled();
      const PairComparison compared = comparePair(ds, *h, *c, features.options(), cache.get(), names, options);
      const PairMatches& pair = compared.pair;
      const HomingTruth& truth = *compared.truth;  // every snapshot here has ground truth
      for (const auto& r : compared.results) {
        ErrorSummary& s = sums[r.method];
        if (!r.errors) ++s.failed;
        if (r.errors && r.errors->direction) s.direction.push_back(*r.errors->direction);
        if (r.errors && r.errors->heading_change) s.heading.push_back(*r.errors->heading_change);
        nlohmann::json j = toJson(r);
        j["home"] = h->id;
        j["current"] = c->id;
        j["kept"] = pair.result.kept();
        j["truth"] = {{"direction_deg", rad2deg(truth.direction)},
                      {"distance_m", truth.distance},
                      {"heading_change_deg", rad2deg(truth.heading_change)}};
        if (json) {
          rows.push_back(std::move(j));
          continue;
        }
        const auto& e = r.errors;
        io.out << std::left << std::setw(10) << h->id << std::setw(10) << c->id << std::setw(16) << r.method
               << std::right << std::setw(7) << pair.result.kept() << std::setw(6) << r.vector.used << std::setw(10)
               << fixed(truth.direction, 1, rad2deg(1.0)) << std::setw(10)
               << fixed(e ? e->direction : std::nullopt, 1, rad2deg(1.0)) << std::setw(11)
               << fixed(truth.heading_change, 1, rad2deg(1.0)) << std::setw(10)
               << fixed(e ? e->heading_change : std::nullopt, 1, rad2deg(1.0));
        if (!r.vector.ok()) io.out << "  " << toString(r.vector.status);
        io.out << "\n";
      }
    }
  const size_t pairs = snaps.size() * (snaps.size() - 1);
  if (json) {
    nlohmann::json j{{"program", std::string("hominglab-cli ") + kVersion},
                     {"dataset", ds.root.string()},
                     {"extractor", features.extractor.key()},
                     {"matcher", features.match.key()},
                     {"pairs", pairs},
                     {"rows", rows}};
    io.out << j.dump(1) << "\n";
    return kExitOk;
  }
  io.out << "\n" << pairs << " ordered pairs; errors in degrees as median / mean / max\n";
  io.out << std::left << std::setw(16) << "method" << std::setw(24) << "direction" << std::setw(24) << "heading change"
         << "failed\n";
  for (const auto& n : names) {
    const ErrorSummary& s = sums[n];
    io.out << std::left << std::setw(16) << n << std::setw(24) << summary(s.direction) << std::setw(24)
           << summary(s.heading) << s.failed << "\n";
  }
  return kExitOk;
}

}  // namespace

int runHome(const std::vector<std::string>& args, Io io) {
  CLI::App app{
      "Homing vectors between a home and a current snapshot: match the chosen view's features, run each method,\n"
      "and print direction (deg, current robot frame, CCW), distance, heading change, matches used, status and\n"
      "time; with ground truth for both snapshots, also the errors against it."};
  app.name(args.empty() ? "home" : args[0]);
  std::string dataset, home_id, current_id, method = "all", preset;
  bool json = false, imu_from_truth = false;
  LoadFlags load;
  FeatureFlags features;
  app.add_option("DATASET", dataset, "dataset folder")->required();
  bool all_pairs = false;
  auto* home_opt = app.add_option("--home", home_id, "id of the home snapshot");
  auto* current_opt = app.add_option("--current", current_id, "id of the current snapshot");
  auto* pairs_opt = app.add_flag("--all-pairs", all_pairs,
                                 "every ordered pair of snapshots with ground truth: one row per pair and method,\n"
                                 "then the median, mean and largest errors per method");
  pairs_opt->excludes(home_opt)->excludes(current_opt);
  app.add_option("--method", method, methodListHelp())->capture_default_str();
  app.add_option("--preset", preset, presetHelp());
  app.add_flag("--json", json, "print JSON instead of the table");
  app.add_flag("--imu-from-truth", imu_from_truth,
               "use the ground-truth roll and pitch as the IMU reading (recordings without an IMU)");
  addLoadOptions(app, load);
  HomingOptions options;
  addFeatureOptions(app, features, true);
  features.flags.add(app, presetFields(), options, /*dedicated=*/false);
  if (auto rc = parseArgs(app, args, io)) return *rc;
  try {
    if (!preset.empty()) applyNamedPreset(preset, options);
    features.flags.apply();
    const auto names = parseMethodList(method, "--method");
    for (const auto& n : names)
      if (std::string e = checkMethodOptions(n, options); !e.empty()) throw std::invalid_argument(e);
    Dataset ds = loadDataset(dataset, load.options());
    if (imu_from_truth) ds = withTruthTilt(std::move(ds));
    if (all_pairs) return allPairs(ds, names, options, features, json, io);
    if (home_id.empty() || current_id.empty())
      throw CLI::ValidationError("--home and --current (or --all-pairs) are required");
    const Snapshot& home = findSnapshot(ds, home_id, "--home");
    const Snapshot& current = findSnapshot(ds, current_id, "--current");
    auto cache = openCache(features);
    const PairComparison compared = comparePair(ds, home, current, features.options(), cache.get(), names, options);
    const PairMatches& pair = compared.pair;
    const std::vector<MethodResult>& rows = compared.results;
    const std::optional<HomingTruth>& truth = compared.truth;
    int with_depth = 0;
    for (const auto& m : pair.result.matches) with_depth += m.kept() && m.hasDepth();
    if (json) {
      nlohmann::json j{{"program", std::string("hominglab-cli ") + kVersion},
                       {"dataset", ds.root.string()},
                       {"home", home_id},
                       {"current", current_id},
                       {"view", ds.views[static_cast<size_t>(viewIndex(ds, features.view))].name},
                       {"extractor", features.extractor.key()},
                       {"matcher", features.match.key()},
                       {"preset", preset},
                       {"matches",
                        {{"home_features", pair.home.size()},
                         {"current_features", pair.current.size()},
                         {"kept", pair.result.kept()},
                         {"kept_with_depth", with_depth}}},
                       {"methods", nlohmann::json::array()}};
      if (truth)
        j["truth"] = {{"direction_deg", rad2deg(truth->direction)},
                      {"distance_m", truth->distance},
                      {"heading_change_deg", rad2deg(truth->heading_change)}};
      for (const auto& r : rows) j["methods"].push_back(toJson(r));
      io.out << j.dump(2) << "\n";
      return kExitOk;
    }
    io.out << "home " << home_id << " -> current " << current_id << ": " << pair.home.size() << " / "
           << pair.current.size() << " features, " << pair.result.kept() << " matches kept (" << with_depth
           << " with depth in both views)\n";
    if (truth)
      io.out << "truth: direction " << fixed(truth->direction, 1, rad2deg(1.0)) << " deg, distance "
             << fixed(truth->distance, 3) << " m, heading change " << fixed(truth->heading_change, 1, rad2deg(1.0))
             << " deg\n";
    printTable(rows, truth.has_value(), io.out);
    return kExitOk;
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
