#pragma once
// The snapshots of a dataset as a table model: id, set, ground-truth position and heading,
// grid cell. Rows are in dataset order; Qt::UserRole of any cell gives the snapshot's index
// in Dataset::snapshots.
//
//   auto* model = new hl::SnapshotListModel(this);
//   model->setDataset(std::make_shared<const hl::Dataset>(hl::loadDataset(dir)));
//   tableView->setModel(model);

#include <memory>

#include <QAbstractTableModel>

#include "dataset/dataset.h"

namespace hl {

class SnapshotListModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { Id, Set, X, Y, Heading, Cell, ColumnCount };
  static constexpr int kSnapshotIndexRole = Qt::UserRole;

  explicit SnapshotListModel(QObject* parent = nullptr);

  // nullptr clears the model.
  void setDataset(std::shared_ptr<const Dataset> dataset);
  const std::shared_ptr<const Dataset>& dataset() const { return dataset_; }
  // Row of the snapshot with this id, or -1.
  int rowOf(const QString& id) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 private:
  std::shared_ptr<const Dataset> dataset_;
};

}  // namespace hl
