#include "workbench_jobs.h"

#include <stdexcept>

#include "dataset/load.h"
#include "eval/field_run.h"
#include "homing/registry.h"
#include "hominglab/version.h"
#include "pipeline/compare_pair.h"
#include "util/random.h"

namespace hl::gui {

namespace {

const Snapshot& snapshotAt(const Dataset& ds, int index, const char* role) {
  if (index < 0 || index >= static_cast<int>(ds.snapshots.size()))
    throw std::invalid_argument(std::string("no ") + role + " snapshot chosen");
  return ds.snapshots[static_cast<size_t>(index)];
}

}  // namespace

PairJob matchPairJob(const std::shared_ptr<const Dataset>& ds, int home, int current, const FeatureOptions& options,
                     FeatureCache* cache, const JobContext& ctx, bool test_views) {
  if (!ds) throw std::invalid_argument("no dataset open");
  const Snapshot& h = snapshotAt(*ds, home, "home");
  const Snapshot& c = snapshotAt(*ds, current, "current");
  ctx.throwIfCancelled();
  PairJob job;
  job.home = home;
  job.current = current;
  job.home_snapshot = h;
  job.current_snapshot = c;
  PairComparison matched = matchPair(*ds, h, c, options, cache, test_views);
  ctx.throwIfCancelled();
  job.input = std::make_shared<HomingInput>(std::move(matched.input));
  job.pair = std::make_shared<PairMatches>(std::move(matched.pair));
  job.truth = matched.truth;
  if (c.ground_truth) {
    job.current_heading = c.ground_truth->heading;
  } else if (c.compass) {
    job.current_heading = *c.compass;
  }
  return job;
}

void addRidfCurve(PairJob& job, const RidfOptions& options) {
  job.ridf.reset();
  if (!job.input || !job.input->home_panorama || !job.input->current_panorama) {
    job.ridf_note = "The rotational IDF needs two panoramas; this view is not one.";
    return;
  }
  try {
    const HolisticImage h = preparePanorama(*job.input->home_panorama, options.prep);
    const HolisticImage c = preparePanorama(*job.input->current_panorama, options.prep);
    if (h.pixels.size() != c.pixels.size()) {
      job.ridf_note = "The two panoramas differ in size.";
      return;
    }
    job.ridf = ridfCurve(h, c, options.metric);
    job.ridf_note.clear();
  } catch (const std::invalid_argument& e) {
    job.ridf_note = e.what();
  }
}

IdfMap idfMapJob(const std::shared_ptr<const Dataset>& ds, int home, const std::string& view,
                 const RidfOptions& options, const JobContext& ctx) {
  if (!ds) throw std::invalid_argument("no dataset open");
  return idfMap(*ds, snapshotAt(*ds, home, "home").id, view, options, ctx);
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
  FieldRequest r;
  r.homes = {home};
  r.options = o;
  // Journalled next to the feature cache: a field cut short (the window closed, the app
  // killed, a newer request) resumes where it stopped when it is asked for again.
  if (cache) r.journal_dir = std::filesystem::path(cache->path()).parent_path() / "fields";
  FieldRun run(*ds, r);
  return run.run(cache, ctx).rows;
}

PlaybackJob playbackJob(const PlaybackRequest& request, const std::shared_ptr<const Dataset>& ds, FeatureCache* cache,
                        const JobContext& ctx) {
  PlaybackRequest r = request;
  r.options.keep_tracks = true;  // tracked steps show their KLT tracks
  if (r.world.empty() && !ds) throw std::invalid_argument("playback on a dataset: no dataset open");
  PlaybackSetup s = setUpPlayback(r, r.world.empty() ? ds : nullptr);
  ctx.throwIfCancelled();
  PlaybackJob job;
  job.run =
      std::make_shared<PlaybackRun>(runPlayback(*s.environment, s.home, s.home_pose, r.start, r.options, cache, ctx));
  job.options_json = playbackRequestJson(r, s, std::string("hominglab ") + kVersion);
  job.dataset = s.dataset;
  job.environment = s.environment;
  job.home = std::make_shared<Observation>(std::move(s.home));
  job.map = job.environment->map();
  job.sonar = job.environment->sonarConfig();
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
  if (playback.home->view.spec.kind == ViewKind::Panorama && seen.view.spec.kind == ViewKind::Panorama) {
    input->home_panorama = playback.home->view;  // the whole-image methods and the RIDF panel
    input->current_panorama = seen.view;
  }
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
