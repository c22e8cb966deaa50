// hominglab-cli field DATASET --home ID|LIST|all --method NAME|LIST|all: the homing vector of
// every method at every cell of a grid database towards each home (eval/grid_field.h), with
// AAE and return ratio per home and method (eval/field_report.h), written as CSV + JSON and,
// with --plot, quiver plots (SVG + PNG). Finished pairs are journalled next to the CSV, so a
// killed run rerun with the same arguments resumes; --shard K/N splits a run over machines
// (`hominglab-cli merge` joins the shards' CSVs).
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <mutex>
#include <ostream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "dataset/image_io.h"
#include "dataset/load.h"
#include "dataset/native_format.h"
#include "eval/field_report.h"
#include "eval/grid_field.h"
#include "eval/journal.h"
#include "feature_flags.h"
#include "homing/preset.h"
#include "homing/preset_fields.h"
#include "homing/registry.h"
#include "parse.h"
#include "snapshot_lookup.h"

namespace hl::cli {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> homeList(const Dataset& ds, const std::string& text) {
  if (text == "all") return gridFieldSnapshots(ds);
  const auto ids = splitList(text);
  if (ids.empty()) throw CLI::ValidationError("--home", "names no snapshot");
  for (const auto& id : ids)
    if (!findSnapshot(ds, id, "--home").ground_truth)
      throw std::invalid_argument("--home: snapshot '" + id + "' of dataset " + ds.root.string() +
                                  " has no ground truth (the field's errors need it)");
  return ids;
}

std::string safeName(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return s;
}

// `path` with its extension replaced by `ext` (".json"), or `ext` appended when it has none.
fs::path withExtension(fs::path path, const std::string& ext) {
  path.replace_extension(ext);
  return path;
}

// The plot file of one home and method: --plot itself when there is one of each, else
// STEM-HOME-METHOD.svg.
fs::path plotPath(const fs::path& plot, bool single, const std::string& home, const std::string& method) {
  if (single) return plot;
  fs::path p = plot;
  p.replace_filename(plot.stem().string() + "-" + safeName(home) + "-" + safeName(method) + plot.extension().string());
  return p;
}

}  // namespace

