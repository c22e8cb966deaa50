#include "saved_run.h"

#include <filesystem>

#include "eval/playback_read.h"
#include "eval/playback_request.h"
#include "geometry/angles.h"
#include "util/errors.h"

namespace hl::gui {

namespace {

// The world the run was made in, with the home observed as the run observed it.
void rebuildWorld(PlaybackRequest r, PlaybackJob& job) {
  r.home = r.start = job.run->home;  // the home is free space: the run was set up there
  PlaybackSetup s = setUpPlayback(r, nullptr);
  job.home = std::make_shared<Observation>(std::move(s.home));
  job.environment = std::move(s.environment);
}

void rebuildGrid(const PlaybackRequest& r, const std::filesystem::path& root, const std::shared_ptr<const Dataset>& ds,
                 PlaybackJob& job) {
  std::error_code ec;
  if (!ds || root.empty() || !std::filesystem::equivalent(root, ds->root, ec)) return;
  int view = 0;
  for (size_t i = 0; i < ds->views.size(); ++i)
    if (ds->views[i].name == r.options.features.view) view = static_cast<int>(i);
  auto env = std::make_shared<GridEnvironment>(*ds, view);
  const Snapshot* home = ds->find(r.home_id);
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
  std::filesystem::path root;
  const PlaybackRequest r =
      playbackRequestFromJson(job.options_json.empty() ? "{}" : job.options_json, path / "run.json", &root);
  if (!r.world.empty()) {
    rebuildWorld(r, job);
  } else {
    rebuildGrid(r, root, open_dataset, job);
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
