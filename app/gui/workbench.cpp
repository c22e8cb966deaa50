#include "workbench.h"

#include <filesystem>

#include "eval/playback_output.h"
#include "eval/playback_read.h"
#include "homing/preset_fields.h"
#include "homing/registry.h"
#include "saved_run.h"

namespace hl::gui {

namespace {

const QString kPairSlot = QStringLiteral("match"), kMethodsSlot = QStringLiteral("methods"),
              kFieldSlot = QStringLiteral("field"), kPlaybackSlot = QStringLiteral("playback"),
              kIdfSlot = QStringLiteral("idf");

std::shared_ptr<FeatureCache> openCache(const QString& path) {
  if (path.isEmpty()) return nullptr;
  try {
    return std::make_shared<FeatureCache>(path.toStdString());
  } catch (const std::exception&) {
    return nullptr;  // a read-only home still works, only slower
  }
}

}  // namespace

Workbench::Workbench(OptionsSource options, const QString& cache_path, QObject* parent)
    : QObject(parent), options_(std::move(options)), cache_(openCache(cache_path)) {}

Workbench::~Workbench() = default;

void Workbench::setDataset(std::shared_ptr<const Dataset> dataset) {
  jobs_.cancelAll();
  dataset_ = std::move(dataset);
  home_ = current_ = cursor_ = -1;
  idf_key_.clear();
  pair_.reset();
  results_.clear();
  field_.clear();
  playback_.reset();  // the panels are cleared with the dataset
}

void Workbench::setHome(int snapshot) {
  if (snapshot == home_ && cursor_ < 0) return;
  home_ = snapshot;
  cursor_ = -1;
  jobs_.cancel(kFieldSlot);  // the old home's field
  field_.clear();
  startPairJob();
  startIdfMapJob();
}

void Workbench::startIdfMapJob() {
  if (!dataset_ || home_ < 0) return;
  const PlaybackOptions o = options_();
  // The map depends on the home, the view and the ridf section only: recomputed when one changes.
  std::string key = std::to_string(home_) + " " + o.features.view;
  for (const auto& [spec, value] : optionValues(presetFields(), o.homing, true))
    if (spec->section == "ridf") key += " " + formatOptionValue(*spec, value);
  if (key == idf_key_) return;
  idf_key_ = key;
  jobs_.cancel(kIdfSlot);  // an older home's map must not arrive after this
  if (!dataset_->grid) {
    emit idfMapUnavailable(tr("The image difference map needs a grid database."));
    return;
  }
  const int v = dataset_->viewIndex(o.features.view.empty() ? dataset_->views.front().name : o.features.view);
  if (v < 0 || dataset_->views[static_cast<size_t>(v)].kind != ViewKind::Panorama) {
    emit idfMapUnavailable(tr("The image difference map needs a panorama view."));
    return;
  }
  emit idfMapUnavailable(tr("Computing the image differences to home…"));
  jobs_.start<IdfMap>(
      kIdfSlot, tr("Image differences"),
      [ds = dataset_, h = home_, view = o.features.view, r = o.homing.ridf](const JobContext& ctx) {
        return idfMapJob(ds, h, view, r, ctx);
      },
      [this](IdfMap m) { emit idfMapReady(m); },
      [this](const QString& e) { emit idfMapUnavailable(tr("No image difference map: %1").arg(e)); });
}

void Workbench::setCurrent(int snapshot) {
  if (snapshot == current_ && cursor_ < 0) return;
  current_ = snapshot;
  cursor_ = -1;
  startPairJob();
}

void Workbench::setMethods(std::vector<std::string> methods) {
  const bool had = needsTestViews(this->methods());
  methods_ = std::move(methods);
  if (!had && needsTestViews(this->methods()) && cursor_ < 0)
    startPairJob();  // the pair was matched without did's grid neighbours
  else
    recomputeVectors();
}

std::vector<std::string> Workbench::methods() const {
  if (!methods_.empty()) return methods_;
  // None chosen: every method that can work on the matched view (the whole-image methods need
  // a panorama, and would only say so on every row).
  bool panorama = false;
  if (dataset_ && !dataset_->views.empty()) {
    const std::string view = options_().features.view;
    for (const auto& v : dataset_->views)
      if (view.empty() ? &v == &dataset_->views.front() : v.name == view) panorama = v.kind == ViewKind::Panorama;
  }
  std::vector<std::string> names;
  for (const auto& m : methodTable())
    if (panorama || !m.whole_image) names.push_back(m.name);
  return names;
}

void Workbench::recomputeMatches() {
  startIdfMapJob();  // the view may have changed
  if (cursor_ >= 0 && playback_ && playback_->environment) {
    setCursor(cursor_);
  } else {
    startPairJob();
  }
}

void Workbench::startPairJob() {
  if (!dataset_ || home_ < 0 || current_ < 0) return;
  const PlaybackOptions o = options_();
  emit pairStarted(tr("Matching %1 with %2…")
                       .arg(QString::fromStdString(dataset_->snapshots[static_cast<size_t>(home_)].id),
                            QString::fromStdString(dataset_->snapshots[static_cast<size_t>(current_)].id)));
  jobs_.cancel(kMethodsSlot);  // its input is about to change
  jobs_.start<PairJob>(
      kPairSlot, tr("Matching"),
      [ds = dataset_, h = home_, c = current_, f = o.features, r = o.homing.ridf,
       cache = cache_](const JobContext& ctx) {
        PairJob job = matchPairJob(ds, h, c, f, cache.get(), ctx);
        addRidfCurve(job, r);
        return job;
      },
      [this](PairJob job) { pairDone(std::move(job)); },
      [this](const QString& e) {
        pair_.reset();  // nothing below may recompute with the previous pair
        results_.clear();
        emit pairFailed(e);
        emit errorOccurred(tr("Cannot match"), e);
      });
}

void Workbench::pairDone(PairJob job) {
  pair_ = std::move(job);
  emit pairReady(*pair_);
  recomputeVectors();
}

void Workbench::recomputeVectors() {
  startIdfMapJob();  // the ridf section may have changed
  if (!pair_) return;
  const PlaybackOptions o = options_();
  auto input = pair_->input;
  auto truth = pair_->truth;
  jobs_.start<std::vector<MethodResult>>(
      kMethodsSlot, tr("Homing vectors"),
      [input, truth, names = methods(), homing = o.homing](const JobContext& ctx) {
        return methodsJob(*input, names, homing, truth, ctx);
      },
      [this](std::vector<MethodResult> rows) {
        results_ = std::move(rows);
        emit resultsReady(results_);
      },
      [this](const QString& e) { emit errorOccurred(tr("Cannot compute homing vectors"), e); });
}

void Workbench::computeField(const std::string& method) {
  if (!dataset_ || home_ < 0) {
    emit errorOccurred(tr("Vector field"), tr("Choose a home snapshot first."));
    return;
  }
  const std::string home = dataset_->snapshots[static_cast<size_t>(home_)].id;
  const QString title = QString::fromStdString(method + " field, home " + home);
  emit fieldStarted(QString::fromStdString(method));
  jobs_.start<std::vector<FieldRow>>(
      kFieldSlot, tr("Vector field"),
      [ds = dataset_, home, method, o = options_(), cache = cache_](const JobContext& ctx) {
        return fieldJob(ds, home, method, o, cache.get(), ctx);
      },
      [this, title](std::vector<FieldRow> rows) {
        field_ = std::move(rows);
        emit fieldReady(field_, title);
      },
      [this](const QString& e) { emit errorOccurred(tr("Cannot compute the vector field"), e); });
}

void Workbench::runPlayback(const PlaybackRequest& request) {
  jobs_.start<PlaybackJob>(
      kPlaybackSlot, tr("Playback"),
      [request, ds = dataset_, cache = cache_](const JobContext& ctx) {
        return playbackJob(request, ds, cache.get(), ctx);
      },
      [this](PlaybackJob job) {
        playback_ = std::move(job);
        cursor_ = -1;
        emit playbackReady(*playback_);
        setCursor(0);
      },
      [this](const QString& e) { emit errorOccurred(tr("Cannot run the playback"), e); });
}

void Workbench::openRun(const QString& dir) {
  jobs_.start<PlaybackJob>(
      kPlaybackSlot, tr("Opening run"), [dir, ds = dataset_](const JobContext&) { return loadSavedRun(dir, ds); },
      [this](PlaybackJob job) {
        playback_ = std::move(job);
        cursor_ = -1;
        emit playbackReady(*playback_);
        setCursor(0);
      },
      [this, dir](const QString& e) { emit errorOccurred(tr("Cannot open run %1").arg(dir), e); });
}

void Workbench::saveRun(const QString& dir) {
  if (!playback_ || !playback_->run || !playback_->environment) {
    emit errorOccurred(tr("Save run"), tr("There is no playback run to save."));
    return;
  }
  try {
    writePlaybackRun(dir.toStdString(), *playback_->run, *playback_->environment, playback_->options_json);
    emit statusMessage(tr("Saved the run to %1").arg(dir));
  } catch (const std::exception& e) {
    emit errorOccurred(tr("Cannot save the run"), QString::fromStdString(e.what()));
  }
}

void Workbench::setCursor(int step) {
  if (!playback_ || !playback_->run || playback_->run->steps.empty()) return;
  step = std::clamp(step, 0, static_cast<int>(playback_->run->steps.size()) - 1);
  const bool moved = step != cursor_;
  cursor_ = step;
  if (moved) emit cursorChanged(step);
  if (!playback_->environment) return;  // a saved run whose world or dataset is not available
  emit pairStarted(tr("Step %1: matching the view with home…").arg(step));
  jobs_.cancel(kMethodsSlot);
  auto pb = std::make_shared<PlaybackJob>(*playback_);
  jobs_.start<PairJob>(
      kPairSlot, tr("Matching step %1").arg(step),
      [pb, step, o = options_(), cache = cache_](const JobContext& ctx) {
        PairJob job = playbackStepJob(*pb, step, o.features, cache.get(), ctx);
        addRidfCurve(job, o.homing.ridf);
        return job;
      },
      [this](PairJob job) { pairDone(std::move(job)); },
      [this](const QString& e) {
        pair_.reset();
        results_.clear();
        emit pairFailed(e);
      });
}

}  // namespace hl::gui
