#include "eval/playback_request.h"

#include <algorithm>
#include <sstream>

#include <nlohmann/json.hpp>

#include "eval/result_json.h"
#include "features/feature_option_tables.h"
#include "geometry/angles.h"
#include "homing/preset_fields.h"
#include "pipeline/pair_matching.h"
#include "playback/playback_option_table.h"
#include "sim/world.h"
#include "util/csv.h"
#include "util/errors.h"
#include "util/number_format.h"
#include "util/option_json.h"
#include "util/random.h"
#include "util/yaml_util.h"

namespace hl {

namespace {

using Json = nlohmann::ordered_json;

std::string at(const Pose& p) { return "(" + formatFixed(p.x, 3) + ", " + formatFixed(p.y, 3) + ")"; }

// Degrees as a user would have typed them: the decimal that reads back to these radians.
double degrees(double radians) { return *parseNumber(formatDegreesExact(radians)); }

std::string poseText(const Pose& p) {
  return formatNumber(p.x) + "," + formatNumber(p.y) + "," + formatDegreesExact(p.heading);
}

template <class T>
T get(const Json& j, const char* key, T fallback, const std::filesystem::path& file) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return fallback;
  try {
    return it->get<T>();
  } catch (const Json::exception&) {
    throw DatasetError(file, 0, std::string("options.") + key, "wrong type: " + it->dump());
  }
}

Pose poseFrom(const Json& j, const char* key, const std::filesystem::path& file) {
  Pose p;
  const auto it = j.find(key);
  if (it == j.end() || !it->is_object()) return p;
  p.x = get<double>(*it, "x_m", 0.0, file);
  p.y = get<double>(*it, "y_m", 0.0, file);
  p.heading = deg2rad(get<double>(*it, "heading_deg", 0.0, file));
  p.tilt.roll = deg2rad(get<double>(*it, "roll_deg", 0.0, file));
  p.tilt.pitch = deg2rad(get<double>(*it, "pitch_deg", 0.0, file));
  return p;
}

}  // namespace

std::string playbackViewSize(const std::string& kind) {
  return kind == "pano" ? "360x75" : kind == "rgbd" ? "320x240" : "160x120";
}

ViewSpec playbackViewSpec(const std::string& kind, const std::string& size) {
  const std::string text = size.empty() ? playbackViewSize(kind) : size;
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || x != 'x' || w <= 0 || h <= 0 || !in.eof())
    throw PlaybackRequestError("view_size", "'" + text + "': expected WxH, e.g. 160x120");
  if (kind == "strip") return simStripSpec(w, h);
  if (kind == "pano") return simPanoramaSpec(w, h);
  if (kind == "rgbd") return simRgbdSpec(w, h);
  throw PlaybackRequestError("view", "unknown view '" + kind + "' for a world (strip, pano, rgbd)");
}

PlaybackSetup setUpPlayback(const PlaybackRequest& r, std::shared_ptr<const Dataset> dataset) {
  if (std::string e = r.options.check(); !e.empty()) throw std::invalid_argument(e);
  PlaybackSetup s;
  if (!r.world.empty()) {
    if (std::string e = r.world_options.check(); !e.empty()) throw std::invalid_argument(e);
    const ViewSpec spec = playbackViewSpec(r.view, r.view_size);
    auto env = std::make_shared<WorldEnvironment>(makeWorld(r.world, r.world_seed), spec, r.world_options);
    for (const auto& [pose, what] : {std::pair{r.home, "home"}, std::pair{r.start, "start"}})
      if (env->blocked({pose.x, pose.y}))
        throw PlaybackRequestError(what, at(pose) + " is inside an obstacle of " + env->describe() + " (robot radius " +
                                             formatFixed(env->options().robot_radius, 2) + " m)");
    s.home_pose = r.home;
    Rng rng(hashCombine(r.options.seed, kHomeNoiseStream));
    s.home = env->observe(s.home_pose, rng);
    s.environment = std::move(env);
    return s;
  }
  if (!dataset) throw PlaybackRequestError("world", "a synthetic world or a grid database is required");
  int view = 0;
  try {
    view = viewIndex(*dataset, r.options.features.view);
  } catch (const std::invalid_argument& e) {
    throw PlaybackRequestError("view", e.what());
  }
  auto env = std::make_shared<GridEnvironment>(*dataset, view);
  const Snapshot* h = dataset->find(r.home_id);
  if (!h) throw PlaybackRequestError("home", "no snapshot '" + r.home_id + "' in " + dataset->root.string());
  if (!h->ground_truth) throw PlaybackRequestError("home", "snapshot '" + r.home_id + "' has no ground-truth pose");
  if (!env->extent().contains(Eigen::Vector2d(r.start.x, r.start.y)))
    throw PlaybackRequestError("start", at(r.start) + " is outside the grid of " + env->describe());
  s.home_pose = *h->ground_truth;
  s.home = env->observeSnapshot(*h);
  s.environment = std::move(env);
  s.dataset = std::move(dataset);
  return s;
}

