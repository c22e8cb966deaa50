#pragma once
// The workbench window: snapshot list (left), the selected snapshot's images and depth
// (centre), its sensor values (right). Datasets open from File > Open, File > Open Recent,
// drag and drop of a folder, or openDataset(). Loading and decoding run on worker threads;
// widgets are only touched here, on the GUI thread. Every failure goes to the error sink
// (a modal dialog unless one is injected) and never ends the program.
//
//   hl::gui::MainWindow w;
//   w.show();
//   w.openDataset("datasets/lab-stereo", "home-0");

#include <functional>
#include <memory>

#include <QMainWindow>
#include <QString>

#include "dataset/dataset.h"
#include "dataset/import_options.h"
#include "recent_datasets.h"

class QLabel;
class QMenu;
class QProgressBar;
class QSettings;

namespace hl {
class SensorPanel;
class SnapshotList;
class SnapshotView;
}  // namespace hl

namespace hl::gui {

struct DatasetJobResult;
struct ViewsJobResult;

// Receives every error the window reports: a title and a message naming file, line, field.
using ErrorSink = std::function<void(const QString& title, const QString& message)>;

struct MainWindowOptions {
  ErrorSink error_sink;           // default: QMessageBox::critical over the window
  QSettings* settings = nullptr;  // recent datasets and layout; default: the application's QSettings
  bool restore_layout = true;     // window geometry and docks from the settings, saved on close
};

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
  bool isLoading() const { return loading_dataset_ > 0; }

  SnapshotList* snapshotList() const { return list_; }
  SnapshotView* snapshotView() const { return view_; }
  SensorPanel* sensorPanel() const { return sensors_; }
  RecentDatasets& recentDatasets() { return recent_; }
  // File > Open Recent; each dataset entry carries its path as QAction::data().
  QMenu* recentMenu() const { return recent_menu_; }

 signals:
  void datasetOpened(const QString& path);
  // A snapshot's images are on screen (index into Dataset::snapshots).
  void snapshotShown(int index);
  // Emitted with every message that goes to the error sink.
  void errorReported(const QString& message);

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildMenus();
  void buildDocks();
  void chooseDataset();
  void rebuildRecentMenu();
  void datasetLoaded(const DatasetJobResult& result, const QString& select_id);
  void snapshotChanged(int index);
  void requestViews(int index);
  void viewsLoaded(const ViewsJobResult& result);
  void reportError(const QString& title, const QString& message);
  void updateTitleAndStatus();

  MainWindowOptions options_;
  std::unique_ptr<QSettings> own_settings_;
  QSettings* settings_;
  RecentDatasets recent_;

  SnapshotList* list_;
  SnapshotView* view_;
  SensorPanel* sensors_;
  QMenu* recent_menu_ = nullptr;
  QMenu* view_menu_ = nullptr;
  QLabel* status_info_;
  QProgressBar* busy_;

  std::shared_ptr<const Dataset> dataset_;
  QString dataset_path_;
  int dataset_request_ = 0;  // newest openDataset() call; older results are dropped
  int loading_dataset_ = 0;  // dataset loads in flight
  // One snapshot decode at a time: while one runs, only the newest wish is remembered.
  bool views_in_flight_ = false;
  int views_wanted_ = -1;
};

}  // namespace hl::gui
