#include "widgets/results_table.h"

#include <algorithm>

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QFileDialog>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QSaveFile>
#include <QScrollBar>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QStringList>
#include <QTableView>
#include <QTextBrowser>
#include <QToolBar>
#include <QVBoxLayout>

#include "geometry/angles.h"
#include "homing/registry.h"
#include "widgets/results_model.h"

namespace hl {

namespace {

// RFC 4180: quote fields holding a comma, quote or line break; double inner quotes.
QString csvField(const QString& s) {
  if (!s.contains(QLatin1Char(',')) && !s.contains(QLatin1Char('"')) && !s.contains(QLatin1Char('\n')) &&
      !s.contains(QLatin1Char('\r')))
    return s;
  QString q = s;
  q.replace(QLatin1String("\""), QLatin1String("\"\""));
  return QLatin1Char('"') + q + QLatin1Char('"');
}

// Tab-separated cells cannot hold tabs or line breaks.
QString tsvField(QString s) {
  s.replace(QLatin1Char('\t'), QLatin1Char(' '));
  s.replace(QLatin1Char('\n'), QLatin1Char(' '));
  s.replace(QLatin1Char('\r'), QLatin1Char(' '));
  return s;
}

}  // namespace

ResultsTable::ResultsTable(QWidget* parent)
    : QWidget(parent),
      model_(new ResultsModel(this)),
      proxy_(new QSortFilterProxyModel(this)),
      message_(new QLabel),
      table_(new QTableView),
      notes_(new QTextBrowser),
      copy_(new QAction(tr("Copy"), this)),
      export_(new QAction(tr("Export CSV…"), this)) {
  proxy_->setSourceModel(model_);
  proxy_->setSortRole(Qt::UserRole);  // numbers sort as numbers; unknown values sort last

  table_->setModel(proxy_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setAlternatingRowColors(true);
  table_->setWordWrap(false);
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->horizontalHeader()->setHighlightSections(false);
  table_->horizontalHeader()->setStretchLastSection(true);
  // The given order (e.g. the registry's) until the user clicks a header.
  table_->horizontalHeader()->setSortIndicator(-1, Qt::AscendingOrder);
  table_->setSortingEnabled(true);
  table_->setContextMenuPolicy(Qt::CustomContextMenu);
  connect(table_, &QTableView::customContextMenuRequested, this, &ResultsTable::showContextMenu);

  copy_->setShortcut(QKeySequence::Copy);
  copy_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  copy_->setToolTip(tr("Copy the selected rows (all if none) as tab-separated text"));
  connect(copy_, &QAction::triggered, this, &ResultsTable::copyToClipboard);
  export_->setToolTip(tr("Save the table as CSV"));
  connect(export_, &QAction::triggered, this, &ResultsTable::exportWithDialog);
  addAction(copy_);  // the shortcut works wherever the focus is inside this widget

  auto* toolbar = new QToolBar;
  toolbar->setIconSize(QSize(16, 16));
  toolbar->addAction(copy_);
  toolbar->addAction(export_);

  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  message_->setVisible(false);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addWidget(toolbar);
  layout->addWidget(message_);
  notes_->setObjectName("notes");
  notes_->setOpenLinks(false);
  notes_->setPlaceholderText(tr("Notes: why a method failed, or its caveats, appear here."));
  table_->setColumnHidden(ResultsModel::Note, true);  // shown whole in the notes pane
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(table_);
  split->addWidget(notes_);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 1);
  split->setChildrenCollapsible(false);
  layout->addWidget(split, 1);

  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& cur) {
    if (selecting_ || !cur.isValid()) return;
    emit methodSelected(proxy_->index(cur.row(), ResultsModel::Method).data().toString());
  });
}

void ResultsTable::setResults(std::vector<MethodResult> rows) {
  model_->setResults(std::move(rows));
  showMessage({});
  for (int c = 0; c + 1 < ResultsModel::ColumnCount; ++c) table_->resizeColumnToContents(c);
  updateNotes();
}

namespace {

// Why a large direction error can be right: HSV and RHSV output their controller's command
// (turn by a, then drive along x), which points home only when home lies on the robot's axis
// after the turn (docs/algorithms.md, "HSV"). Said where the truth shows a large error.
QString directionCaveat(const MethodResult& r) {
  constexpr double kLarge = 45.0 * kPi / 180.0;
  if (!r.errors || !r.errors->direction || *r.errors->direction <= kLarge) return {};
  MotionKind motion;
  try {
    motion = methodInfo(r.method).motion;
  } catch (const std::invalid_argument&) {
    return {};  // a row of a method this build does not register
  }
  if (motion != MotionKind::StereoStep && motion != MotionKind::StereoSonar) return {};
  return QObject::tr(
             "direction error %1°: its direction is the turn-then-drive command of Fang & Lyons 2018 "
             "(turn by the heading change, then drive along the new heading), not a bearing to home; it "
             "points home only when home lies on the robot's axis after the turn.")
      .arg(rad2deg(*r.errors->direction), 0, 'f', 0);
}

}  // namespace