int runField(const std::vector<std::string>& args, Io io) {
  CLI::App app{
      "Homing vector fields over a grid database: for each home snapshot, every method's homing vector at every other\n"
      "grid cell (world frame), its angular error against the true direction home, and per home and method the\n"
      "average angular error (mean, median, 90th percentile) and the return ratio (share of cells from which\n"
      "following the field reaches home). Writes the rows as CSV (--out) and the summaries as JSON next to it\n"
      "(same name, .json); prints the summary table. Finished pairs are journalled in OUT.journal: a killed run\n"
      "rerun with the same arguments resumes there; the journal is removed once the outputs are written."};
  app.name(args.empty() ? "field" : args[0]);
  std::string dataset, home_text, method = "all", preset, out = "field.csv", plot, shard_text;
  std::optional<double> rr_step, rr_radius;
  std::optional<int> rr_steps;
  int threads = 0;
  bool json = false, quiet = false, restart = false;
  LoadFlags load;
  FeatureFlags features;
  app.add_option("DATASET", dataset, "grid dataset folder")->required();
  app.add_option("--home", home_text, "home snapshot id, a comma-separated list, or all (every grid cell)")->required();
  app.add_option("--method", method, methodListHelp())->capture_default_str();
  app.add_option("--preset", preset, presetHelp());
  app.add_option("--out,-o", out, "CSV of the rows (one per home, cell and method); the JSON summary goes next to it")
      ->capture_default_str();
  app.add_option("--plot", plot,
                 "quiver plot FILE.svg (and FILE.png) per home and method; with more than one of either, named\n"
                 "FILE-HOME-METHOD.svg/.png");
  app.add_option("--threads", threads, "pairs in parallel (0 = all cores); results do not depend on it")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--shard", shard_text,
                 "K/N: compute only pairs k with k mod N = K-1 and write only their rows (no summaries or plots:\n"
                 "those need all rows; join the shards' CSVs with `hominglab-cli merge --dataset DATASET`)");
  app.add_flag("--restart", restart, "discard the journal of an earlier interrupted run instead of resuming it");
  app.add_option("--rr-step", rr_step, "return ratio: step of the simulated walk, m (default: the grid spacing)")
      ->check(CLI::PositiveNumber);
  app.add_option("--rr-radius", rr_radius,
                 "return ratio: home is reached within this distance, m (default: 1.5 spacings)")
      ->check(CLI::PositiveNumber);
  app.add_option("--rr-steps", rr_steps, "return ratio: step limit of a walk (default: 2 (nx + ny))")
      ->check(CLI::PositiveNumber);
  app.add_flag("--json", json, "print the JSON summary instead of the table");
  app.add_flag("--quiet,-q", quiet, "no progress on stderr");
  addLoadOptions(app, load);
  GridFieldOptions o;
  addFeatureOptions(app, features, true);
  features.flags.add(app, presetFields(), o.homing, /*dedicated=*/false);
  if (auto rc = parseArgs(app, args, io)) return *rc;

  std::unique_ptr<Journal> journal;
  try {
    if (!shard_text.empty()) {
      const auto [k, n] = parseShard(shard_text, "--shard");
      o.shard = k - 1;
      o.shards = n;
    }
    if (o.shards > 1 && !plot.empty())
      throw CLI::ValidationError("--plot", "a shard has only part of the rows; plot with `hominglab-cli merge --plot`");
    const fs::path out_path(out), json_path = withExtension(out, ".json");
    if (out_path.filename().empty() || out_path == json_path)
      throw CLI::ValidationError("--out", "'" + out + "' must name a file not ending in .json (e.g. field.csv)");
    const fs::path plot_path(plot);
    if (!plot.empty() && plot_path.extension() != ".svg")
      throw CLI::ValidationError("--plot", "'" + plot + "' must end in .svg (the PNG goes next to it)");
    ReturnRatioOptions rr{rr_step, rr_radius, rr_steps};
    if (std::string e = rr.check(); !e.empty()) throw std::invalid_argument("--rr-*: " + e);
    if (!preset.empty()) applyNamedPreset(preset, o.homing);
    features.flags.apply();
    o.methods = parseMethodList(method, "--method");
    o.features = features.options();
    o.threads = threads;
    if (std::string e = o.check(); !e.empty()) throw std::invalid_argument(e);

    const Dataset ds = loadDataset(dataset, load.options());
    gridFieldSnapshots(ds);  // a dataset without a grid fails here, naming it
    const std::vector<std::string> homes = homeList(ds, home_text);
    const std::string view = ds.views[static_cast<size_t>(viewIndex(ds, o.features.view))].name;
    auto cache = openCache(features);

    const fs::path journal_path = out_path.string() + ".journal";
    if (restart) fs::remove(journal_path);
    journal = std::make_unique<Journal>(journal_path, gridFieldFingerprint(ds, homes, o));
    if (journal->resumed() > 0 && !quiet)
      io.err << "field: resuming, " << journal->resumed() << " pairs already done (" << journal_path.string() << ")\n";

    const JobContext ctx(io.cancel, percentProgress("field", io.err, quiet));
    const auto misses0 = cache ? cache->stats().misses : 0;
    const std::vector<FieldRow> rows = computeGridField(ds, homes, o, cache.get(), journal.get(), ctx);
    if (!quiet) {
      io.err << "\n";
      if (cache)
        io.err << "field: " << cache->stats().misses - misses0 << " views' features extracted, the others from "
               << cache->path() << "\n";
    }

    // The options as the JSON records them: the fingerprint leaves the shard out, so that all
    // shards of one run carry the same one (merge checks it).
    GridFieldOptions whole = o;
    whole.shard = 0;
    whole.shards = 1;
    const GridLayout& g = *ds.grid;
    const double spacing = std::min(g.spacing.x(), g.spacing.y());
    nlohmann::json options{{"homes", homes},
                           {"methods", o.methods},
                           {"preset", preset},
                           {"view", view},
                           {"extractor", o.features.extractor.key()},
                           {"matcher", o.features.match.key()},
                           {"return_ratio",
                            {{"step_m", rr.step.value_or(spacing)},
                             {"radius_m", rr.radius.value_or(1.5 * spacing)},
                             {"max_steps", rr.max_steps.value_or(2 * (g.nx + g.ny))}}},
                           {"rows", rows.size()},
                           {"fingerprint", fnv1aHex(gridFieldFingerprint(ds, homes, whole))}};
    if (o.shards > 1) {
      options["shard"] = std::to_string(o.shard + 1) + "/" + std::to_string(o.shards);
      options["note"] = "summaries need all rows: join the shards with hominglab-cli merge";
    }
    const std::vector<FieldSummary> sums = o.shards > 1 ? std::vector<FieldSummary>{} : summarizeField(rows, ds, rr);
    const std::string json_text = fieldJson(sums, ds, options.dump());

    if (out_path.has_parent_path()) fs::create_directories(out_path.parent_path());
    writeFileAtomic(out_path, fieldRowsCsv(rows));
    writeFileAtomic(json_path, json_text);
    int plots = 0;
    if (!plot.empty()) {
      if (plot_path.has_parent_path()) fs::create_directories(plot_path.parent_path());
      const bool single = sums.size() == 1;
      for (const FieldSummary& s : sums) {
        const fs::path svg = plotPath(plot_path, single, s.home, s.method);
        writeFileAtomic(svg, fieldQuiverSvg(rows, ds, s.home, s.method, rr));
        writePng(withExtension(svg, ".png"), fieldQuiverImage(rows, ds, s.home, s.method, 40, rr));
        plots += 2;
      }
    }
    journal->remove();

    if (json) {
      io.out << json_text;
    } else if (o.shards > 1) {
      io.out << "shard " << o.shard + 1 << "/" << o.shards << ": " << rows.size() << " rows written to " << out
             << " (and " << json_path.string() << "); summaries need all rows: join the shards with\n"
             << "  hominglab-cli merge --dataset " << dataset << " --out DIR SHARD_CSVS...\n";
    } else {
      io.out << fieldTable(sums) << "wrote " << out << ", " << json_path.string();
      if (plots > 0) io.out << " and " << plots << " plot files";
      io.out << "\n";
    }
    return kExitOk;
  } catch (const Cancelled&) {
    io.err << "\ninterrupted: no results written; " << (journal ? journal->done().size() : 0)
           << " finished pairs are journalled in " << (journal ? journal->path().string() : out + ".journal")
           << ", rerun the same command to resume\n";
    return kExitInterrupted;
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
