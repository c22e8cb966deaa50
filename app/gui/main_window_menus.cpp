// MainWindow: menus, exports and the dialogs they open.
#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QGraphicsView>
#include <QImage>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QSettings>
#include <QStatusBar>

#include "help_dialog.h"
#include "homing/registry.h"
#include "hominglab/version.h"
#include "main_window.h"
#include "panel_router.h"
#include "playback_dialog.h"
#include "widgets/correspondence_view.h"
#include "widgets/map_view.h"
#include "widgets/options_panel.h"
#include "widgets/results_table.h"
#include "widgets/snapshot_list.h"
#include "widgets/view3d.h"
#include "widgets/view_export.h"
#include "workbench.h"

namespace hl::gui {

namespace {
constexpr const char* kExportDirKey = "mainWindow/lastExportDir";
constexpr const char* kRunDirKey = "mainWindow/lastRunDir";
}  // namespace

void MainWindow::buildMenus() {
  buildFileMenu();
  view_menu_ = menuBar()->addMenu(tr("&View"));
  for (auto* dock : findChildren<QDockWidget*>()) view_menu_->addAction(dock->toggleViewAction());
  buildRunMenu();
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Formats and Methods"), QKeySequence::HelpContents, this, &MainWindow::showHelp);
  help->addAction(tr("&About HomingLab"), this, [this] {
    QMessageBox::about(
        this, tr("About HomingLab"),
        tr("<b>HomingLab %1</b><p>A workbench for dataset-driven visual homing of mobile robots.</p>").arg(kVersion));
  });
}

void MainWindow::buildFileMenu() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open Dataset…"), QKeySequence::Open, this, &MainWindow::chooseDataset);
  recent_menu_ = file->addMenu(tr("Open &Recent"));
  connect(recent_menu_, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
  rebuildRecentMenu();
  file->addAction(tr("Re&load"), QKeySequence::Refresh, this, [this] {
    if (!dataset_) return;
    const int cur = snapshotList()->currentSnapshot();
    openDataset(dataset_path_,
                cur >= 0 ? QString::fromStdString(dataset_->snapshots[static_cast<size_t>(cur)].id) : QString());
  });
  file->addAction(tr("&Close Dataset"), QKeySequence::Close, this, &MainWindow::closeDataset);
  file->addSeparator();
  file->addAction(tr("Open Playback &Run…"), QKeySequence(tr("Ctrl+Shift+O")), this, &MainWindow::chooseRunToOpen);
  file->addAction(tr("&Save Playback Run…"), QKeySequence(tr("Ctrl+Shift+S")), this, &MainWindow::chooseRunToSave);
  QMenu* exports = file->addMenu(tr("&Export"));
  exports->addAction(tr("&Correspondences…"), this, [this] {
    exportDialog(
        tr("Export Correspondences"), [this](const QString& p) { return exportCorrespondences(p); }, false);
  });
  exports->addAction(tr("&Map…"), QKeySequence(tr("Ctrl+E")), this, [this] {
    exportDialog(
        tr("Export Map"), [this](const QString& p) { return exportMap(p); }, false);
  });
  exports->addAction(tr("&3D View…"), this, [this] {
    exportDialog(
        tr("Export 3D View"), [this](const QString& p) { return export3d(p); }, false);
  });
  exports->addAction(tr("&Results Table (CSV)…"), this, [this] {
    exportDialog(
        tr("Export Results"), [this](const QString& p) { return exportResults(p); }, true);
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
}

void MainWindow::buildRunMenu() {
  QMenu* run = menuBar()->addMenu(tr("&Run"));
  run->addAction(tr("Recompute &Matches"), QKeySequence(tr("Ctrl+M")), workbench_, &Workbench::recomputeMatches);
  run->addAction(tr("Compute Vector &Field"), QKeySequence(tr("Ctrl+F")), this, [this] {
    const QString flagged = router_->flagMethod();
    computeField(flagged.isEmpty() ? QString::fromStdString(options_panel_->options().method) : flagged);
  });
  run->addAction(tr("&Playback…"), QKeySequence(tr("Ctrl+P")), this, &MainWindow::startPlaybackDialog);
  // The results table's rows: every registered method, or the ones ticked here.
  QMenu* methods = run->addMenu(tr("Met&hods"));
  for (const auto& name : methodNames()) {
    QAction* act = methods->addAction(QString::fromStdString(name));
    act->setCheckable(true);
    act->setChecked(true);
    connect(act, &QAction::toggled, this, [this, methods] {
      std::vector<std::string> chosen;
      for (QAction* a : methods->actions())
        if (a->isCheckable() && a->isChecked()) chosen.push_back(a->text().toStdString());
      if (chosen.empty()) chosen = methodNames();  // none ticked: all, rather than an empty table
      workbench_->setMethods(chosen);
    });
  }
  run->addSeparator();
  QAction* cancel = run->addAction(tr("&Cancel"), QKeySequence(Qt::Key_Escape), this, [this] {
    workbench_->jobs().cancelAll();
    statusBar()->showMessage(tr("Cancelled"), 5000);
  });
  cancel->setShortcutContext(Qt::ApplicationShortcut);
}

void MainWindow::computeField(const QString& method) {
  for (auto* dock : findChildren<QDockWidget*>())
    if (dock->objectName() == "mapDock") dock->raise();
  workbench_->computeField(method.toStdString());
}

void MainWindow::showHelp() {
  auto* dialog = new HelpDialog(this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->show();
}

void MainWindow::startPlaybackDialog() {
  PlaybackDialog dialog(dataset_, workbench_->home(), options_panel_->options(), this);
  if (dialog.exec() != QDialog::Accepted) return;
  workbench_->runPlayback(dialog.request());
  statusBar()->showMessage(tr("Running the playback…"));
}

void MainWindow::chooseRunToOpen() {
  const QString dir =
      QFileDialog::getExistingDirectory(this, tr("Open Playback Run Folder"), settings_->value(kRunDirKey).toString());
  if (dir.isEmpty()) return;
  settings_->setValue(kRunDirKey, QFileInfo(dir).absolutePath());
  workbench_->openRun(dir);
}

void MainWindow::chooseRunToSave() {
  const QString dir =
      QFileDialog::getExistingDirectory(this, tr("Save Playback Run Into"), settings_->value(kRunDirKey).toString());
  if (dir.isEmpty()) return;
  settings_->setValue(kRunDirKey, dir);
  workbench_->saveRun(dir);
}

void MainWindow::exportDialog(const QString& what, const std::function<bool(const QString&)>& save, bool csv) {
  const QString filter = csv ? tr("CSV table (*.csv)") : exportFileFilter();
  const QString path = QFileDialog::getSaveFileName(this, what, settings_->value(kExportDirKey).toString(), filter);
  if (path.isEmpty()) return;
  settings_->setValue(kExportDirKey, QFileInfo(path).absolutePath());
  if (save(path)) statusBar()->showMessage(tr("Wrote %1").arg(path), 10000);
}

bool MainWindow::exportCorrespondences(const QString& path) {
  const QSize scene = matches_->graphicsView()->sceneRect().size().toSize();
  const QSize size = scene.isEmpty() ? QSize(800, 600) : scene;
  QString error;
  if (exportPainting(
          path, size, [this](QPainter& p, const QRectF& r) { matches_->paintScene(p, r); }, &error))
    return true;
  reportError(tr("Cannot export"), error);
  return false;
}

bool MainWindow::exportMap(const QString& path) {
  QString error;
  if (map_->exportTo(path, &error)) return true;
  reportError(tr("Cannot export"), error);
  return false;
}

bool MainWindow::export3d(const QString& path) {
  const QImage image = view3d_->exportImage();  // the frame and its legend
  if (image.isNull()) {
    reportError(tr("Cannot export"), tr("%1: the 3D view has nothing rendered (no OpenGL?)").arg(path));
    return false;
  }
  QString error;
  if (exportPainting(
          path, image.size(), [&image](QPainter& p, const QRectF& r) { p.drawImage(r, image); }, &error))
    return true;
  reportError(tr("Cannot export"), error);
  return false;
}

bool MainWindow::exportResults(const QString& path) {
  QString error;
  if (results_->exportCsv(path, &error)) return true;
  reportError(tr("Cannot export"), error);
  return false;
}

}  // namespace hl::gui
