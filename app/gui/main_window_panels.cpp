// MainWindow: the docks and how the workbench's results reach them.
#include <QDockWidget>
#include <QLabel>
#include <QProgressBar>
#include <QScrollArea>
#include <QStatusBar>
#include <QToolButton>

#include "main_window.h"
#include "widgets/correspondence_view.h"
#include "widgets/dataset_panel.h"
#include "widgets/map_view.h"
#include "widgets/options_panel.h"
#include "widgets/playback_controls.h"
#include "widgets/results_table.h"
#include "widgets/sensor_panel.h"
#include "widgets/snapshot_list.h"
#include "widgets/snapshot_view.h"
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

QDockWidget* MainWindow::addDock(QWidget* widget, const QString& title, const char* name, Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(name);
  dock->setWidget(widget);
  addDockWidget(area, dock);
  return dock;
}

void MainWindow::buildDocks() {
  QDockWidget* dataset = addDock(dataset_panel_, tr("Dataset"), "datasetDock", Qt::LeftDockWidgetArea);
  auto* options_scroll = new QScrollArea;
  options_scroll->setWidget(options_panel_);
  options_scroll->setWidgetResizable(true);
  QDockWidget* options = addDock(options_scroll, tr("Options"), "optionsDock", Qt::LeftDockWidgetArea);
  tabifyDockWidget(dataset, options);
  dataset->raise();

  QDockWidget* map = addDock(map_, tr("Map"), "mapDock", Qt::RightDockWidgetArea);
  QDockWidget* view3d = addDock(view3d_, tr("3D"), "view3dDock", Qt::RightDockWidgetArea);
  QDockWidget* snapshot = addDock(view_, tr("Snapshot"), "snapshotDock", Qt::RightDockWidgetArea);
  // The sensor panel is tall (16 sonar rows): it scrolls rather than forcing the window height.
  auto* scroll = new QScrollArea;
  scroll->setWidget(sensors_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  QDockWidget* sensors = addDock(scroll, tr("Sensors"), "sensorsDock", Qt::RightDockWidgetArea);
  tabifyDockWidget(map, view3d);
  tabifyDockWidget(view3d, snapshot);
  tabifyDockWidget(snapshot, sensors);
  map->raise();

  QDockWidget* results = addDock(results_, tr("Results"), "resultsDock", Qt::BottomDockWidgetArea);
  QDockWidget* playback = addDock(playback_controls_, tr("Playback"), "playbackDock", Qt::BottomDockWidgetArea);
  tabifyDockWidget(results, playback);
  results->raise();
  resizeDocks({dataset, map}, {330, 480}, Qt::Horizontal);
  resizeDocks({results}, {230}, Qt::Vertical);
}

void MainWindow::connectWorkbench() {
  Workbench* wb = workbench_;
  connect(dataset_panel_, &DatasetPanel::homeChosen, wb, &Workbench::setHome);
  connect(dataset_panel_, &DatasetPanel::currentChosen, wb, &Workbench::setCurrent);
  connect(options_panel_, &OptionsPanel::featuresChanged, wb, &Workbench::recomputeMatches);
  connect(options_panel_, &OptionsPanel::homingChanged, wb, &Workbench::recomputeVectors);
  connect(results_, &ResultsTable::methodSelected, this, [this](const QString& m) {
    flag_method_ = m;
    showVectors();
  });
  connect(matches_, &CorrespondenceView::matchSelected, view3d_, &View3D::selectMatch);
  connect(map_, &MapView::snapshotClicked, dataset_panel_, &DatasetPanel::pickFromMap);
  connect(playback_controls_, &PlaybackControls::stepChanged, wb, &Workbench::setCursor);

  connect(wb, &Workbench::pairStarted, this, [this](const QString& what) {
    statusBar()->showMessage(what);
    results_->showMessage(what);
  });
  connect(wb, &Workbench::pairReady, this, &MainWindow::showPair);
  connect(wb, &Workbench::pairFailed, this, [this](const QString& e) {
    matches_->showMessage(tr("Cannot match:\n%1").arg(e));
    results_->clear();
    results_->showMessage(e);
  });
  connect(wb, &Workbench::resultsReady, this, [this] { showResults(); });
  connect(wb, &Workbench::fieldStarted, this,
          [this](const QString& m) { statusBar()->showMessage(tr("Computing the %1 field…").arg(m)); });
  connect(wb, &Workbench::fieldReady, this, [this](const std::vector<FieldRow>& rows, const QString& title) {
    map_->setField(rows, title);
    statusBar()->showMessage(tr("%1: %2 cells").arg(title).arg(map_->fieldArrowCount()), 10000);
  });
  connect(wb, &Workbench::playbackReady, this, &MainWindow::showPlayback);
  connect(wb, &Workbench::cursorChanged, this, [this](int step) {
    map_->setCursorStep(step);
    {
      const QSignalBlocker block(playback_controls_);  // the workbench already shows this step
      playback_controls_->setStep(step);
    }
    const PlaybackJob* pb = workbench_->playback();
    if (pb && pb->run && step >= 0 && step < static_cast<int>(pb->run->steps.size()))
      view3d_->setRobotPose(pb->run->steps[static_cast<size_t>(step)].pose);
  });
  connect(wb, &Workbench::errorOccurred, this, &MainWindow::reportError);
  connect(wb, &Workbench::statusMessage, this, [this](const QString& m) { statusBar()->showMessage(m, 10000); });

  JobRunner* jobs = &wb->jobs();
  connect(jobs, &JobRunner::progress, this, &MainWindow::jobProgress);
  connect(jobs, &JobRunner::busyChanged, this, [this](bool busy) {
    busy_->setRange(0, 0);
    cancel_->setVisible(busy);
    if (!busy) busy_->setVisible(loading_dataset_ > 0);
  });
  connect(cancel_, &QToolButton::clicked, this, [this] {
    workbench_->jobs().cancelAll();
    statusBar()->showMessage(tr("Cancelled"), 5000);
  });
}

void MainWindow::jobProgress(const QString& title, double fraction, const QString& what) {
  busy_->setVisible(true);
  if (fraction < 0) {
    busy_->setRange(0, 0);
  } else {
    busy_->setRange(0, 1000);
    busy_->setValue(static_cast<int>(fraction * 1000));
  }
  busy_->setToolTip(what.isEmpty() ? title : title + ": " + what);
}

void MainWindow::chooseDefaultPair() {
  if (!dataset_ || dataset_->snapshots.empty()) return;
  const Dataset& ds = *dataset_;
  int home = firstInSet(ds, "home");
  if (home < 0) home = 0;
  int current = firstInSet(ds, "current");
  if (current < 0 || current == home) current = ds.snapshots.size() > 1 ? (home == 0 ? 1 : 0) : home;
  dataset_panel_->setHome(home);
  dataset_panel_->setCurrent(current);
  workbench_->setHome(home);
  workbench_->setCurrent(current);
}

void MainWindow::clearPanels() {
  results_->clear();
  map_->setDataset(dataset_);
  map_->clearRun();
  view3d_->clear();
  {
    const QSignalBlocker block(playback_controls_);  // no step to show: nothing to recompute
    playback_controls_->setStepCount(0);
  }
  matches_->setPair(nullptr);
  if (dataset_) matches_->showMessage(tr("Choose a home and a current snapshot."));
}

void MainWindow::showPair(const PairJob& pair) {
  matches_->setPair(pair.pair);
  matches_->clearFlags();
  dataset_panel_->setHome(pair.home >= 0 ? pair.home : dataset_panel_->home());
  if (pair.current >= 0) {
    dataset_panel_->setCurrent(pair.current);
    map_->setCurrent(pair.current);
  }
  if (pair.home >= 0) map_->setHome(pair.home);
  try {
    view3d_->setPair(pair.pair->home_view, pair.home_snapshot, pair.pair->current_view, pair.current_snapshot);
    view3d_->setMatches(pair.pair->correspondences);
  } catch (const std::exception& e) {  // a view whose depth does not fit its image
    view3d_->clear();
    reportError(tr("Cannot show the pair in 3D"), QString::fromStdString(e.what()));
  }
  statusBar()->showMessage(tr("%1 matches (%2 home, %3 current features)")
                               .arg(pair.pair->correspondences.size())
                               .arg(pair.pair->home.keypoints.size())
                               .arg(pair.pair->current.keypoints.size()),
                           10000);
}

void MainWindow::showResults() {
  results_->setResults(workbench_->results());
  results_->showMessage({});
  if (!flag_method_.isEmpty()) results_->selectMethod(flag_method_);
  showVectors();
  emit resultsShown();
}

void MainWindow::showVectors() {
  const std::vector<MethodResult>& rows =
      workbench_->results();  // The lines take the chosen method's flags; by default the first method that succeeded.
  const MethodResult* flagged = nullptr;
  for (const auto& r : rows)
    if (QString::fromStdString(r.method) == flag_method_) flagged = &r;
  if (!flagged)
    for (const auto& r : rows)
      if (r.vector.ok() && !flagged) flagged = &r;
  if (flagged) matches_->setFlags(flagged->vector.flags, QString::fromStdString(flagged->method));

  std::vector<MapVector> vectors;
  const PairJob* pair = workbench_->pair();
  // A playback step's vector is drawn at the cursor robot by the map itself.
  if (pair && pair->current_heading && pair->step < 0) {
    const auto names = workbench_->methods();
    for (size_t i = 0; i < rows.size(); ++i) {
      if (!rows[i].vector.ok()) continue;
      const auto at = std::find(names.begin(), names.end(), rows[i].method);
      vectors.push_back({QString::fromStdString(rows[i].method), rows[i].vector.direction + *pair->current_heading,
                         methodColour(static_cast<int>(at - names.begin())), false});
    }
    if (pair->truth && pair->truth->distance > 0)
      vectors.push_back({tr("truth"), pair->truth->direction + *pair->current_heading, Qt::black, true});
  }
  map_->setVectors(std::move(vectors));
}

void MainWindow::showPlayback(const PlaybackJob& job) {
  map_->setRun(job.run, job.map, job.sonar);
  std::vector<Pose> poses;
  for (const auto& s : job.run->steps) poses.push_back(s.pose);
  view3d_->setTrajectory(poses);
  playback_controls_->setStepCount(static_cast<int>(job.run->steps.size()));
  playback_controls_->setLabel(
      QString::fromStdString(job.run->method + " in " + job.run->environment + " — " + job.run->stop_reason));
  for (auto* dock : findChildren<QDockWidget*>())
    if (dock->objectName() == "playbackDock" || dock->objectName() == "mapDock") dock->raise();
}

}  // namespace hl::gui
