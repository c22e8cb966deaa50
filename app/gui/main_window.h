#pragma once
// The workbench window: the correspondence view in the centre; docks for the dataset (list
// and map, home and current choice), options, the selected snapshot's images and sensors,
// the map, the 3D view, the results table and the playback panel. Datasets open from
// File > Open, File > Open Recent, drag and drop of a folder, or openDataset(). All work runs
// on worker threads (Workbench, JobRunner); widgets are only touched here, on the GUI thread.
// Every failure goes to the error sink (a modal dialog unless one is injected) and never
// ends the program. PanelRouter wires the panels to the workbench; the docks are built in
// main_window_docks.cpp, menus and exports in main_window_menus.cpp.
//
//   hl::gui::MainWindow w;
//   w.show();
//   w.openDataset("datasets/lab-stereo", "home-0");

#include <functional>
#include <memory>

#include <QMainWindow>
#include <QString>
#include <QStringList>
#include <QThreadPool>

#include "dataset/dataset.h"
#include "dataset/import_options.h"
#include "dataset_options.h"
#include "playback/playback.h"
#include "recent_datasets.h"

class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QSettings;
class QToolButton;

namespace hl {
class CorrespondenceView;
class DatasetPanel;
class ImageDifferencePanel;
class ElidedLabel;
class MapView;
class OptionsPanel;
class PlaybackControls;
class PlaybackPanel;
class ResultsTable;
class SensorPanel;
class SnapshotList;
class SnapshotView;
class View3D;
}  // namespace hl

namespace hl::gui {

class JobRunner;
struct ViewsJobResult;
struct PairJob;
struct PlaybackJob;

// Receives every error the window reports: a title and a message naming file, line, field.
using ErrorSink = std::function<void(const QString& title, const QString& message)>;

struct MainWindowOptions {
  ErrorSink error_sink;           // default: QMessageBox::critical over the window
  QSettings* settings = nullptr;  // recent datasets and layout; default: the application's QSettings
  bool restore_layout = true;     // window geometry and docks from the settings, saved on close
  QString cache_path;             // feature cache file; default FeatureCache::defaultPath(), "-" = none
};

class PanelRouter;
class Workbench;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(MainWindowOptions options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Starts loading in the background; `select_id` (if given) is selected once it is open.
  // On failure the error is reported and the current dataset, if any, stays open.
  // `options` force a format or give what the folder does not say (intrinsics, spacing...).
  void openDataset(const QString& path, const QString& select_id = {}, const LoadOptions& options = {});
  void closeDataset();

  const Dataset* dataset() const { return dataset_.get(); }
  const QString& datasetPath() const { return dataset_path_; }
  bool isLoading() const;  // a dataset load is running (the status bar's Cancel stops it)

  SnapshotList* snapshotList() const;
  DatasetPanel* datasetPanel() const { return dataset_panel_; }
  CorrespondenceView* correspondenceView() const { return matches_; }
  ResultsTable* resultsTable() const { return results_; }
  MapView* mapView() const { return map_; }
  View3D* view3d() const { return view3d_; }
  OptionsPanel* optionsPanel() const { return options_panel_; }
  PlaybackPanel* playbackPanel() const { return playback_; }
  ImageDifferencePanel* imageDifferencePanel() const { return idf_; }
  PlaybackControls* playbackControls() const;
  Workbench* workbench() const { return workbench_; }
  // The method whose flags colour the correspondence lines (the results table's selection).
  const QString& flagMethod() const;
  // Export a view to PNG, SVG or PDF (by suffix); false and an error report on failure.
  bool exportCorrespondences(const QString& path);
  bool exportMap(const QString& path);
  bool export3d(const QString& path);
  bool exportResults(const QString& path);
  void computeField(const QString& method);
  void showHelp();
  SnapshotView* snapshotView() const { return view_; }
  SensorPanel* sensorPanel() const { return sensors_; }
  RecentDatasets& recentDatasets() { return recent_; }
  // The status bar's options summary: extractor, matcher, preset and where the options came from.
  QString optionsStatus() const;
  // File > Open Recent; each dataset entry carries its path as QAction::data().
  QMenu* recentMenu() const { return recent_menu_; }

 signals:
  void datasetOpened(const QString& path);
  // A snapshot's images are on screen (index into Dataset::snapshots).
  void snapshotShown(int index);
  // Emitted with every message that goes to the error sink.
  void errorReported(const QString& message);
  // The results table, the map's vectors and the line colours show the current pair's results.
  void resultsShown();

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildMenus();
  void buildFileMenu();
  void buildRunMenu();
  void buildDocks();
  QDockWidget* addDock(QWidget* widget, const QString& title, const char* name, Qt::DockWidgetArea area);
  void connectJobs();
  void raiseDocks(const QStringList& object_names);
  void startPlaybackDialog();
  void chooseRunToOpen();
  void chooseRunToSave();
  void exportDialog(const QString& what, const std::function<bool(const QString&)>& save, bool csv);
  void jobProgress(const QString& title, double fraction, const QString& what);
  PlaybackOptions validOptions();
  void chooseDataset();
  void rebuildRecentMenu();
  void datasetLoaded(std::shared_ptr<const Dataset> dataset, const QString& path, const QString& select_id);
  void snapshotChanged(int index);
  void requestViews(int index);
  void viewsLoaded(const ViewsJobResult& result);
  void reportError(const QString& title, const QString& message);
  void updateTitleAndStatus();
  void updateOptionsStatus();
  void widenDatasetDock();

  MainWindowOptions options_;
  std::unique_ptr<QSettings> own_settings_;
  QSettings* settings_;
  RecentDatasets recent_;
  DatasetOptions dataset_options_;
  QString options_origin_;  // "options carried over from lab-stereo"
  QString closed_name_;     // the dataset closed last, whose options are the ones in use

  DatasetPanel* dataset_panel_;
  SnapshotView* view_;
  SensorPanel* sensors_;
  CorrespondenceView* matches_;
  ResultsTable* results_;
  MapView* map_;
  View3D* view3d_;
  OptionsPanel* options_panel_;
  PlaybackPanel* playback_;
  ImageDifferencePanel* idf_;
  Workbench* workbench_;
  PanelRouter* router_;
  PlaybackOptions last_valid_options_;
  QToolButton* cancel_;
  QMenu* recent_menu_ = nullptr;
  QMenu* view_menu_ = nullptr;
  ElidedLabel* status_info_;
  ElidedLabel* options_info_;
  QProgressBar* busy_;

  JobRunner* loads_;       // dataset loads, slot "open": a newer open supersedes an older one
  QThreadPool load_pool_;  // snapshot decoding
  std::shared_ptr<const Dataset> dataset_;
  QString dataset_path_;
  // One snapshot decode at a time: while one runs, only the newest wish is remembered.
  bool views_in_flight_ = false;
  int views_wanted_ = -1;
};

}  // namespace hl::gui
