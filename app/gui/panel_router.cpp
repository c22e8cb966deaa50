#include "panel_router.h"

#include <algorithm>

#include "widgets/correspondence_view.h"
#include "widgets/dataset_panel.h"
#include "widgets/image_difference_panel.h"
#include "widgets/map_view.h"
#include "widgets/options_panel.h"
#include "widgets/playback_panel.h"
#include "widgets/results_table.h"
#include "widgets/view3d.h"
#include "workbench.h"

namespace hl::gui {

namespace {

// One colour per method, stable across pairs (the order of methodNames()).
QColor methodColour(int i) { return QColor::fromHsv((i * 67) % 360, 200, 210); }

int firstInSet(const Dataset& ds, const std::string& set) {
  for (size_t i = 0; i < ds.snapshots.size(); ++i)
    if (ds.snapshots[i].set == set) return static_cast<int>(i);
  return -1;
}

}  // namespace

PanelRouter::PanelRouter(Panels panels, Workbench* workbench, QObject* parent)
    : QObject(parent), p_(panels), workbench_(workbench) {
  connectPanels();
  connectWorkbench();
}

void PanelRouter::connectPanels() {
  Workbench* wb = workbench_;
  connect(p_.dataset, &DatasetPanel::homeChosen, wb, &Workbench::setHome);
  connect(p_.dataset, &DatasetPanel::currentChosen, wb, &Workbench::setCurrent);
  connect(p_.options, &OptionsPanel::featuresChanged, wb, &Workbench::recomputeMatches);
  connect(p_.options, &OptionsPanel::homingChanged, wb, &Workbench::recomputeVectors);
  connect(p_.results, &ResultsTable::methodSelected, this, [this](const QString& m) {
    flag_method_ = m;
    showVectors();
  });
  connect(p_.matches, &CorrespondenceView::matchSelected, p_.view3d, &View3D::selectMatch);
  connect(p_.map, &MapView::snapshotClicked, p_.dataset, &DatasetPanel::pickFromMap);
  connect(p_.playback, &PlaybackPanel::stepChanged, wb, &Workbench::setCursor);
}

void PanelRouter::connectWorkbench() {
  Workbench* wb = workbench_;
  connect(wb, &Workbench::pairStarted, this, [this](const QString& what) {
    emit statusMessage(what, 0);
    p_.results->showMessage(what);
  });
  connect(wb, &Workbench::pairReady, this, &PanelRouter::showPair);
  connect(wb, &Workbench::pairFailed, this, [this](const QString& e) {
    p_.matches->showMessage(tr("Cannot match:\n%1").arg(e));
    p_.results->clear();
    p_.results->showMessage(e);
  });
  connect(wb, &Workbench::resultsReady, this, [this] { showResults(); });
  connect(wb, &Workbench::fieldStarted, this,
          [this](const QString& m) { emit statusMessage(tr("Computing the %1 field…").arg(m), 0); });
  connect(wb, &Workbench::fieldReady, this, [this](const std::vector<FieldRow>& rows, const QString& title) {
    showDatasetOnMap();
    p_.map->setField(rows, title);
    emit statusMessage(tr("%1: %2 cells").arg(title).arg(p_.map->fieldArrowCount()), 10000);
  });
  connect(wb, &Workbench::playbackReady, this, &PanelRouter::showPlayback);
  connect(wb, &Workbench::idfMapReady, this, [this](const IdfMap& m) { p_.idf->setIdfMap(m); });
  connect(wb, &Workbench::idfMapUnavailable, this, [this](const QString& why) { p_.idf->clearIdfMap(why); });
  connect(wb, &Workbench::cursorChanged, this, &PanelRouter::showCursor);
  connect(wb, &Workbench::errorOccurred, this, &PanelRouter::errorReported);
  connect(wb, &Workbench::statusMessage, this, [this](const QString& m) { emit statusMessage(m, 10000); });
}

void PanelRouter::chooseDefaultPair(const Dataset& ds) {
  if (ds.snapshots.empty()) return;
  if (ds.snapshots.size() == 1) {  // nothing to pair: say so instead of matching a view with itself
    p_.dataset->setHome(0);
    workbench_->setHome(0);
    const QString why = tr("This dataset has one snapshot (%1): a homing pair needs a home and a second, current view.")
                            .arg(QString::fromStdString(ds.snapshots.front().id));
    p_.matches->showMessage(why);
    p_.results->showMessage(why);
    return;
  }
  int home = firstInSet(ds, "home");
  if (home < 0) home = 0;
  int current = firstInSet(ds, "current");
  if (current < 0 || current == home) current = ds.snapshots.size() > 1 ? (home == 0 ? 1 : 0) : home;
  p_.dataset->setHome(home);
  p_.dataset->setCurrent(current);
  workbench_->setHome(home);
  workbench_->setCurrent(current);
}

void PanelRouter::clearPanels(const std::shared_ptr<const Dataset>& dataset) {
  p_.results->clear();
  p_.map->setDataset(dataset);
  p_.map->clearRun();
  p_.view3d->clear();
  p_.playback->clear();  // emits nothing: there is no step to recompute
  p_.matches->setPair(nullptr);
  p_.idf->clearRidf(tr("No pair."));
  p_.idf->clearIdfMap(tr("No home."));
  if (dataset) p_.matches->showMessage(tr("Choose a home and a current snapshot."));
}

void PanelRouter::showPair(const PairJob& pair) {
  if (pair.step < 0) showDatasetOnMap();
  p_.matches->setPair(pair.pair);
  p_.matches->clearFlags();
  if (pair.ridf)
    p_.idf->setRidf(*pair.ridf);
  else
    p_.idf->clearRidf(QString::fromStdString(pair.ridf_note));
  // A playback step's view is rendered between cells: no cell to mark.
  p_.idf->setCurrentCell(pair.step < 0 ? pair.current_snapshot.cell : std::nullopt);
  if (pair.home >= 0) {
    p_.dataset->setHome(pair.home);
    p_.map->setHome(pair.home);
  }
  if (pair.current >= 0) {
    p_.dataset->setCurrent(pair.current);
    p_.map->setCurrent(pair.current);
  }
  try {
    p_.view3d->setPair(pair.pair->home_view, pair.home_snapshot, pair.pair->current_view, pair.current_snapshot);
    p_.view3d->setMatches(pair.pair->correspondences);
  } catch (const std::exception& e) {  // a view whose depth does not fit its image
    p_.view3d->clear();
    emit errorReported(tr("Cannot show the pair in 3D"), QString::fromStdString(e.what()));
  }
  emit statusMessage(tr("%1 matches (%2 home, %3 current features)")
                         .arg(pair.pair->correspondences.size())
                         .arg(pair.pair->home.keypoints.size())
                         .arg(pair.pair->current.keypoints.size()),
                     10000);
}

void PanelRouter::showResults() {
  p_.results->setResults(workbench_->results());
  const PairJob* pair = workbench_->pair();
  p_.results->showMessage(
      pair && pair->step < 0 && !pair->truth
          ? tr("No ground truth for %1 and %2: the error columns stay empty.")
                .arg(QString::fromStdString(pair->home_snapshot.id), QString::fromStdString(pair->current_snapshot.id))
          : QString());
  if (!flag_method_.isEmpty()) p_.results->selectMethod(flag_method_);
  showVectors();
  emit resultsShown();
}

void PanelRouter::showVectors() {
  // The lines take the chosen method's flags; by default the first method that succeeded.
  const std::vector<MethodResult>& rows = workbench_->results();
  const MethodResult* flagged = nullptr;
  for (const auto& r : rows)
    if (QString::fromStdString(r.method) == flag_method_) flagged = &r;
  if (!flagged)
    for (const auto& r : rows)
      if (r.vector.ok() && !flagged) flagged = &r;
  if (flagged) p_.matches->setFlags(flagged->vector.flags, QString::fromStdString(flagged->method));

  std::vector<MapVector> vectors;
  const PairJob* pair = workbench_->pair();
  // A playback step's vector is drawn at the cursor robot by the map itself.
  if (pair && pair->current_heading && pair->step < 0) {
    const auto names = workbench_->methods();
    for (const auto& r : rows) {
      if (!r.vector.ok() || !r.vector.has_direction) continue;  // ridf: a compass, no arrow
      const auto at = std::find(names.begin(), names.end(), r.method);
      vectors.push_back({QString::fromStdString(r.method), r.vector.direction + *pair->current_heading,
                         methodColour(static_cast<int>(at - names.begin())), false});
    }
    if (pair->truth && pair->truth->distance > 0)
      vectors.push_back({tr("truth"), pair->truth->direction + *pair->current_heading, Qt::black, true});
  }
  p_.map->setVectors(std::move(vectors));
}

void PanelRouter::showRunOnMap(const PlaybackJob& job) {
  p_.map->clearField();
  p_.map->setVectors({});
  p_.map->setCurrent(-1);  // the robot at the cursor is the current view
  // Only a run on the open dataset shares its frame; a world's (or another dataset's) does not.
  p_.map->setDatasetShown(job.dataset && job.dataset == workbench_->dataset());
  p_.map->setRun(job.run, job.map, job.sonar);
  std::vector<Pose> poses;
  for (const auto& s : job.run->steps) poses.push_back(s.pose);
  p_.view3d->setTrajectory(poses);
}

void PanelRouter::showDatasetOnMap() {
  if (p_.map->scene().show_dataset) return;
  p_.map->clearRun();  // a run in another frame cannot share the map, nor the 3D view
  p_.map->setDatasetShown(true);
  p_.view3d->setTrajectory({});
  p_.view3d->setRobotPose(std::nullopt);
}

void PanelRouter::showPlayback(const PlaybackJob& job) {
  showRunOnMap(job);
  p_.playback->setRun(job.run, QString::fromStdString(job.run->method + " in " + job.run->environment + " — " +
                                                      outcomeText(*job.run)));  // the workbench moves to step 0 itself
  emit raiseDocks({"playbackDock", "mapDock"});
}

void PanelRouter::showCursor(int step) {
  const PlaybackJob* job = workbench_->playback();
  if (job && job->run && p_.map->scene().run != job->run) showRunOnMap(*job);  // back from a dataset pair
  p_.map->setCursorStep(step);
  p_.playback->showStep(step);  // the workbench already shows this step
  if (job && job->run && step >= 0 && step < static_cast<int>(job->run->steps.size()))
    p_.view3d->setRobotPose(job->run->steps[static_cast<size_t>(step)].pose);
}

}  // namespace hl::gui
