// hominglab-cli playback (--world NAME | DATASET) --home POSE|ID --start POSE|ID --method NAME --out DIR:
// one closed-loop homing run (core/playback), written as trajectory.csv, run.json and track.svg.
#include <iomanip>
#include <memory>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "dataset/load.h"
#include "eval/playback_output.h"
#include "feature_flags.h"
#include "geometry/angles.h"
#include "homing/preset.h"
#include "homing/preset_fields.h"
#include "homing/registry.h"
#include "hominglab/version.h"
#include "parse.h"
#include "playback/environment.h"
#include "playback/playback.h"
#include "playback/playback_option_table.h"
#include "sim/views.h"
#include "snapshot_lookup.h"
#include "util/csv.h"

namespace hl::cli {

namespace {

// The home's sensor noise comes from its own stream, so that it is not the same draw as
// the first view's (runPlayback seeds its Rng with the seed itself).
constexpr uint64_t kHomeNoiseStream = 0x686f6d65;  // "home"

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

// Small defaults: a step renders a view, extracts and matches it (about 0.2 s for the strip).
std::string defaultViewSize(const std::string& kind) {
  return kind == "pano" ? "360x75" : kind == "rgbd" ? "320x240" : "160x120";
}

ViewSpec worldView(const std::string& kind, const std::string& size) {
  const auto [w, h] = parseSize(size, "--view-size");
  if (kind == "strip") return simStripSpec(w, h);
  if (kind == "pano") return simPanoramaSpec(w, h);
  if (kind == "rgbd") return simRgbdSpec(w, h);
  throw CLI::ValidationError("--view", "unknown view '" + kind + "' for a world (strip, pano, rgbd)");
}

nlohmann::ordered_json poseJson(const Pose& p) {
  return {{"x_m", p.x},
          {"y_m", p.y},
          {"heading_deg", rad2deg(p.heading)},
          {"roll_deg", rad2deg(p.tilt.roll)},
          {"pitch_deg", rad2deg(p.tilt.pitch)}};
}

std::string fixed(double v, int decimals) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(decimals) << v;
  return o.str();
}

void checkFree(const WorldEnvironment& env, const Pose& p, const std::string& option) {
  if (env.blocked({p.x, p.y}))
    throw CLI::ValidationError(option, "(" + fixed(p.x, 3) + ", " + fixed(p.y, 3) + ") is inside an obstacle of " +
                                           env.describe() + " (robot radius " + fixed(env.options().robot_radius, 2) +
                                           " m)");
}

}  // namespace

