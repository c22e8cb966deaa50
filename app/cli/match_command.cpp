// hominglab-cli match DATASET --home ID --current ID: features and matches of one pair, as
// JSON (every candidate with its status) and as the picture of Fang & Lyons 2018 Fig. 2.
#include <map>
#include <ostream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "dataset/image_io.h"
#include "dataset/load.h"
#include "feature_flags.h"
#include "geometry/angles.h"
#include "hominglab/version.h"
#include "parse.h"
#include "pipeline/match_drawing.h"
#include "pipeline/match_quality.h"
#include "pipeline/pair_matching.h"
#include "snapshot_lookup.h"
#include "util/atomic_file.h"
#include "util/output_path.h"

namespace hl::cli {

namespace {

nlohmann::json observationJson(const FeatureObservation& o) {
  nlohmann::json j{{"u", o.pixel.x}, {"v", o.pixel.y}};
  if (const auto b = bearingOf(o)) j["bearing_deg"] = rad2deg(*b);
  if (const auto e = elevationOf(o)) j["elevation_deg"] = rad2deg(*e);
  if (const auto p = pointOf(o)) j["point_m"] = {p->x(), p->y(), p->z()};
  return j;
}

nlohmann::json pairJson(const PairMatches& p, const std::optional<MatchGrades>& grades) {
  nlohmann::json matches = nlohmann::json::array();
  size_t kept = 0;
  for (const Match& m : p.result.matches) {
    nlohmann::json j{{"home", m.home},         {"current", m.current},       {"status", toString(m.status)},
                     {"distance", m.distance}, {"home_depth", m.home_depth}, {"current_depth", m.current_depth}};
    if (m.kept()) {
      const Correspondence& c = p.correspondences[kept];
      j["home_feature"] = observationJson(c.home);
      j["current_feature"] = observationJson(c.current);
      if (grades && grades->error[kept]) j["truth_error_deg"] = rad2deg(*grades->error[kept]);
      ++kept;
    }
    matches.push_back(std::move(j));
  }
  return matches;
}

}  // namespace

int runMatch(const std::vector<std::string>& args, Io io) {
  CLI::App app{
      "Match the features of a home and a current snapshot. Prints the counts per status; --out writes every\n"
      "candidate with its status, pixels, bearings and 3D points as JSON, --draw the home view above the\n"
      "current view with a line per match (green kept, yellow kept without depth, red geometric outlier)."};
  app.name(args.empty() ? "match" : args[0]);
  std::string dataset, home_id, current_id, out, draw;
  bool all_lines = false, json = false;
  LoadFlags load;
  FeatureFlags features;
  app.add_option("DATASET", dataset, "dataset folder")->required();
  app.add_option("--home", home_id, "id of the home snapshot")->required();
  app.add_option("--current", current_id, "id of the current snapshot")->required();
  app.add_option("--out", out, "write the matches as JSON to this file");
  app.add_option("--draw", draw, "write the picture to this PNG file");
  app.add_flag("--draw-rejected", all_lines, "also draw ratio-test and mutual-check rejects");
  app.add_flag("--json", json, "print the JSON that --out writes (every candidate) instead of the counts");
  addLoadOptions(app, load);
  addFeatureOptions(app, features, true);
  if (auto rc = parseArgs(app, args, io)) return *rc;
  try {
    features.flags.apply();
    const Dataset ds = load.load(dataset, io);
    for (const auto& [option, path] : {std::pair{"--out", out}, std::pair{"--draw", draw}}) {
      if (path.empty()) continue;
      resolveOutput(option, path, OutputUse::FileOrStream);  // before the work: refuses a folder, a socket, ...
      refuseOutputInside(option, path, ds.root);
    }
    const Snapshot& home = findSnapshot(ds, home_id, "--home");
    const Snapshot& current = findSnapshot(ds, current_id, "--current");
    auto cache = openCache(features);
    const JobContext ctx(io.cancel, {});
    ctx.throwIfCancelled();
    const PairMatches pair = matchSnapshots(ds, home, current, features.options(), cache.get());
    ctx.throwIfCancelled();  // after the work, before any output: an interruption writes nothing
    std::optional<MatchGrades> grades;
    if (home.ground_truth && current.ground_truth && pair.home_view.spec.has_depth())
      grades = gradeMatches(pair, *home.ground_truth, *current.ground_truth);

    std::map<std::string, int> counts;
    for (const Match& m : pair.result.matches) ++counts[toString(m.status)];
    if (!json) {
      io.out << "home " << home_id << ": " << pair.home.size() << " features, current " << current_id << ": "
             << pair.current.size() << " features (" << features.extractor.name << ", " << features.match.matcher
             << ")\n";
      for (const auto& [status, n] : counts) io.out << "  " << status << " " << n << "\n";
      if (grades)
        io.out << "  correct by ground truth: " << grades->correct << " of " << grades->correct + grades->wrong
               << " graded kept matches (" << grades->ungraded << " without home depth)\n";
      io.out << "  time: extract " << pair.extract_seconds * 1000 << " ms, match " << pair.match_seconds * 1000
             << " ms\n";
    }
    if (!out.empty() || json) {
      nlohmann::json j{{"program", std::string("hominglab-cli ") + kVersion},
                       {"dataset", ds.root.string()},
                       {"home", home_id},
                       {"current", current_id},
                       {"extractor", features.extractor.key()},
                       {"matcher", features.match.key()},
                       {"home_features", pair.home.size()},
                       {"current_features", pair.current.size()},
                       {"kept", pair.result.kept()},
                       {"counts", counts},
                       {"matches", pairJson(pair, grades)}};
      if (!out.empty()) writeOutput(out, jsonText(j));
      if (json) io.out << jsonText(j);
    }
    if (!draw.empty()) {
      MatchDrawing style;
      style.ratio = style.not_mutual = all_lines;
      writeOutput(draw, encodePng(drawMatches(pair, style), draw));
    }
    return kExitOk;
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