void ResultsTable::updateNotes() {
  QString html;
  for (int r = 0; r < model_->rowCount(); ++r) {
    QString note = model_->text(r, ResultsModel::Note);
    const QString caveat = directionCaveat(model_->results()[static_cast<size_t>(r)]);
    if (!caveat.isEmpty()) note = note.isEmpty() ? caveat : note + "; " + caveat;
    if (note.isEmpty()) continue;
    html += QStringLiteral("<p style='margin:0 0 4px 0'><b>%1</b> (%2): %3</p>")
                .arg(model_->text(r, ResultsModel::Method).toHtmlEscaped(),
                     model_->text(r, ResultsModel::Status).toHtmlEscaped(), note.toHtmlEscaped());
  }
  notes_->setHtml(html);
}

QString ResultsTable::notesText() const { return notes_->toPlainText(); }

int ResultsTable::heightForRows(int rows) const {
  const int row = table_->verticalHeader()->defaultSectionSize();
  const int header = table_->horizontalHeader()->sizeHint().height();
  const int scrollbar = table_->horizontalScrollBar()->sizeHint().height();
  return rows * row + header + scrollbar + 2 * table_->frameWidth() + layout()->itemAt(0)->sizeHint().height() + 8;
}

const std::vector<MethodResult>& ResultsTable::results() const { return model_->results(); }

void ResultsTable::clear() {
  model_->setResults({});
  updateNotes();
  showMessage({});
}

void ResultsTable::showMessage(const QString& text) {
  message_->setText(text);
  message_->setVisible(!text.isEmpty());
}

QString ResultsTable::message() const { return message_->text(); }

int ResultsTable::rowCount() const { return model_->rowCount(); }

QString ResultsTable::toCsv() const {
  QStringList lines;
  QStringList header;
  for (int c = 0; c < ResultsModel::ColumnCount; ++c) header << csvField(ResultsModel::columnName(c));
  lines << header.join(QLatin1Char(','));
  for (int r = 0; r < model_->rowCount(); ++r) {
    QStringList cells;
    for (int c = 0; c < ResultsModel::ColumnCount; ++c) {
      if (!ResultsModel::numericColumn(c)) {
        cells << csvField(model_->text(r, c));
      } else if (auto v = model_->value(r, c)) {
        cells << QString::number(*v, 'g', 17);  // locale-independent, round-trips a double
      } else {
        cells << QString();
      }
    }
    lines << cells.join(QLatin1Char(','));
  }
  return lines.join(QLatin1String("\r\n")) + QLatin1String("\r\n");
}

bool ResultsTable::exportCsv(const QString& path, QString* error) const {
  const auto fail = [&](const QString& why) {
    if (error) *error = tr("cannot write %1: %2").arg(path, why);
    return false;
  };
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return fail(file.errorString());
  const QByteArray bytes = toCsv().toUtf8();
  if (file.write(bytes) != bytes.size()) {
    const QString why = file.errorString();
    file.cancelWriting();
    return fail(why);
  }
  if (!file.commit()) return fail(file.errorString());
  return true;
}

void ResultsTable::copyToClipboard() const {
  std::vector<int> rows;
  for (const QModelIndex& i : table_->selectionModel()->selectedRows()) rows.push_back(i.row());
  if (rows.empty())
    for (int r = 0; r < proxy_->rowCount(); ++r) rows.push_back(r);
  std::sort(rows.begin(), rows.end());  // as shown, whatever order they were selected in
  QStringList lines;
  QStringList header;
  for (int c = 0; c < ResultsModel::ColumnCount; ++c) header << ResultsModel::columnName(c);
  lines << header.join(QLatin1Char('\t'));
  for (const int r : rows) {
    QStringList cells;
    for (int c = 0; c < ResultsModel::ColumnCount; ++c) cells << tsvField(proxy_->index(r, c).data().toString());
    lines << cells.join(QLatin1Char('\t'));
  }
  QApplication::clipboard()->setText(lines.join(QLatin1Char('\n')) + QLatin1Char('\n'));
}

void ResultsTable::selectMethod(const QString& method) {
  selecting_ = true;
  QModelIndex found;
  for (int r = 0; r < proxy_->rowCount() && !found.isValid(); ++r)
    if (proxy_->index(r, ResultsModel::Method).data().toString() == method) found = proxy_->index(r, 0);
  if (found.isValid()) {
    table_->selectionModel()->setCurrentIndex(found, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    table_->scrollTo(found);
  } else {
    table_->selectionModel()->clearSelection();
    table_->selectionModel()->setCurrentIndex({}, QItemSelectionModel::NoUpdate);
  }
  selecting_ = false;
}

QString ResultsTable::selectedMethod() const {
  const QModelIndex cur = table_->selectionModel()->currentIndex();
  return cur.isValid() ? proxy_->index(cur.row(), ResultsModel::Method).data().toString() : QString();
}

void ResultsTable::exportWithDialog() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export results"), QStringLiteral("results.csv"),
                                                    tr("CSV files (*.csv);;All files (*)"));
  if (path.isEmpty()) return;
  QString error;
  if (!exportCsv(path, &error)) QMessageBox::warning(this, tr("Export failed"), error);
}

void ResultsTable::showContextMenu(const QPoint& pos) {
  QMenu menu(this);
  menu.addAction(copy_);
  menu.addAction(export_);
  menu.exec(table_->viewport()->mapToGlobal(pos));
}

}  // namespace hl
