#include "main_window.h"

#include <algorithm>

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFrame>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTableView>
#include <QToolButton>

#include "dataset/load.h"
#include "dataset_drop.h"
#include "hominglab/version.h"
#include "job_runner.h"
#include "load_jobs.h"
#include "panel_router.h"
#include "widgets/correspondence_view.h"
#include "widgets/dataset_panel.h"
#include "widgets/elided_label.h"
#include "widgets/image_difference_panel.h"
#include "widgets/map_view.h"
#include "widgets/options_panel.h"
#include "widgets/playback_controls.h"
#include "widgets/playback_panel.h"
#include "widgets/results_table.h"
#include "widgets/sensor_panel.h"
#include "widgets/snapshot_list.h"
#include "widgets/snapshot_view.h"
#include "widgets/view3d.h"
#include "workbench.h"

namespace hl::gui {

namespace {

constexpr const char* kGeometryKey = "mainWindow/geometry";
constexpr const char* kStateKey = "mainWindow/state";
constexpr const char* kLastDirKey = "mainWindow/lastOpenDir";

QString displayName(const Dataset& ds, const QString& path) {
  return ds.name.empty() ? QFileInfo(path).fileName() : QString::fromStdString(ds.name);
}

QString countText(size_t n, const char* noun) {
  return QString("%1 %2%3").arg(n).arg(QString::fromLatin1(noun), n == 1 ? "" : "s");
}

// "" = the default cache file; "-" = no cache.
QString cachePath(const QString& option) {
  if (option == "-") return {};
  if (!option.isEmpty()) return option;
  try {
    return QString::fromStdString(FeatureCache::defaultPath());
  } catch (const std::exception&) {
    return {};
  }
}

QString welcomeText() {
  return QObject::tr("Open a dataset folder with File > Open Dataset… (Ctrl+O),\nor drop a folder onto this window.");
}

}  // namespace

MainWindow::MainWindow(MainWindowOptions options, QWidget* parent)
    : QMainWindow(parent),
      options_(std::move(options)),
      own_settings_(options_.settings ? nullptr : std::make_unique<QSettings>()),
      settings_(options_.settings ? options_.settings : own_settings_.get()),
      recent_(settings_),
      dataset_options_(settings_),
      dataset_panel_(new DatasetPanel),
      view_(new SnapshotView),
      sensors_(new SensorPanel),
      matches_(new CorrespondenceView),
      results_(new ResultsTable),
      map_(new MapView),
      view3d_(new View3D),
      options_panel_(new OptionsPanel),
      playback_(new PlaybackPanel),
      idf_(new ImageDifferencePanel),
      workbench_(new Workbench([this] { return validOptions(); }, cachePath(options_.cache_path), this)),
      router_(new PanelRouter({dataset_panel_, matches_, results_, map_, view3d_, options_panel_, playback_, idf_},
                              workbench_, this)),
      cancel_(new QToolButton),
      status_info_(new ElidedLabel),
      options_info_(new ElidedLabel),
      busy_(new QProgressBar),
      loads_(new JobRunner(this)) {
  setAcceptDrops(true);
  setCentralWidget(matches_);
  view_->showMessage(welcomeText());
  matches_->showMessage(welcomeText());
  options_panel_->restore(*settings_);
  buildDocks();
  buildMenus();

  busy_->setRange(0, 0);  // indeterminate until a job reports a fraction
  busy_->setMaximumWidth(160);
  busy_->setVisible(false);
  cancel_->setText(tr("Cancel"));
  cancel_->setToolTip(tr("Stop the running computations (Esc)"));
  cancel_->setVisible(false);
  options_info_->setObjectName("optionsStatus");
  statusBar()->addPermanentWidget(options_info_);
  auto* rule = new QFrame;
  rule->setFrameShape(QFrame::VLine);
  rule->setFrameShadow(QFrame::Sunken);
  statusBar()->addPermanentWidget(rule);
  statusBar()->addPermanentWidget(status_info_);
  connect(options_panel_, &OptionsPanel::summaryChanged, this, &MainWindow::updateOptionsStatus);
  statusBar()->addPermanentWidget(busy_);
  statusBar()->addPermanentWidget(cancel_);

  connect(dataset_panel_, &DatasetPanel::snapshotSelected, this, &MainWindow::snapshotChanged);
  connectJobs();

  resize(1440, 900);
  if (options_.restore_layout) {
    restoreGeometry(settings_->value(kGeometryKey).toByteArray());
    restoreState(settings_->value(kStateKey).toByteArray());
  }
  updateTitleAndStatus();
  updateOptionsStatus();
}

MainWindow::~MainWindow() {
  workbench_->jobs().cancelAll();
  loads_->cancelAll();
  load_pool_.waitForDone();  // snapshot decodes cannot be cancelled; they only read files
}

bool MainWindow::isLoading() const { return loads_->running(QStringLiteral("open")); }

SnapshotList* MainWindow::snapshotList() const { return dataset_panel_->list(); }

PlaybackControls* MainWindow::playbackControls() const { return playback_->controls(); }

const QString& MainWindow::flagMethod() const { return router_->flagMethod(); }

PlaybackOptions MainWindow::validOptions() {
  // While a field is being edited into an invalid value, work goes on with the last valid set.
  if (options_panel_->validationError().isEmpty()) last_valid_options_ = options_panel_->options();
  return last_valid_options_;
}

void MainWindow::rebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList paths = recent_.paths();
  for (int i = 0; i < paths.size(); ++i) {
    QString label = paths[i];
    label.replace('&', "&&");
    const QString path = paths[i];
    QAction* act =
        recent_menu_->addAction(QString("&%1 %2").arg(i + 1).arg(label), this, [this, path] { openDataset(path); });
    act->setData(path);
  }
  if (paths.isEmpty()) recent_menu_->addAction(tr("(none)"))->setEnabled(false);
  recent_menu_->addSeparator();
  QAction* clear = recent_menu_->addAction(tr("&Clear Menu"), this, [this] {
    recent_.clear();
    rebuildRecentMenu();
  });
  clear->setEnabled(!paths.isEmpty());
}