std::string playbackRequestJson(const PlaybackRequest& r, const PlaybackSetup& s, const std::string& program) {
  const PlaybackOptions& o = r.options;
  const bool world = !r.world.empty();
  Json j{{"program", program},
         {"method", o.method},
         {"preset", r.preset},
         {"home", !r.home_text.empty() ? r.home_text
                  : world              ? poseText(r.home)
                                       : r.home_id},
         {"start", !r.start_text.empty() ? r.start_text : poseText(r.start)},
         {"home_pose", poseJson(s.home_pose)},
         {"start_pose", poseJson(r.start)},
         {"seed", o.seed},
         {"max_steps", o.max_steps},
         {"max_failures", o.max_failures},
         {"step_length_m", o.step_length},
         {"min_step_m", o.min_step},
         {"max_step_m", o.max_step},
         {"sonar_step_m", o.sonar_step},
         {"relative_stop", o.relative_stop},
         {"reach_radius", o.reach_radius},
         {"track", o.track},
         {"stop_on_collision", o.stop_on_collision},
         {"turn_noise", o.motion.turn_sigma},
         {"turn_bias_deg", degrees(o.motion.turn_bias_sigma)},
         {"drive_noise", o.motion.drive_sigma},
         {"extractor", o.features.extractor.key()},
         {"matcher", o.features.match.key()}};
  if (world) {
    const WorldEnvironmentOptions& w = r.world_options;
    j["world"] = r.world;
    j["world_seed"] = r.world_seed;
    j["view"] = r.view;
    j["view_size"] = r.view_size.empty() ? playbackViewSize(r.view) : r.view_size;
    j["supersample"] = w.render.supersample;
    j["robot_radius_m"] = w.robot_radius;
    j["imu_noise_deg"] = degrees(w.noise.imu_sigma);
    j["compass_noise_deg"] = degrees(w.noise.compass_sigma);
    j["sonar_noise_m"] = w.noise.sonar_sigma;
  } else {
    j["dataset"] = s.dataset ? s.dataset->root.string() : std::string();
    j["view"] = s.dataset ? s.dataset->views[static_cast<size_t>(viewIndex(*s.dataset, o.features.view))].name
                          : o.features.view;
  }
  Json all = optionsJson(optionValues(playbackOptionTable(), o));
  for (const auto& part : {optionsJson(optionValues(extractorOptionTable(), o.features.extractor)),
                           optionsJson(optionValues(matchOptionTable(), o.features.match)),
                           optionsJson(optionValues(presetFields(), o.homing))})
    for (const auto& [k, v] : part.items()) all[k] = v;
  j["all"] = std::move(all);
  return j.dump();
}

PlaybackRequest playbackRequestFromJson(const std::string& json, const std::filesystem::path& file,
                                        std::filesystem::path* dataset) {
  Json j;
  try {
    j = Json::parse(json);
  } catch (const Json::exception& e) {
    throw DatasetError(file, 0, "options", e.what());
  }
  if (!j.is_object()) throw DatasetError(file, 0, "options", "expected an object");
  PlaybackRequest r;
  PlaybackOptions& o = r.options;
  if (const auto all = j.find("all"); all != j.end()) {
    // Each table reads its own sections; a section none of them has is an error, not skipped.
    applyOptionsJson(playbackOptionTable(), *all, file, o, true);
    applyOptionsJson(extractorOptionTable(), *all, file, o.features.extractor, true);
    applyOptionsJson(matchOptionTable(), *all, file, o.features.match, true);
    applyOptionsJson(presetFields(), *all, file, o.homing, true);
    const auto sections = presetSections();
    for (const auto& [section, keys] : all->items())
      if (section != "playback" && section != "motion" && section != "extractor" && section != "match" &&
          std::find(sections.begin(), sections.end(), section) == sections.end())
        throw DatasetError(file, 0, "options.all." + section, "unknown option section");
  } else {  // runs written before "all": the flat keys
    o.method = get<std::string>(j, "method", o.method, file);
    o.seed = get<unsigned long long>(j, "seed", o.seed, file);
  }
  r.world = get<std::string>(j, "world", "", file);
  r.world_seed = get<unsigned long long>(j, "world_seed", 1, file);
  if (r.world.empty())
    o.features.view = get<std::string>(j, "view", "", file);
  else
    r.view = get<std::string>(j, "view", "strip", file);
  r.view_size = get<std::string>(j, "view_size", "", file);
  WorldEnvironmentOptions& w = r.world_options;
  w.render.supersample = get<int>(j, "supersample", 1, file);
  w.robot_radius = get<double>(j, "robot_radius_m", w.robot_radius, file);
  w.noise.imu_sigma = deg2rad(get<double>(j, "imu_noise_deg", 0.0, file));
  w.noise.compass_sigma = deg2rad(get<double>(j, "compass_noise_deg", 0.0, file));
  w.noise.sonar_sigma = get<double>(j, "sonar_noise_m", w.noise.sonar_sigma, file);
  r.preset = get<std::string>(j, "preset", "", file);
  r.home_text = get<std::string>(j, "home", "", file);
  r.start_text = get<std::string>(j, "start", "", file);
  if (r.world.empty()) r.home_id = r.home_text;
  r.home = poseFrom(j, "home_pose", file);
  r.start = poseFrom(j, "start_pose", file);
  if (dataset) *dataset = get<std::string>(j, "dataset", "", file);
  return r;
}

}  // namespace hl
