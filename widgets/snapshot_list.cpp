#include "widgets/snapshot_list.h"

#include <algorithm>

#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QScrollBar>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>

#include "widgets/snapshot_list_model.h"

namespace hl {

SnapshotList::SnapshotList(QWidget* parent)
    : QWidget(parent),
      model_(new SnapshotListModel(this)),
      set_proxy_(new QSortFilterProxyModel(this)),
      proxy_(new QSortFilterProxyModel(this)),
      filter_(new QLineEdit),
      table_(new QTableView) {
  set_proxy_->setSourceModel(model_);
  set_proxy_->setFilterKeyColumn(SnapshotListModel::Set);
  proxy_->setSourceModel(set_proxy_);
  proxy_->setFilterKeyColumn(-1);  // any column
  proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);

  filter_->setPlaceholderText(tr("Filter by id, set, …"));
  filter_->setClearButtonEnabled(true);
  connect(filter_, &QLineEdit::textChanged, proxy_, &QSortFilterProxyModel::setFilterFixedString);

  table_->setModel(proxy_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setAlternatingRowColors(true);
  table_->setWordWrap(false);
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->horizontalHeader()->setHighlightSections(false);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(filter_);
  layout->addWidget(table_, 1);

  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& cur) {
    // Filtering can move the current row without changing the snapshot: report changes only.
    const int index = cur.isValid() ? cur.data(SnapshotListModel::kSnapshotIndexRole).toInt() : -1;
    if (index == current_) return;
    current_ = index;
    emit currentSnapshotChanged(index);
  });
}

void SnapshotList::setDataset(std::shared_ptr<const Dataset> dataset) {
  filter_->clear();
  setSetFilter({});
  bool any_cell = false;
  if (dataset)
    for (const auto& s : dataset->snapshots) any_cell = any_cell || s.cell.has_value();
  model_->setDataset(std::move(dataset));
  table_->setColumnHidden(SnapshotListModel::Cell, !any_cell);
  // The last shown column stretches to fill the width; the others fit their contents.
  const int last = any_cell ? SnapshotListModel::Cell : SnapshotListModel::Heading;
  columns_width_ = 0;
  for (int c = 0; c < SnapshotListModel::ColumnCount; ++c) {
    table_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::Interactive);
    table_->resizeColumnToContents(c);
    if (!table_->isColumnHidden(c)) columns_width_ += table_->columnWidth(c);
    if (c == last) table_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::Stretch);
  }
  if (current_ != -1) {
    current_ = -1;
    emit currentSnapshotChanged(-1);
  }
}

int SnapshotList::currentSnapshot() const { return current_; }

int SnapshotList::preferredWidth() const {
  const QMargins m = contentsMargins();
  return columns_width_ + 2 * table_->frameWidth() + table_->verticalScrollBar()->sizeHint().width() + m.left() +
         m.right();
}

bool SnapshotList::selectSnapshot(int index) {
  if (index < 0 || index >= model_->rowCount()) return false;
  const auto rowOf = [&] { return proxy_->mapFromSource(set_proxy_->mapFromSource(model_->index(index, 0))); };
  QModelIndex row = rowOf();
  if (!row.isValid()) {
    filter_->clear();
    row = rowOf();
  }
  if (!row.isValid()) {
    setSetFilter({});
    row = rowOf();
  }
  table_->selectionModel()->setCurrentIndex(row, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  table_->scrollTo(row);
  return true;
}

bool SnapshotList::selectId(const QString& id) { return selectSnapshot(model_->rowOf(id)); }

void SnapshotList::setFilterText(const QString& text) { filter_->setText(text); }

void SnapshotList::setSetFilter(const QString& set) {
  set_filter_ = set;
  set_proxy_->setFilterRegularExpression(
      set.isEmpty() ? QRegularExpression() : QRegularExpression("^" + QRegularExpression::escape(set) + "$"));
}

std::vector<bool> SnapshotList::inSetFilter() const {
  std::vector<bool> in(static_cast<size_t>(model_->rowCount()), set_filter_.isEmpty());
  if (set_filter_.isEmpty()) return in;
  for (int r = 0; r < set_proxy_->rowCount(); ++r)
    in[static_cast<size_t>(set_proxy_->mapToSource(set_proxy_->index(r, 0)).row())] = true;
  return in;
}

int SnapshotList::visibleCount() const { return proxy_->rowCount(); }

}  // namespace hl
