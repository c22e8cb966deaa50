#pragma once
// The homing methods' results on one pair, one row per method (ResultsModel), sortable by
// any column's value, with a message line above, Copy (Ctrl+C) and Export CSV… in a
// toolbar and the context menu. Selecting a row reports its method. Each method's note (why
// it failed, or a caveat) is listed whole, wrapped, in a pane beside the table, where the
// table's last column could only show its start.
//
//   auto* t = new hl::ResultsTable;
//   t->setResults(hl::runMethods(input, hl::methodNames(), options, truth));
//   connect(t, &hl::ResultsTable::methodSelected, view, [](const QString& m) { ... });
//   QString error;  if (!t->exportCsv("results.csv", &error)) warn(error);

#include <vector>

#include <QString>
#include <QWidget>

#include "homing/comparison.h"

class QAction;
class QLabel;
class QTextBrowser;
class QSortFilterProxyModel;
class QTableView;

namespace hl {

class ResultsModel;

class ResultsTable : public QWidget {
  Q_OBJECT

 public:
  explicit ResultsTable(QWidget* parent = nullptr);

  // Replaces the rows (in the given order until the user sorts) and clears the message.
  void setResults(std::vector<MethodResult> rows);
  const std::vector<MethodResult>& results() const;
  // No rows, no message.
  void clear();
  // A line above the table ("Computing…", "home = current: no vector", errors); "" hides it.
  void showMessage(const QString& text);
  QString message() const;

  int rowCount() const;
  // The notes pane's text: one "method (status): note" line per row with a note, in row order.
  QString notesText() const;
  // Height that shows `rows` rows, the header and the toolbar without scrolling.
  int heightForRows(int rows) const;
  QTableView* table() const { return table_; }
  ResultsModel* model() const { return model_; }

  // Header + one row per method in the model's (given) order, C locale, full precision,
  // RFC 4180 quoting; empty fields where a value is unknown.
  QString toCsv() const;
  // Atomic (QSaveFile); on failure `error` (if given) names the file.
  bool exportCsv(const QString& path, QString* error) const;
  // Selected rows (all if none) as shown, tab-separated with the header.
  void copyToClipboard() const;
  // Selects the row of `method` (no row if absent); does not emit methodSelected.
  void selectMethod(const QString& method);
  // The current row's method, "" if none.
  QString selectedMethod() const;

 signals:
  void methodSelected(const QString& method);  // the user selected a row

 private:
  void exportWithDialog();
  void showContextMenu(const QPoint& pos);
  void updateNotes();

  ResultsModel* model_;
  QSortFilterProxyModel* proxy_;
  QLabel* message_;
  QTableView* table_;
  QTextBrowser* notes_;
  QAction* copy_;
  QAction* export_;
  bool selecting_ = false;  // selectMethod in progress: not the user
};

}  // namespace hl
