// MainWindow: the docks, and the status bar's view of the background jobs.
#include <algorithm>

#include <QDockWidget>
#include <QLabel>
#include <QProgressBar>
#include <QScrollArea>
#include <QScrollBar>
#include <QStatusBar>
#include <QToolButton>

#include "homing/registry.h"
#include "main_window.h"
#include "panel_router.h"
#include "widgets/correspondence_view.h"
#include "widgets/dataset_panel.h"
#include "widgets/image_difference_panel.h"
#include "widgets/map_view.h"
#include "widgets/options_panel.h"
#include "widgets/playback_panel.h"
#include "widgets/results_table.h"
#include "widgets/sensor_panel.h"
#include "widgets/snapshot_list.h"
#include "widgets/snapshot_view.h"
#include "widgets/view3d.h"
#include "workbench.h"

namespace hl::gui {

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
  // Never narrower than the forms need: the centre gives way instead (a 960-pixel window).
  options_scroll->setMinimumWidth(options_panel_->minimumSizeHint().width() +
                                  options_scroll->verticalScrollBar()->sizeHint().width() +
                                  2 * options_scroll->frameWidth());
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
  QDockWidget* idf = addDock(idf_, tr("Image difference"), "imageDifferenceDock", Qt::RightDockWidgetArea);
  tabifyDockWidget(map, view3d);
  tabifyDockWidget(view3d, snapshot);
  tabifyDockWidget(snapshot, sensors);
  tabifyDockWidget(sensors, idf);
  map->raise();

  QDockWidget* results = addDock(results_, tr("Results"), "resultsDock", Qt::BottomDockWidgetArea);
  QDockWidget* playback = addDock(playback_, tr("Playback"), "playbackDock", Qt::BottomDockWidgetArea);
  tabifyDockWidget(results, playback);
  results->raise();
  resizeDocks({dataset, map}, {330, 480}, Qt::Horizontal);
  // Every method's row without scrolling (plus the dock's title and tab bars), up to 360 px.
  const int rows = static_cast<int>(methodNames().size());
  resizeDocks({results}, {std::min(results_->heightForRows(rows) + 3 * fontMetrics().height(), 360)}, Qt::Vertical);
}

void MainWindow::connectJobs() {
  connect(router_, &PanelRouter::statusMessage, this,
          [this](const QString& text, int timeout) { statusBar()->showMessage(text, timeout); });
  connect(router_, &PanelRouter::errorReported, this, &MainWindow::reportError);
  connect(router_, &PanelRouter::resultsShown, this, &MainWindow::resultsShown);
  connect(router_, &PanelRouter::raiseDocks, this, &MainWindow::raiseDocks);

  // One progress bar and one Cancel for the workbench's jobs and the dataset loads.
  for (JobRunner* jobs : {&workbench_->jobs(), loads_}) {
    connect(jobs, &JobRunner::progress, this, &MainWindow::jobProgress);
    connect(jobs, &JobRunner::busyChanged, this, [this] {
      const bool busy = workbench_->jobs().busy() || loads_->busy();
      busy_->setRange(0, 0);
      busy_->setVisible(busy);
      cancel_->setVisible(busy);
    });
  }
  connect(cancel_, &QToolButton::clicked, this, [this] {
    workbench_->jobs().cancelAll();
    loads_->cancelAll();
    statusBar()->showMessage(tr("Cancelled"), 5000);
  });
}

void MainWindow::raiseDocks(const QStringList& names) {
  for (auto* dock : findChildren<QDockWidget*>())
    if (names.contains(dock->objectName())) dock->raise();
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

}  // namespace hl::gui
