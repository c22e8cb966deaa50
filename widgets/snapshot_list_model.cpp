#include "widgets/snapshot_list_model.h"

#include "widgets/display_format.h"

namespace hl {

SnapshotListModel::SnapshotListModel(QObject* parent) : QAbstractTableModel(parent) {}

void SnapshotListModel::setDataset(std::shared_ptr<const Dataset> dataset) {
  beginResetModel();
  dataset_ = std::move(dataset);
  endResetModel();
}

int SnapshotListModel::rowOf(const QString& id) const {
  if (!dataset_) return -1;
  const std::string key = id.toStdString();
  for (size_t i = 0; i < dataset_->snapshots.size(); ++i)
    if (dataset_->snapshots[i].id == key) return static_cast<int>(i);
  return -1;
}

int SnapshotListModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || !dataset_ ? 0 : static_cast<int>(dataset_->snapshots.size());
}

int SnapshotListModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant SnapshotListModel::data(const QModelIndex& index, int role) const {
  if (!dataset_ || !index.isValid() || index.row() >= rowCount()) return {};
  const Snapshot& s = dataset_->snapshots[static_cast<size_t>(index.row())];
  if (role == kSnapshotIndexRole) return index.row();
  if (role == Qt::TextAlignmentRole) {
    const bool numeric = index.column() == X || index.column() == Y || index.column() == Heading;
    const Qt::Alignment a = (numeric ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignVCenter;
    return a.toInt();
  }
  if (role != Qt::DisplayRole && role != Qt::ToolTipRole) return {};
  const auto& gt = s.ground_truth;
  switch (index.column()) {
    case Id: return QString::fromStdString(s.id);
    case Set: return s.set.empty() ? absentText() : QString::fromStdString(s.set);
    case X: return gt ? QString::number(gt->x, 'f', 3) : absentText();
    case Y: return gt ? QString::number(gt->y, 'f', 3) : absentText();
    case Heading: return gt ? formatDegrees(gt->heading) : absentText();
    case Cell: return s.cell ? QString("%1, %2").arg(s.cell->i).arg(s.cell->j) : absentText();
    default: return {};
  }
}

QVariant SnapshotListModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  if (role == Qt::ToolTipRole && (section == X || section == Y || section == Heading))
    return tr("Ground truth, world frame");
  if (role != Qt::DisplayRole) return {};
  switch (section) {
    case Id: return tr("ID");
    case Set: return tr("Set");
    case X: return tr("X (m)");
    case Y: return tr("Y (m)");
    case Heading: return tr("Heading");
    case Cell: return tr("Cell");
    default: return {};
  }
}

}  // namespace hl
