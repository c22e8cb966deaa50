#include "workbench_jobs.h"

#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "dataset/load.h"
#include "geometry/angles.h"
#include "homing/registry.h"
#include "hominglab/version.h"
#include "sim/random.h"
#include "sim/views.h"
#include "sim/world.h"

namespace hl::gui {

namespace {

const Snapshot& snapshotAt(const Dataset& ds, int index, const char* role) {
  if (index < 0 || index >= static_cast<int>(ds.snapshots.size()))
    throw std::invalid_argument(std::string("no ") + role + " snapshot chosen");
  return ds.snapshots[static_cast<size_t>(index)];
}

// As `hominglab-cli playback`: no antialiasing, each step renders quickly.
constexpr int kPlaybackSupersample = 1;

std::string defaultSize(const std::string& kind) {
  // The CLI's playback defaults: small views keep a step near 0.2 s.
  return kind == "pano" ? "360x75" : kind == "rgbd" ? "320x240" : "160x120";
}

nlohmann::ordered_json poseJson(const Pose& p) {
  return {{"x_m", p.x},
          {"y_m", p.y},
          {"heading_deg", rad2deg(p.heading)},
          {"roll_deg", rad2deg(p.tilt.roll)},
          {"pitch_deg", rad2deg(p.tilt.pitch)}};
}

// The run's options as `hominglab-cli playback` records them (the keys loadSavedRun reads).
std::string optionsJson(const PlaybackRequest& r, const Dataset* ds) {
  const PlaybackOptions& o = r.options;
  nlohmann::ordered_json j{{"program", std::string("hominglab ") + kVersion},
                           {"method", o.method},
                           {"home_pose", poseJson(r.home)},
                           {"start_pose", poseJson(r.start)},
                           {"seed", o.seed},
                           {"max_steps", o.max_steps},
                           {"max_failures", o.max_failures},
                           {"step_length_m", o.step_length},
                           {"min_step_m", o.min_step},
                           {"max_step_m", o.max_step},
                           {"sonar_step_m", o.sonar_step},
                           {"relative_stop", o.relative_stop},
                           {"track", o.track},
                           {"stop_on_collision", o.stop_on_collision},
                           {"extractor", o.features.extractor.key()},
                           {"matcher", o.features.match.key()}};
  if (!r.world.empty()) {
    j["world"] = r.world;
    j["world_seed"] = r.world_seed;
    j["view"] = r.view;
    j["view_size"] = defaultSize(r.view);
    j["supersample"] = kPlaybackSupersample;
  } else {
    j["home"] = r.home_id;
    j["dataset"] = ds ? ds->root.string() : std::string();
    j["view"] = o.features.view;
  }
  return j.dump();
}

}  // namespace

ViewSpec worldViewSpec(const std::string& kind, const std::string& size) {
  const std::string text = size.empty() ? defaultSize(kind) : size;
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || x != 'x' || w <= 0 || h <= 0 || !in.eof())
    throw std::invalid_argument("view size '" + text + "': expected WxH, e.g. 160x120");
  if (kind == "strip") return simStripSpec(w, h);
  if (kind == "pano") return simPanoramaSpec(w, h);
  if (kind == "rgbd") return simRgbdSpec(w, h);
  throw std::invalid_argument("playback view: unknown kind '" + kind + "' (strip, pano, rgbd)");
}

PairJob matchPairJob(const std::shared_ptr<const Dataset>& ds, int home, int current, const FeatureOptions& options,
                     FeatureCache* cache, const JobContext& ctx) {
  if (!ds) throw std::invalid_argument("no dataset open");
  const Snapshot& h = snapshotAt(*ds, home, "home");
  const Snapshot& c = snapshotAt(*ds, current, "current");
  if (std::string e = options.check(); !e.empty()) throw std::invalid_argument(e);
  ctx.throwIfCancelled();
  PairJob job;
  job.home = home;
  job.current = current;
  job.home_snapshot = h;
  job.current_snapshot = c;
  auto pair = std::make_shared<PairMatches>(matchSnapshots(*ds, h, c, options, cache));
  ctx.throwIfCancelled();
  job.input = std::make_shared<HomingInput>(homingInput(*pair, h, c, *ds));
  job.pair = std::move(pair);
  if (h.ground_truth && c.ground_truth) job.truth = homingTruth(*c.ground_truth, *h.ground_truth);
  if (c.ground_truth) {
    job.current_heading = c.ground_truth->heading;
  } else if (c.compass) {
    job.current_heading = *c.compass;
  }
  return job;
}

std::vector<MethodResult> methodsJob(const HomingInput& input, const std::vector<std::string>& methods,
                                     const HomingOptions& options, const std::optional<HomingTruth>& truth,
                                     const JobContext& ctx) {
  for (const auto& m : methods)  // every name and option checked before anything runs
    if (std::string e = checkMethodOptions(m, options); !e.empty()) throw std::invalid_argument(e);
  std::vector<MethodResult> rows;
  for (const auto& m : methods) {
    ctx.throwIfCancelled();
    auto one = runMethods(input, {m}, options, truth);
    rows.push_back(std::move(one.front()));
  }
  return rows;
}

