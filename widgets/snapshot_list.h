#pragma once
// The snapshot list of a dataset, with a filter box (matches id, set or any shown value).
// It reports the current snapshot as an index into Dataset::snapshots, whatever the filter.
//
//   auto* list = new hl::SnapshotList;
//   list->setDataset(ds);
//   connect(list, &hl::SnapshotList::currentSnapshotChanged, this, [](int i) { ... });
//   list->selectId("home-0");

#include <memory>
#include <vector>

#include <QString>
#include <QWidget>

#include "dataset/dataset.h"

class QLineEdit;
class QSortFilterProxyModel;
class QTableView;

namespace hl {

class SnapshotListModel;

class SnapshotList : public QWidget {
  Q_OBJECT

 public:
  explicit SnapshotList(QWidget* parent = nullptr);

  void setDataset(std::shared_ptr<const Dataset> dataset);
  SnapshotListModel* model() const { return model_; }
  QTableView* table() const { return table_; }

  // Index into Dataset::snapshots of the current snapshot, or -1.
  int currentSnapshot() const;
  // Width that shows every column of the open dataset without clipping or scrolling.
  int preferredWidth() const;
  // Selects (and scrolls to) a snapshot; clears the filter if it hides it. False if absent.
  bool selectSnapshot(int index);
  bool selectId(const QString& id);
  void setFilterText(const QString& text);
  // Shows only the snapshots of one set ("home", "current", a route); "" shows all.
  void setSetFilter(const QString& set);
  QString setFilter() const { return set_filter_; }
  // Per snapshot: does the set filter let it through (the map view shows the same ones).
  std::vector<bool> inSetFilter() const;
  // Number of rows the filter lets through.
  int visibleCount() const;

 signals:
  void currentSnapshotChanged(int index);

 private:
  SnapshotListModel* model_;
  QSortFilterProxyModel* set_proxy_;  // the set filter, under the text filter
  QSortFilterProxyModel* proxy_;
  QString set_filter_;
  QLineEdit* filter_;
  QTableView* table_;
  int current_ = -1;
  int columns_width_ = 0;  // every shown column fitted to its contents
};

}  // namespace hl
