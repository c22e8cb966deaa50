// hominglab-cli field DATASET --home ID|LIST|all --method NAME|LIST|all: the homing vector of
// every method at every cell of a grid database towards each home (eval/grid_field.h), with
// AAE and return ratio per home and method (eval/field_report.h), written as CSV + JSON and,
// with --plot, quiver plots (SVG + PNG). Finished pairs are journalled next to the CSV, so a
// killed run rerun with the same arguments resumes; --shard K/N splits a run over machines
// (`hominglab-cli merge` joins the shards' CSVs).
#include <filesystem>
#include <memory>
#include <ostream>

#include "commands.h"
#include "dataset/load.h"
#include "eval/field_option_tables.h"
#include "eval/field_report.h"
#include "eval/field_run.h"
#include "eval/grid_field.h"
#include "feature_flags.h"
#include "homing/preset.h"
#include "homing/preset_fields.h"
#include "homing/registry.h"
#include "jobs/parallel.h"
#include "parse.h"
#include "progress.h"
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
  std::string dataset, home_text, preset, out, plot;
  bool json = false, quiet = false, restart = false, catchment = false, compass = false;
  LoadFlags load;
  FeatureFlags features;
  app.add_option("DATASET", dataset, "grid dataset folder")->required();
  app.add_option("--home", home_text, "home snapshot id, a comma-separated list, or all (every grid cell)")->required();
  app.add_option("--preset", preset, presetHelp());
  app.add_option(
         "--out,-o", out,
         "CSV of the rows (one per home, cell and method), for example field.csv; the JSON summary goes next to "
         "it")
      ->required();
  app.add_option("--plot", plot,
                 "quiver plot FILE.svg (and FILE.png) per home and method; with more than one of either, named\n"
                 "FILE-HOME-METHOD.svg/.png");
  app.add_flag("--restart", restart, "discard the journal of an earlier interrupted run instead of resuming it");
  app.add_flag("--json", json, "print the JSON summary instead of the table");
  app.add_flag("--catchment", catchment,
               "also print each home's catchment area: the cells whose walk returns and their area (always in the "
               "JSON, and shaded in the plots)");
  app.add_flag("--compass-error", compass,
               "also print the compass error (psi, |estimated - true heading change|) of the methods that estimate "
               "one; the angular error columns are the home-direction error (beta). Always in the CSV and JSON");
  app.add_flag("--quiet,-q", quiet, "no progress on stderr");
  addLoadOptions(app, load);
  GridFieldOptions o;
  FieldRequest r;
  features.flags.add(app, fieldOptionTable(), o);
  features.flags.add(app, returnRatioOptionTable(), r.return_ratio);
  addFeatureOptions(app, features, true);
  features.flags.add(app, presetFields(), o.homing, /*dedicated=*/false);
  if (auto rc = parseArgs(app, args, io)) return *rc;

  std::unique_ptr<FieldRun> run;
  try {
    if (!preset.empty()) applyNamedPreset(preset, o.homing);
    features.flags.apply();
    o.features = features.options();
    r.options = o;
    r.preset = preset;
    r.out = out;
    r.plot = plot;
    r.restart = restart;

    const ThreadBudget budget(o.threads);  // ours and OpenCV's together
    const Dataset ds = load.load(dataset, io);
    gridFieldSnapshots(ds);  // a dataset without a grid fails here, naming it
    r.homes = homeList(ds, home_text);
    auto cache = openCache(features);
    run = std::make_unique<FieldRun>(ds, r);
    if (run->resumed() > 0 && !quiet)
      io.err << "field: resuming, " << run->resumed() << " pairs already done (" << run->journalPath().string()
             << ")\n";
    Progress progress("field", io, quiet);
    const FieldResult res = run->run(cache.get(), JobContext(io.cancel, progress.fn()));
    progress.done();
    if (!quiet) {
      if (cache)
        io.err << "field: " << res.extracted << " views' features extracted, the others from " << cache->path() << "\n";
    }
    if (json) {
      io.out << res.json;
    } else if (r.options.shards > 1) {
      io.out << "shard " << r.options.shard + 1 << "/" << r.options.shards << ": " << res.rows.size()
             << " rows written to " << out << " (and " << res.json_path.string()
             << "); summaries need all rows: join the shards with\n"
             << "  hominglab-cli merge --dataset " << dataset << " --out DIR SHARD_CSVS...\n";
    } else {
      io.out << fieldTable(res.summaries, catchment, compass) << "wrote " << out << ", " << res.json_path.string();
      if (res.plots > 0) io.out << " and " << res.plots << " plot files";
      io.out << "\n";
    }
    return kExitOk;
  } catch (const Cancelled&) {
    io.err << "interrupted: no results written; finished pairs are journalled in "
           << (run ? run->journalPath().string() : out + ".journal") << ", rerun the same command to resume\n";
    return kExitInterrupted;
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
