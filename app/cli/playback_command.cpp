// hominglab-cli playback (--world NAME | DATASET) --home POSE|ID --start POSE|ID --method NAME --out DIR:
// one playback (core/playback), written as trajectory.csv, run.json and track.svg.
#include <memory>
#include <ostream>

#include "commands.h"
#include "dataset/load.h"
#include "eval/playback_output.h"
#include "eval/playback_request.h"
#include "feature_flags.h"
#include "geometry/angles.h"
#include "homing/preset.h"
#include "homing/preset_fields.h"
#include "hominglab/version.h"
#include "jobs/parallel.h"
#include "parse.h"
#include "playback/playback.h"
#include "playback/playback_option_table.h"
#include "snapshot_lookup.h"
#include "util/number_format.h"
#include "util/output_path.h"

namespace hl::cli {

namespace {

// "x,y[,heading_deg[,roll_deg[,pitch_deg]]]" in metres and degrees.
Pose parsePose(const std::string& text, const std::string& option) {
  const auto v = parseNumbers(text, option, 2, 5);
  Pose p;
  p.x = v[0];
  p.y = v[1];
  if (v.size() > 2) p.heading = wrap(deg2rad(v[2]));
  if (v.size() > 3) p.tilt.roll = deg2rad(v[3]);
  if (v.size() > 4) p.tilt.pitch = deg2rad(v[4]);
  return p;
}

bool looksLikePose(const std::string& text) {
  try {
    parseNumbers(text, "", 2, 5);
    return true;
  } catch (const CLI::ValidationError&) {
    return false;
  }
}

// A snapshot id of the dataset, else a pose; an error naming the option if neither.
Pose datasetPose(const Dataset& ds, const std::string& text, const std::string& option) {
  if (const Snapshot* s = ds.find(text)) {
    if (!s->ground_truth)
      throw std::invalid_argument(option + ": snapshot '" + text + "' of dataset " + ds.root.string() +
                                  " has no ground-truth pose");
    return *s->ground_truth;
  }
  if (looksLikePose(text)) return parsePose(text, option);
  findSnapshot(ds, text, option);  // throws, listing some ids
  return {};
}

}  // namespace

int runPlayback(const std::vector<std::string>& args, Io io) {
  CLI::App app{
      "One playback, step by step: observe, match against the home view, compute the homing\n"
      "vector, move, repeat. In a synthetic world (--world) each view is rendered at the true pose, with\n"
      "odometry and motion noise and collisions against the scene; on a grid database (DATASET) the robot\n"
      "sees the image nearest to its simulated position. Writes trajectory.csv, run.json and track.svg\n"
      "to --out and prints the final homing error, steps, path length, collisions and stop reason."};
  app.name(args.empty() ? "playback" : args[0]);
  std::string dataset, dataset_opt, world_name, home_text, start_text, preset, out, view_size;
  uint64_t world_seed = 1;
  bool json = false;
  PlaybackOptions po;
  WorldEnvironmentOptions wo = PlaybackRequest{}.world_options;  // supersample 1: playback renders often
  LoadFlags load;
  FeatureFlags features;
  auto* pos = app.add_option("DATASET", dataset, "grid database folder (or --dataset)");
  auto* ds_opt = app.add_option("--dataset", dataset_opt, "grid database folder");
  auto* world_opt =
      app.add_option("--world", world_name, "synthetic world: lab, clutter, clutter-lab, field or room-grid")
          ->check(CLI::IsMember(worldNames()));
  world_opt->excludes(pos)->excludes(ds_opt);
  ds_opt->excludes(pos);
  app.add_option("--home", home_text,
                 "home: a pose x,y[,heading_deg[,roll_deg[,pitch_deg]]] in a world, a snapshot id in a dataset")
      ->required();
  app.add_option("--start", start_text, "start: a pose x,y[,heading_deg[,roll_deg[,pitch_deg]]], or a snapshot id")
      ->required();
  app.add_option("--preset", preset, presetHelp());
  app.add_option("--out,-o", out, "output folder (created if needed)")->required();
  app.add_flag("--json", json, "print the run's JSON summary instead of the text summary");
  app.add_option("--world-seed", world_seed, "seed of the world's textures")->capture_default_str();
  app.add_option(
      "--view-size", view_size,
      "world: rendered size WxH (strip: each of the 5 sub-images, default 160x120; pano 360x75; rgbd 320x240)");
  addLoadOptions(app, load);
  addFeatureOptions(
      app, features, true,
      "world: the rendered view, strip (default), pano or rgbd; dataset: a view by name (default: the first)");
  features.flags.add(app, playbackOptionTable(), po);
  features.flags.add(app, worldEnvironmentOptionTable(), wo);
  features.flags.add(app, presetFields(), po.homing, /*dedicated=*/false);
  if (auto rc = parseArgs(app, args, io)) return *rc;
  try {
    if (!preset.empty()) applyNamedPreset(preset, po.homing);
    features.flags.apply();  // over the preset
    po.features = features.options();
    const ThreadBudget budget(wo.render.threads);
    PlaybackRequest r;
    r.options = po;
    r.preset = preset;
    r.home_text = home_text;
    r.start_text = start_text;
    if (std::string e = po.check(); !e.empty()) throw std::invalid_argument(e);
    const std::string ds_path = dataset_opt.empty() ? dataset : dataset_opt;
    if (world_name.empty() && ds_path.empty()) throw CLI::ValidationError("--world or DATASET (--dataset) is required");
    std::shared_ptr<const Dataset> ds;
    if (!world_name.empty()) {
      if (const LoadOptions lo = load.options(); !lo.format.empty() && lo.format != "auto")
        throw CLI::ValidationError("--format", "applies to datasets only");
      r.world = world_name;
      r.world_seed = world_seed;
      r.view = features.view.empty() ? "strip" : features.view;
      r.view_size = view_size;
      r.world_options = wo;
      r.home = parsePose(home_text, "--home");
      r.start = parsePose(start_text, "--start");
    } else {
      if (!view_size.empty()) throw CLI::ValidationError("--view-size", "applies to --world only");
      ds = std::make_shared<const Dataset>(load.load(ds_path, io));
      refuseOutputInside("--out", out, ds->root);
      r.home_id = findSnapshot(*ds, home_text, "--home").id;
      r.start = datasetPose(*ds, start_text, "--start");
    }
    PlaybackSetup setup;
    try {
      setup = setUpPlayback(r, ds);
    } catch (const PlaybackRequestError& e) {
      throw CLI::ValidationError("--" + std::string(e.field == "view_size" ? "view-size" : e.field), e.what_only);
    }

    auto cache = openCache(features);
    const JobContext ctx(io.cancel, nullptr);
    const PlaybackRun run =
        runPlayback(*setup.environment, setup.home, setup.home_pose, r.start, r.options, cache.get(), ctx);
    ctx.throwIfCancelled();
    const std::string options = playbackRequestJson(r, setup, std::string("hominglab-cli ") + kVersion);
    writePlaybackRun(out, run, *setup.environment, options);

    if (json) {
      io.out << playbackJson(run, options);
      return kExitOk;
    }
    double total = 0;
    for (const auto& s : run.steps) total += s.seconds;
    const Pose& home = setup.home_pose;
    const double start_error = std::hypot(r.start.x - home.x, r.start.y - home.y);
    io.out << "playback " << r.options.method << " in " << run.environment << ": " << outcomeText(run) << " after "
           << run.steps.size() << " steps\n"
           << "  final error " << formatFixed(run.final_error, 3) << " m (start " << formatFixed(start_error, 3)
           << " m), path " << formatFixed(run.path_length, 3) << " m, collisions " << run.collisions << "\n"
           << "  time " << formatFixed(total, 2) << " s (initial matching " << formatFixed(run.initial_seconds * 1e3, 0)
           << " ms)\n"
           << "  wrote " << (std::filesystem::path(out) / "trajectory.csv").string() << ", run.json, track.svg\n";
    return kExitOk;
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
