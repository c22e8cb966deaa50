#pragma once
// The dataset panel: the snapshots as a list and as a map of their positions, a filter by
// set (home, current, a route), and the choice of the home and the current snapshot. In the
// list, Enter or "Use as current" picks the selected row, Shift+Enter or "Use as home" the
// home; on the map a click picks the current snapshot, a Shift+click the home. The dataset's
// warnings (Dataset::warnings: what loading found odd) stand above the list until another opens.
//
//   auto* panel = new hl::DatasetPanel;
//   panel->setDataset(ds);
//   connect(panel, &hl::DatasetPanel::homeChosen, this, [](int i) { ... });

#include <memory>

#include <QWidget>

#include "dataset/dataset.h"

class QComboBox;
class QLabel;
class QTabWidget;

namespace hl {

class MapView;
class SnapshotList;

class DatasetPanel : public QWidget {
  Q_OBJECT

 public:
  explicit DatasetPanel(QWidget* parent = nullptr);

  void setDataset(std::shared_ptr<const Dataset> dataset);
  // Marks the choice in the list's labels and on the map; no signal.
  void setHome(int snapshot);
  void setCurrent(int snapshot);
  int home() const { return home_; }
  int current() const { return current_; }

  void setSetFilter(const QString& set);  // "" = all sets
  // A click on a map (this panel's or another MapView's): Shift picks the home, else the current.
  void pickFromMap(int snapshot, Qt::KeyboardModifiers modifiers);
  SnapshotList* list() const { return list_; }
  MapView* map() const { return map_; }
  QLabel* warnings() const { return warnings_; }  // hidden when the dataset has none
  QTabWidget* tabs() const { return tabs_; }

 signals:
  void homeChosen(int snapshot);
  void currentChosen(int snapshot);
  // The list's selected row (not yet chosen): the app shows its images and sensors.
  void snapshotSelected(int snapshot);

 private:
  void chooseHome(int snapshot);
  void chooseCurrent(int snapshot);
  void updateLabels();
  void applySetFilter();

  std::shared_ptr<const Dataset> dataset_;
  QComboBox* sets_;
  QTabWidget* tabs_;
  SnapshotList* list_;
  MapView* map_;
  QLabel* choice_;
  QLabel* warnings_;
  int home_ = -1, current_ = -1;
};

}  // namespace hl
