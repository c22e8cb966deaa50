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
#include "home_report.h"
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

int runHome(const std::vector<std::string>& args, Io io) {
  CLI::App app{
      "Homing vectors between a home and a current snapshot: match the chosen view's features, run each method,\n"
      "and print direction (deg, current robot frame, CCW), distance, heading change, matches used, status and\n"
      "time; with ground truth for both snapshots, also the errors against it."};
  app.name(args.empty() ? "home" : args[0]);
  std::string dataset, home_id, current_id, method = "all", preset;
  bool json = false;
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
    Dataset ds = load.load(dataset, io);
    if (all_pairs) return printAllPairs(ds, names, options, features, json, io);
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
      for (const auto& r : rows) j["methods"].push_back(methodResultJson(r));
      io.out << j.dump(2) << "\n";
      return kExitOk;
    }
    io.out << "home " << home_id << " -> current " << current_id << ": " << pair.home.size() << " / "
           << pair.current.size() << " features, " << pair.result.kept() << " matches kept (" << with_depth
           << " with depth in both views)\n";
    if (truth)
      io.out << "truth: direction " << formatFixed(rad2deg(truth->direction), 1) << " deg, distance "
             << formatFixed(truth->distance, 3) << " m, heading change "
             << formatFixed(rad2deg(truth->heading_change), 1) << " deg\n";
    printMethodTable(rows, truth.has_value(), io.out);
    return kExitOk;
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
