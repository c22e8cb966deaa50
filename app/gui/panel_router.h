#pragma once
// The wiring between the workbench and the panels: the panels' choices (home, current,
// options, results row, map clicks, playback step) go to the Workbench, and its results (pair,
// vectors, field, playback run, cursor) go to every panel that shows them. The main window
// owns the docks, menus and status bar; this owns no widget and no state but the method whose
// flags colour the correspondence lines.
//
//   PanelRouter router({dataset_panel, matches, results, map, view3d, options, controls}, workbench);
//   connect(&router, &PanelRouter::statusMessage, statusBar(), &QStatusBar::showMessage);

#include <memory>

#include <QObject>
#include <QString>
#include <QStringList>

#include "dataset/dataset.h"

namespace hl {
class CorrespondenceView;
class DatasetPanel;
class ImageDifferencePanel;
class MapView;
class OptionsPanel;
class PlaybackPanel;
class ResultsTable;
class View3D;
}  // namespace hl

namespace hl::gui {

class Workbench;
struct PairJob;
struct PlaybackJob;

struct Panels {
  DatasetPanel* dataset;
  CorrespondenceView* matches;
  ResultsTable* results;
  MapView* map;
  View3D* view3d;
  OptionsPanel* options;
  PlaybackPanel* playback;
  ImageDifferencePanel* idf;
};

class PanelRouter : public QObject {
  Q_OBJECT

 public:
  PanelRouter(Panels panels, Workbench* workbench, QObject* parent = nullptr);

  // A new dataset (or none): every panel cleared, then the default pair chosen (the first
  // `home` snapshot and the first `current` one, else the first two).
  void clearPanels(const std::shared_ptr<const Dataset>& dataset);
  void chooseDefaultPair(const Dataset& dataset);
  // The method whose flags colour the lines (the results table's selection).
  const QString& flagMethod() const { return flag_method_; }

 signals:
  void statusMessage(const QString& text, int timeout_ms);
  void errorReported(const QString& title, const QString& message);
  void raiseDocks(const QStringList& object_names);
  // The results table, the map's vectors and the line colours show the current pair's results.
  void resultsShown();

 private:
  void connectPanels();
  void connectWorkbench();
  void showPair(const PairJob& pair);
  void showResults();
  void showVectors();
  void showPlayback(const PlaybackJob& job);
  // The map shows either a run (its field and pair vectors cleared, the dataset only when the
  // run is on it; the 3D view its trajectory) or the dataset; the last one the user touched.
  void showRunOnMap(const PlaybackJob& job);
  void showDatasetOnMap();
  void showCursor(int step);

  Panels p_;
  Workbench* workbench_;
  QString flag_method_;
};

}  // namespace hl::gui