void MainWindow::chooseDataset() {
  const QString start = settings_->value(kLastDirKey, dataset_path_).toString();
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open Dataset Folder"), start);
  if (dir.isEmpty()) return;
  settings_->setValue(kLastDirKey, QFileInfo(dir).absolutePath());
  openDataset(dir);
}

void MainWindow::openDataset(const QString& path, const QString& select_id, const LoadOptions& options) {
  statusBar()->showMessage(tr("Opening %1…").arg(path));
  // A newer open supersedes this one (its result is dropped); Cancel stops it between snapshots.
  loads_->start<std::shared_ptr<const Dataset>>(
      QStringLiteral("open"), tr("Opening %1").arg(QFileInfo(path).fileName()),
      [path, options](const JobContext& ctx) {
        return std::make_shared<const Dataset>(loadDataset(path.toStdString(), options, ctx));
      },
      [this, path, select_id](std::shared_ptr<const Dataset> ds) { datasetLoaded(std::move(ds), path, select_id); },
      [this](const QString& error) {
        statusBar()->clearMessage();
        reportError(tr("Cannot open dataset"), error);
      });
}

void MainWindow::datasetLoaded(std::shared_ptr<const Dataset> dataset, const QString& path, const QString& select_id) {
  statusBar()->clearMessage();
  const QString previous = dataset_ ? displayName(*dataset_, dataset_path_) : closed_name_;
  dataset_options_.save(dataset_path_, *options_panel_);  // what was used on the dataset we leave
  dataset_ = std::move(dataset);
  dataset_path_ = QFileInfo(path).absoluteFilePath();
  recent_.add(dataset_path_);
  rebuildRecentMenu();
  dataset_panel_->setDataset(dataset_);
  workbench_->setDataset(dataset_);
  router_->clearPanels(dataset_);
  sensors_->clear();
  // After the workbench has the new dataset (no pair yet): the restored options recompute nothing old.
  options_origin_ = dataset_options_.restore(dataset_path_, previous, *options_panel_);
  updateTitleAndStatus();
  updateOptionsStatus();
  emit datasetOpened(dataset_path_);

  if (dataset_->snapshots.empty()) {
    view_->showMessage(tr("This dataset has no snapshots."));
    return;
  }
  SnapshotList* list = snapshotList();
  if (!select_id.isEmpty() && !list->selectId(select_id))
    reportError(tr("Unknown snapshot"), tr("%1: no snapshot with id '%2'").arg(dataset_path_, select_id));
  if (list->currentSnapshot() < 0) list->selectSnapshot(0);
  widenDatasetDock();
  list->table()->setFocus();  // arrow keys step through the snapshots
  router_->chooseDefaultPair(*dataset_);
}

void MainWindow::widenDatasetDock() {
  // Every column of the list, never past a third of the window; the width comes from the map's
  // side when the centre is already at its minimum. The dock's frame and the panel's margins
  // around the list take kDockFrame px.
  constexpr int kDockFrame = 24;
  auto* dock = qobject_cast<QDockWidget*>(dataset_panel_->parentWidget());
  auto* map = findChild<QDockWidget*>(QStringLiteral("mapDock"));
  if (!dock || dock->isFloating()) return;
  const int want = std::min(snapshotList()->preferredWidth() + kDockFrame, width() / 3);
  const int more = want - dock->width();
  if (more <= 0) return;
  if (map && !map->isFloating() && map->width() - more >= map->minimumSizeHint().width())
    resizeDocks({dock, map}, {want, map->width() - more}, Qt::Horizontal);
  else
    resizeDocks({dock}, {want}, Qt::Horizontal);
}