std::vector<FieldRow> fieldJob(const std::shared_ptr<const Dataset>& ds, const std::string& home,
                               const std::string& method, const PlaybackOptions& options, FeatureCache* cache,
                               const JobContext& ctx) {
  if (!ds) throw std::invalid_argument("no dataset open");
  GridFieldOptions o;
  o.methods = {method};
  o.homing = options.homing;
  o.features = options.features;
  return computeGridField(*ds, {home}, o, cache, nullptr, ctx);
}

PlaybackJob playbackJob(const PlaybackRequest& request, const std::shared_ptr<const Dataset>& ds, FeatureCache* cache,
                        const JobContext& ctx) {
  if (std::string e = request.options.check(); !e.empty()) throw std::invalid_argument(e);
  PlaybackOptions options = request.options;
  options.keep_tracks = true;  // tracked steps show their KLT tracks
  PlaybackJob job;
  Observation home;
  Pose home_pose;
  if (!request.world.empty()) {
    WorldEnvironmentOptions wo;
    wo.render.supersample = kPlaybackSupersample;
    auto env = std::make_shared<WorldEnvironment>(makeWorld(request.world, request.world_seed),
                                                  worldViewSpec(request.view), wo);
    job.environment = env;
    for (const auto& [pose, what] : {std::pair{request.home, "home"}, std::pair{request.start, "start"}})
      if (env->blocked({pose.x, pose.y}))
        throw std::invalid_argument(std::string(what) + " pose is inside an obstacle of " + env->describe());
    home_pose = request.home;
    Rng rng(hashCombine(request.options.seed, kHomeNoiseStream));
    home = env->observe(home_pose, rng);
  } else {
    if (!ds) throw std::invalid_argument("playback on a dataset: no dataset open");
    const Snapshot* h = ds->find(request.home_id);
    if (!h) throw std::invalid_argument("playback: no snapshot '" + request.home_id + "' in " + ds->root.string());
    if (!h->ground_truth) throw std::invalid_argument("playback: home '" + request.home_id + "' has no ground truth");
    const int view = viewIndex(*ds, request.options.features.view);
    auto env = std::make_shared<GridEnvironment>(*ds, view);
    if (!env->extent().contains(Eigen::Vector2d(request.start.x, request.start.y)))
      throw std::invalid_argument("playback: the start lies outside the grid of " + env->describe());
    home_pose = *h->ground_truth;
    home = env->observeSnapshot(*h);
    job.environment = env;
    job.dataset = ds;  // GridEnvironment keeps a reference: the dataset must outlive it
  }
  ctx.throwIfCancelled();
  job.run =
      std::make_shared<PlaybackRun>(runPlayback(*job.environment, home, home_pose, request.start, options, cache, ctx));
  job.home = std::make_shared<Observation>(std::move(home));
  job.map = job.environment->map();
  job.sonar = job.environment->sonarConfig();
  job.options_json = optionsJson(request, ds.get());
  return job;
}

PairJob playbackStepJob(const PlaybackJob& playback, int step, const FeatureOptions& options, FeatureCache* cache,
                        const JobContext& ctx) {
  if (!playback.run || !playback.environment || !playback.home) throw std::invalid_argument("no playback run");
  const auto& steps = playback.run->steps;
  if (step < 0 || step >= static_cast<int>(steps.size())) throw std::invalid_argument("playback step out of range");
  const PlaybackStep& s = steps[static_cast<size_t>(step)];
  ctx.throwIfCancelled();  // superseded while queued (a dragged timeline)
  // The view at the step's pose again (same pose, same image; sensor noise from its own stream).
  Rng rng(hashCombine(static_cast<uint64_t>(step), kHomeNoiseStream + 1));
  Observation seen = playback.environment->observe(s.pose, rng);
  ctx.throwIfCancelled();
  // A tracked step shows the KLT tracks its method saw; any other step is matched again.
  std::shared_ptr<PairMatches> pair;
  if (s.tracks.empty()) {
    pair = std::make_shared<PairMatches>(matchViews(playback.home->view, seen.view, options, cache));
  } else {
    pair = std::make_shared<PairMatches>();
    pair->home_view = playback.home->view;
    pair->current_view = seen.view;
    pair->correspondences = s.tracks;
  }
  auto input = std::make_shared<HomingInput>();
  input->matches = pair->correspondences;
  input->home_tilt = playback.home->imu;
  input->current_tilt = seen.imu;
  input->home_compass = playback.home->compass;
  input->current_compass = seen.compass;
  input->sonar = s.sonar ? s.sonar : seen.sonar;
  input->sonar_config = playback.sonar;
  input->step = step;
  PairJob job;
  job.pair = std::move(pair);
  job.input = std::move(input);
  job.truth = homingTruth(s.pose, playback.run->home);
  job.current_heading = s.pose.heading;
  job.step = step;
  job.home_snapshot.id = "home";
  job.home_snapshot.ground_truth = playback.run->home;
  job.home_snapshot.imu = playback.home->imu;
  job.current_snapshot.id = "step " + std::to_string(step);
  job.current_snapshot.ground_truth = s.pose;
  job.current_snapshot.imu = seen.imu;
  return job;
}

}  // namespace hl::gui
