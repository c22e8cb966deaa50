#include "widgets/dataset_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

#include "widgets/map_view.h"
#include "widgets/snapshot_list.h"

namespace hl {

namespace {

QString idOf(const Dataset* ds, int index) {
  if (!ds || index < 0 || index >= static_cast<int>(ds->snapshots.size())) return QStringLiteral("—");
  return QString::fromStdString(ds->snapshots[static_cast<size_t>(index)].id);
}

}  // namespace

DatasetPanel::DatasetPanel(QWidget* parent)
    : QWidget(parent),
      sets_(new QComboBox),
      tabs_(new QTabWidget),
      list_(new SnapshotList),
      map_(new MapView),
      choice_(new QLabel),
      warnings_(new QLabel) {
  auto* use_home = new QPushButton(tr("Use as &home"));
  auto* use_current = new QPushButton(tr("Use as c&urrent"));
  use_home->setToolTip(tr("The selected snapshot becomes the home (Shift+Enter; Shift+click on the map)"));
  use_current->setToolTip(tr("The selected snapshot becomes the current view (Enter; click on the map)"));
  sets_->setToolTip(tr("Show one set of snapshots"));

  tabs_->addTab(list_, tr("List"));
  tabs_->addTab(map_, tr("Map"));

  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Set:")));
  top->addWidget(sets_, 1);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(use_home);
  buttons->addWidget(use_current);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(top);
  layout->addWidget(warnings_);
  layout->addWidget(tabs_, 1);
  layout->addLayout(buttons);
  layout->addWidget(choice_);
  choice_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  warnings_->setObjectName("datasetWarnings");
  warnings_->setWordWrap(true);
  warnings_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  warnings_->setStyleSheet("QLabel { background: #fff3cd; color: #664d03; border: 1px solid #e0c060; padding: 3px; }");
  warnings_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);  // long paths wrap, not widen
  warnings_->setVisible(false);

  connect(use_home, &QPushButton::clicked, this, [this] { chooseHome(list_->currentSnapshot()); });
  connect(use_current, &QPushButton::clicked, this, [this] { chooseCurrent(list_->currentSnapshot()); });
  auto* enter = new QShortcut(QKeySequence(Qt::Key_Return), list_->table(), nullptr, nullptr, Qt::WidgetShortcut);
  connect(enter, &QShortcut::activated, this, [this] { chooseCurrent(list_->currentSnapshot()); });
  auto* shift_enter =
      new QShortcut(QKeySequence(Qt::SHIFT | Qt::Key_Return), list_->table(), nullptr, nullptr, Qt::WidgetShortcut);
  connect(shift_enter, &QShortcut::activated, this, [this] { chooseHome(list_->currentSnapshot()); });
  connect(list_, &SnapshotList::currentSnapshotChanged, this, &DatasetPanel::snapshotSelected);
  connect(map_, &MapView::snapshotClicked, this, &DatasetPanel::pickFromMap);
  connect(sets_, &QComboBox::currentIndexChanged, this, [this] { applySetFilter(); });
  updateLabels();
}

void DatasetPanel::setDataset(std::shared_ptr<const Dataset> dataset) {
  dataset_ = std::move(dataset);
  home_ = current_ = -1;
  list_->setDataset(dataset_);
  map_->setDataset(dataset_);
  const QSignalBlocker block(sets_);
  sets_->clear();
  sets_->addItem(tr("All snapshots"), QString());
  if (dataset_)
    for (const auto& s : dataset_->sets()) sets_->addItem(QString::fromStdString(s), QString::fromStdString(s));
  sets_->setEnabled(sets_->count() > 1);
  // A dataset with positions opens on its map; one without (a plain image folder) on its list.
  bool positions = false;
  if (dataset_)
    for (const auto& s : dataset_->snapshots) positions = positions || s.ground_truth.has_value();
  tabs_->setTabEnabled(1, positions);
  QStringList warnings;
  if (dataset_)
    for (const auto& w : dataset_->warnings) warnings << QString::fromStdString(w).toHtmlEscaped();
  warnings_->setText(tr("<b>Warning:</b> %1").arg(warnings.join("<br><b>Warning:</b> ")));
  warnings_->setVisible(!warnings.isEmpty());
  updateLabels();
}

void DatasetPanel::setHome(int snapshot) {
  home_ = snapshot;
  map_->setHome(snapshot);
  updateLabels();
}

void DatasetPanel::setCurrent(int snapshot) {
  current_ = snapshot;
  map_->setCurrent(snapshot);
  updateLabels();
}

void DatasetPanel::setSetFilter(const QString& set) {
  const int i = sets_->findData(set);
  sets_->setCurrentIndex(i < 0 ? 0 : i);
  applySetFilter();
}

void DatasetPanel::applySetFilter() {
  list_->setSetFilter(sets_->currentData().toString());
  map_->setVisibleSnapshots(list_->inSetFilter());
}

void DatasetPanel::pickFromMap(int snapshot, Qt::KeyboardModifiers modifiers) {
  // A snapshot the set filter hides (picked on another map): show all sets, combo box included.
  const std::vector<bool> in = list_->inSetFilter();
  if (snapshot >= 0 && snapshot < static_cast<int>(in.size()) && !in[static_cast<size_t>(snapshot)]) setSetFilter({});
  list_->selectSnapshot(snapshot);
  if (modifiers & Qt::ShiftModifier) {
    chooseHome(snapshot);
  } else {
    chooseCurrent(snapshot);
  }
}

void DatasetPanel::chooseHome(int snapshot) {
  if (!dataset_ || snapshot < 0) return;
  setHome(snapshot);
  emit homeChosen(snapshot);
}

void DatasetPanel::chooseCurrent(int snapshot) {
  if (!dataset_ || snapshot < 0) return;
  setCurrent(snapshot);
  emit currentChosen(snapshot);
}

void DatasetPanel::updateLabels() {
  choice_->setText(
      tr("Home: <b>%1</b> &nbsp; Current: <b>%2</b>")
          .arg(idOf(dataset_.get(), home_).toHtmlEscaped(), idOf(dataset_.get(), current_).toHtmlEscaped()));
}

}  // namespace hl