void MainWindow::closeDataset() {
  loads_->cancel(QStringLiteral("open"));  // a load still running is dropped
  dataset_options_.save(dataset_path_, *options_panel_);
  if (dataset_) {
    closed_name_ = displayName(*dataset_, dataset_path_);
    options_origin_ = tr("options last used on %1").arg(closed_name_);
  }
  dataset_.reset();
  dataset_path_.clear();
  dataset_panel_->setDataset(nullptr);
  workbench_->setDataset(nullptr);
  router_->clearPanels(nullptr);
  matches_->showMessage(welcomeText());
  sensors_->clear();
  view_->showMessage(welcomeText());
  updateTitleAndStatus();
  updateOptionsStatus();
}

void MainWindow::snapshotChanged(int index) {
  views_wanted_ = -1;
  if (!dataset_ || index < 0 || index >= static_cast<int>(dataset_->snapshots.size())) {
    sensors_->clear();
    if (dataset_) view_->showMessage(tr("No snapshot selected."));
    return;
  }
  sensors_->setSnapshot(dataset_->snapshots[static_cast<size_t>(index)], dataset_->sonar);
  requestViews(index);
}

void MainWindow::requestViews(int index) {
  views_wanted_ = index;
  if (views_in_flight_) return;  // viewsLoaded() starts the newest wish when the running one ends
  views_in_flight_ = true;
  runInBackground(
      this, &load_pool_, [ds = dataset_, index] { return loadViewsJob(ds, index); },
      [this](const ViewsJobResult& r) { viewsLoaded(r); });
}

void MainWindow::viewsLoaded(const ViewsJobResult& r) {
  views_in_flight_ = false;
  if (r.dataset != dataset_ || r.snapshot != views_wanted_) {
    if (dataset_ && views_wanted_ >= 0) requestViews(views_wanted_);
    return;
  }
  const QString id = QString::fromStdString(dataset_->snapshots[static_cast<size_t>(r.snapshot)].id);
  if (!r.views) {
    view_->showMessage(tr("Cannot show snapshot %1:\n%2").arg(id, r.error));
    reportError(tr("Cannot decode snapshot"), r.error);
    return;
  }
  view_->setViews(std::move(*r.views));
  emit snapshotShown(r.snapshot);
}

void MainWindow::reportError(const QString& title, const QString& message) {
  statusBar()->showMessage(message, 10000);
  emit errorReported(message);
  if (options_.error_sink) {
    options_.error_sink(title, message);
  } else {
    QMessageBox::critical(this, title, message);
  }
}

void MainWindow::updateTitleAndStatus() {
  if (!dataset_) {
    setWindowTitle(QStringLiteral("HomingLab"));
    status_info_->setFullText(tr("No dataset"));
    return;
  }
  const Dataset& ds = *dataset_;
  const QString name = displayName(ds, dataset_path_);
  setWindowTitle(QStringLiteral("HomingLab \u2014 ") + name);
  QStringList views;
  for (const auto& v : ds.views) views << QString::fromStdString(v.name);
  QStringList parts{name, QString("%1 v%2").arg(QString::fromStdString(ds.format)).arg(ds.format_version),
                    countText(ds.snapshots.size(), "snapshot"),
                    countText(ds.views.size(), "view") + " (" + views.join(", ") + ")"};
  QStringList sets;
  for (const auto& s : ds.sets()) sets << QString::fromStdString(s);
  if (!sets.isEmpty()) parts << tr("sets: %1").arg(sets.join(", "));
  if (ds.grid) parts << tr("grid %1×%2").arg(ds.grid->nx).arg(ds.grid->ny);
  status_info_->setFullText(parts.join(QStringLiteral(" · ")));
}

QString MainWindow::optionsStatus() const {
  const QString summary = options_panel_->summaryText();
  return options_origin_.isEmpty() ? summary : summary + QStringLiteral(" · ") + options_origin_;
}

void MainWindow::updateOptionsStatus() {
  options_info_->setFullText(optionsStatus());  // the tooltip shows it whole when the window is narrow
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!datasetDirFromMime(*event->mimeData()).isEmpty()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QString dir = datasetDirFromMime(*event->mimeData());
  if (dir.isEmpty()) return;
  event->acceptProposedAction();
  openDataset(dir);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  workbench_->jobs().cancelAll();
  loads_->cancelAll();
  options_panel_->save(*settings_);
  dataset_options_.save(dataset_path_, *options_panel_);
  if (options_.restore_layout) {
    settings_->setValue(kGeometryKey, saveGeometry());
    settings_->setValue(kStateKey, saveState());
  }
  QMainWindow::closeEvent(event);
}

}  // namespace hl::gui