int runPlayback(const std::vector<std::string>& args, Io io) {
  CLI::App app{
      "One closed-loop homing run, step by step: observe, match against the home view, compute the homing\n"
      "vector, move, repeat. In a synthetic world (--world) each view is rendered at the true pose, with\n"
      "odometry and motion noise and collisions against the scene; on a grid database (DATASET) the robot\n"
      "sees the image nearest to its simulated position. Writes trajectory.csv, run.json and track.svg\n"
      "to --out and prints the final homing error, steps, path length, collisions and stop reason."};
  app.name(args.empty() ? "playback" : args[0]);
  std::string dataset, dataset_opt, world_name, home_text, start_text, preset, out, view_size;
  uint64_t world_seed = 1;
  int supersample = 1, threads = 0;
  bool json = false;
  double imu_noise_deg = 0, compass_noise_deg = 0, sonar_noise = 0;
  PlaybackOptions po;
  WorldEnvironmentOptions wo;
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
  app.add_option("--imu-noise", imu_noise_deg, "world: IMU roll/pitch noise std, degrees")->capture_default_str();
  app.add_option("--compass-noise", compass_noise_deg, "world: compass noise std, degrees")->capture_default_str();
  app.add_option("--sonar-noise", sonar_noise, "world: sonar noise std, m")->capture_default_str();
  app.add_option(
      "--view-size", view_size,
      "world: rendered size WxH (strip: each of the 5 sub-images, default 160x120; pano 360x75; rgbd 320x240)");
  app.add_option("--robot-radius", wo.robot_radius, "world: m, the robot's disc for collisions")->capture_default_str();
  app.add_option("--supersample", supersample, "world: antialiasing, NxN samples per pixel")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  app.add_option("--threads", threads, "world: render threads (0 = all cores); results do not depend on it")
      ->capture_default_str();
  addLoadOptions(app, load);
  addFeatureOptions(
      app, features, true,
      "world: the rendered view, strip (default), pano or rgbd; dataset: a view by name (default: the first)");
  features.flags.add(app, playbackOptionTable(), po);
  features.flags.add(app, presetFields(), po.homing, /*dedicated=*/false);
  if (auto rc = parseArgs(app, args, io)) return *rc;
  try {
    if (!preset.empty()) applyNamedPreset(preset, po.homing);
    features.flags.apply();
    po.features = features.options();
    if (std::string e = po.check(); !e.empty()) throw std::invalid_argument(e);
    const JobContext ctx(io.cancel, nullptr);
    const std::string ds_path = dataset_opt.empty() ? dataset : dataset_opt;
    if (world_name.empty() && ds_path.empty()) throw CLI::ValidationError("--world or DATASET (--dataset) is required");

    std::unique_ptr<Environment> env;
    std::unique_ptr<Dataset> ds;
    Observation home;
    Pose home_pose, start;
    nlohmann::ordered_json where;
    if (!world_name.empty()) {
      if (!load.format.empty() && load.format != "auto")
        throw CLI::ValidationError("--format", "applies to datasets only");
      const std::string kind = features.view.empty() ? "strip" : features.view;
      wo.noise.imu_sigma = deg2rad(imu_noise_deg);
      wo.noise.compass_sigma = deg2rad(compass_noise_deg);
      wo.noise.sonar_sigma = sonar_noise;
      wo.render.supersample = supersample;
      wo.render.threads = threads;
      if (std::string e = wo.check(); !e.empty()) throw std::invalid_argument(e);
      const std::string size = view_size.empty() ? defaultViewSize(kind) : view_size;
      const ViewSpec spec = worldView(kind, size);
      auto w = std::make_unique<WorldEnvironment>(makeWorld(world_name, world_seed), spec, wo);
      home_pose = parsePose(home_text, "--home");
      start = parsePose(start_text, "--start");
      checkFree(*w, home_pose, "--home");
      checkFree(*w, start, "--start");
      Rng home_rng(hashCombine(po.seed, kHomeNoiseStream));
      home = w->observe(home_pose, home_rng);
      where = {{"world", world_name},
               {"world_seed", world_seed},
               {"view", kind},
               {"view_size", size},
               {"supersample", supersample},
               {"robot_radius_m", wo.robot_radius},
               {"imu_noise_deg", imu_noise_deg},
               {"compass_noise_deg", compass_noise_deg},
               {"sonar_noise_m", sonar_noise}};
      env = std::move(w);
    } else {
      if (!view_size.empty()) throw CLI::ValidationError("--view-size", "applies to --world only");
      ds = std::make_unique<Dataset>(loadDataset(ds_path, load.options()));
      const int view = viewIndex(*ds, features.view);
      auto g = std::make_unique<GridEnvironment>(*ds, view);
      const Snapshot& h = findSnapshot(*ds, home_text, "--home");
      if (!h.ground_truth) throw std::invalid_argument("--home: snapshot '" + home_text + "' has no ground-truth pose");
      home_pose = *h.ground_truth;
      start = datasetPose(*ds, start_text, "--start");
      if (!g->extent().contains(Eigen::Vector2d(start.x, start.y)))
        throw CLI::ValidationError("--start", "(" + fixed(start.x, 3) + ", " + fixed(start.y, 3) +
                                                  ") is outside the grid of " + g->describe());
      home = g->observeSnapshot(h);
      where = {{"dataset", ds->root.string()}, {"view", ds->views[static_cast<size_t>(view)].name}};
      env = std::move(g);
    }

    auto cache = openCache(features);
    const PlaybackRun run = runPlayback(*env, home, home_pose, start, po, cache.get(), ctx);
    ctx.throwIfCancelled();

    nlohmann::ordered_json opts{
        {"program", std::string("hominglab-cli ") + kVersion},
        {"method", po.method},
        {"preset", preset},
        {"home", home_text},
        {"start", start_text},
        {"home_pose", poseJson(home_pose)},
        {"start_pose", poseJson(start)},
        {"seed", po.seed},
        {"max_steps", po.max_steps},
        {"max_failures", po.max_failures},
        {"step_length_m", po.step_length},
        {"min_step_m", po.min_step},
        {"max_step_m", po.max_step},
        {"sonar_step_m", po.sonar_step},
        {"relative_stop", po.relative_stop},
        {"reach_radius", po.reach_radius},
        {"track", po.track},
        {"stop_on_collision", po.stop_on_collision},
        {"turn_noise", po.motion.turn_sigma},
        {"turn_bias_deg", *parseNumber(optionText(playbackOptionTable(), po, "motion.turn_bias_deg"))},
        {"drive_noise", po.motion.drive_sigma},
        {"extractor", features.extractor.key()},
        {"matcher", features.match.key()}};
    for (auto& [k, v] : where.items()) opts[k] = v;
    writePlaybackRun(out, run, *env, opts.dump());

    if (json) {
      io.out << playbackJson(run, opts.dump());
      return kExitOk;
    }
    double total = 0;
    for (const auto& s : run.steps) total += s.seconds;
    const double start_error = std::hypot(start.x - home_pose.x, start.y - home_pose.y);
    io.out << "playback " << po.method << " in " << run.environment << ": " << outcomeText(run) << " after "
           << run.steps.size() << " steps\n"
           << "  final error " << fixed(run.final_error, 3) << " m (start " << fixed(start_error, 3) << " m), path "
           << fixed(run.path_length, 3) << " m, collisions " << run.collisions << "\n"
           << "  time " << fixed(total, 2) << " s (initial matching " << fixed(run.initial_seconds * 1e3, 0) << " ms)\n"
           << "  wrote " << (std::filesystem::path(out) / "trajectory.csv").string() << ", run.json, track.svg\n";
    return kExitOk;
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
