#include "saved_run.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "util/errors.h"
#include "eval/playback_read.h"
#include "geometry/angles.h"
#include "sim/random.h"
#include "sim/world.h"

namespace hl::gui {

namespace {

template <typename T>
T field(const nlohmann::json& j, const char* key, T fallback) {
  const auto it = j.find(key);
  return it == j.end() || it->is_null() ? fallback : it->get<T>();
}

// The world the run was made in, with the home observed as the run observed it.
void rebuildWorld(const nlohmann::json& o, PlaybackJob& job) {
  const std::string world = field<std::string>(o, "world", "");
  const auto world_seed = field<unsigned long long>(o, "world_seed", 1);
  // The settings `hominglab-cli playback` records (the GUI's runs use the defaults).
  WorldEnvironmentOptions wo;
  wo.render.supersample = field<int>(o, "supersample", 1);  // the CLI's default
  wo.robot_radius = field<double>(o, "robot_radius_m", wo.robot_radius);
  wo.noise.imu_sigma = deg2rad(field<double>(o, "imu_noise_deg", rad2deg(wo.noise.imu_sigma)));
  wo.noise.compass_sigma = deg2rad(field<double>(o, "compass_noise_deg", rad2deg(wo.noise.compass_sigma)));
  wo.noise.sonar_sigma = field<double>(o, "sonar_noise_m", wo.noise.sonar_sigma);
  const auto env = std::make_shared<WorldEnvironment>(
      makeWorld(world, world_seed),
      worldViewSpec(field<std::string>(o, "view", "strip"), field<std::string>(o, "view_size", "")), wo);
  Rng rng(hashCombine(field<unsigned long long>(o, "seed", 1), kHomeNoiseStream));
  job.home = std::make_shared<Observation>(env->observe(job.run->home, rng));
  job.environment = env;
}

void rebuildGrid(const nlohmann::json& o, const std::shared_ptr<const Dataset>& ds, PlaybackJob& job) {
  const std::filesystem::path root = field<std::string>(o, "dataset", "");
  std::error_code ec;
  if (!ds || root.empty() || !std::filesystem::equivalent(root, ds->root, ec)) return;
  int view = 0;
  for (size_t i = 0; i < ds->views.size(); ++i)
    if (ds->views[i].name == field<std::string>(o, "view", "")) view = static_cast<int>(i);
  auto env = std::make_shared<GridEnvironment>(*ds, view);
  const std::string home_id = field<std::string>(o, "home", "");
  const Snapshot* home = ds->find(home_id);
  if (!home) home = &env->nearest({job.run->home.x, job.run->home.y});
  job.home = std::make_shared<Observation>(env->observeSnapshot(*home));
  job.dataset = ds;
  job.environment = std::move(env);
}

}  // namespace

PlaybackJob loadSavedRun(const QString& dir, const std::shared_ptr<const Dataset>& open_dataset) {
  const std::filesystem::path path = dir.toStdString();
  PlaybackJob job;
  job.run = std::make_shared<PlaybackRun>(readPlaybackRun(path));
  job.options_json = readPlaybackOptionsJson(path);
  nlohmann::json o = nlohmann::json::object();
  if (!job.options_json.empty()) {
    try {
      o = nlohmann::json::parse(job.options_json);
    } catch (const nlohmann::json::exception& e) {
      throw DatasetError(path / "run.json", 0, "options", e.what());
    }
  }
  try {
    if (o.contains("world")) {
      rebuildWorld(o, job);
    } else {
      rebuildGrid(o, open_dataset, job);
    }
  } catch (const nlohmann::json::exception& e) {
    throw DatasetError(path / "run.json", 0, "options", e.what());
  }
  if (job.environment) {
    job.map = job.environment->map();
    job.sonar = job.environment->sonarConfig();
  } else {
    job.sonar = open_dataset ? open_dataset->sonar : SonarConfig::pioneer3at();
  }
  return job;
}

}  // namespace hl::gui
