#include "widgets/results_table.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include <QApplication>
#include <QClipboard>
#include <QFile>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <cstdio>

#include "dataset/load.h"
#include "geometry/angles.h"
#include "homing/registry.h"
#include "pipeline/pair_matching.h"
#include "testing.h"
#include "widgets/results_model.h"

namespace hl {
namespace {

// Every registered method on one real lab-stereo pair (home and a grid cell), run once.
const std::vector<MethodResult>& labResults() {
  static const std::vector<MethodResult> rows = [] {
    const Dataset ds = loadDataset(test::sourceRoot() / "datasets" / "lab-stereo");
    const Snapshot* home = nullptr;
    const Snapshot* current = nullptr;
    for (const Snapshot& s : ds.snapshots) {
      if (s.id == "home") home = &s;
      if (s.id == "g_2_1") current = &s;
    }
    if (!home || !current) throw std::runtime_error("lab-stereo lacks snapshot home or g_2_1");
    const PairMatches pair = matchSnapshots(ds, *home, *current, FeatureOptions{}, nullptr);
    return runMethods(homingInput(pair, *home, *current, ds), methodNames(), HomingOptions{},
                      homingTruth(*current->ground_truth, *home->ground_truth));
  }();
  return rows;
}

MethodResult synthetic(const std::string& method, double direction_deg, std::string reason = {}) {
  MethodResult r;
  r.method = method;
  r.vector.direction = deg2rad(direction_deg);
  r.vector.reason = std::move(reason);
  return r;
}

// RFC 4180 records (CRLF line ends, quoted fields may hold commas, quotes and line breaks).
std::vector<std::vector<QString>> parseCsv(const QString& text) {
  std::vector<std::vector<QString>> records;
  std::vector<QString> record;
  QString field;
  bool quoted = false;
  for (qsizetype i = 0; i < text.size(); ++i) {
    const QChar ch = text[i];
    if (quoted) {
      if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        field += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      record.push_back(field);
      field.clear();
    } else if (ch == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      record.push_back(field);
      field.clear();
      records.push_back(record);
      record.clear();
      ++i;
    } else {
      field += ch;
    }
  }
  if (!field.isEmpty() || !record.empty()) {
    record.push_back(field);
    records.push_back(record);
  }
  return records;
}

TEST(ResultsTable, OneRowPerMethodInTheGivenOrder) {
  const auto& rows = labResults();
  const auto names = methodNames();
  ASSERT_EQ(rows.size(), names.size());
  ResultsTable t;
  EXPECT_EQ(t.rowCount(), 0);
  t.showMessage("Computing\u2026");
  EXPECT_EQ(t.message(), "Computing\u2026");
  t.setResults(rows);
  EXPECT_EQ(t.message(), "");  // new results replace the progress line
  EXPECT_EQ(t.rowCount(), static_cast<int>(names.size()));
  EXPECT_EQ(t.table()->model()->rowCount(), static_cast<int>(names.size()));
  EXPECT_EQ(t.table()->model()->columnCount(), ResultsModel::ColumnCount);
  for (int r = 0; r < t.rowCount(); ++r)
    EXPECT_EQ(t.table()->model()->index(r, ResultsModel::Method).data().toString().toStdString(),
              names[static_cast<std::size_t>(r)]);
  t.clear();
  EXPECT_EQ(t.rowCount(), 0);
}

TEST(ResultsTable, CsvHasHeaderAndParsesBackTheDirections) {
  const auto& rows = labResults();
  ResultsTable t;
  t.setResults(rows);
  const auto records = parseCsv(t.toCsv());
  ASSERT_EQ(records.size(), rows.size() + 1);
  ASSERT_EQ(records[0].size(), static_cast<std::size_t>(ResultsModel::ColumnCount));
  EXPECT_EQ(records[0][ResultsModel::Method], "method");
  EXPECT_EQ(records[0][ResultsModel::Direction], "direction (deg)");
  int ok_rows = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    SCOPED_TRACE(rows[r].method);
    const auto& rec = records[r + 1];
    ASSERT_EQ(rec.size(), static_cast<std::size_t>(ResultsModel::ColumnCount));
    EXPECT_EQ(rec[ResultsModel::Method].toStdString(), rows[r].method);
    EXPECT_EQ(rec[ResultsModel::Status].toStdString(), toString(rows[r].vector.status));
    if (!rows[r].vector.ok()) {
      EXPECT_EQ(rec[ResultsModel::Direction], "");  // a failed method has no direction
      continue;
    }
    ++ok_rows;
    bool parsed = false;
    const double direction = rec[ResultsModel::Direction].toDouble(&parsed);
    ASSERT_TRUE(parsed) << rec[ResultsModel::Direction].toStdString();
    EXPECT_DOUBLE_EQ(direction, rad2deg(rows[r].vector.direction));  // full precision
    EXPECT_EQ(rec[ResultsModel::Used].toInt(), rows[r].vector.used);
  }
  int correspondence_methods = 0;
  for (const auto& m : methodTable()) correspondence_methods += !m.whole_image;  // a strip is no panorama
  std::printf("[ measured ] %d of %zu methods ok\n", ok_rows, rows.size());
  EXPECT_EQ(ok_rows, correspondence_methods) << "every correspondence method homes on this clean simulated pair";
}

TEST(ResultsTable, CsvQuotesNotesAndLeavesUnknownsEmpty) {
  ResultsTable t;
  std::vector<MethodResult> rows = {synthetic("hsv", 10.0, "caveat: a, \"b\"\nc")};
  rows.push_back(MethodResult{"rhsv", failure(HomingStatus::TooFewMatches, "only 2 matches", 2), std::nullopt});
  t.setResults(rows);
  const auto records = parseCsv(t.toCsv());
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[1][ResultsModel::Note], "caveat: a, \"b\"\nc");
  EXPECT_EQ(records[1][ResultsModel::Distance], "");        // unknown scale
  EXPECT_EQ(records[1][ResultsModel::DirectionError], "");  // no truth given
  EXPECT_EQ(records[2][ResultsModel::Status], "too-few-matches");
  EXPECT_EQ(records[2][ResultsModel::Note], "only 2 matches");
  // The failed row looks different and shows no direction.
  const QAbstractItemModel* m = t.table()->model();
  EXPECT_FALSE(m->index(0, ResultsModel::Method).data(Qt::ForegroundRole).isValid());
  EXPECT_TRUE(m->index(1, ResultsModel::Method).data(Qt::ForegroundRole).isValid());
  EXPECT_EQ(m->index(1, ResultsModel::Direction).data().toString(), "");
  EXPECT_FALSE(m->index(1, ResultsModel::Direction).data(Qt::UserRole).isValid());
  EXPECT_EQ(m->index(0, ResultsModel::Direction).data().toString(), "10.00");
  EXPECT_TRUE(m->index(0, ResultsModel::Direction).data(Qt::TextAlignmentRole).value<Qt::Alignment>() & Qt::AlignRight);
}

// Every note is readable whole in the notes pane (the table's note column is hidden), and a
// large direction error of HSV or RHSV says why it can be right.
TEST(ResultsTable, NotesPaneShowsEveryNoteWholeAndExplainsHsvsLargeErrors) {
  ResultsTable t;
  std::vector<MethodResult> rows = {synthetic("hsv", 10.0), synthetic("argyros", 10.0),
                                    synthetic("rhsv", 10.0, "tilt compensation off")};
  rows.push_back(MethodResult{
      "alv", failure(HomingStatus::Degenerate, "needs the home and current compass headings", 2), std::nullopt});
  for (auto& r : rows) r.errors = MethodErrors{deg2rad(148.0), std::nullopt, std::nullopt};
  t.setResults(rows);
  const QString notes = t.notesText();
  EXPECT_TRUE(notes.contains("alv (degenerate): needs the home and current compass headings")) << notes.toStdString();
  EXPECT_TRUE(notes.contains("hsv (ok): direction error 148°: its direction is the turn-then-drive command"))
      << notes.toStdString();
  EXPECT_TRUE(notes.contains("rhsv (ok): tilt compensation off; direction error 148°")) << notes.toStdString();
  EXPECT_FALSE(notes.contains("argyros")) << "a bearing method's error is just an error";
  EXPECT_TRUE(t.table()->isColumnHidden(ResultsModel::Note));
  rows[0].errors->direction = deg2rad(20.0);  // small: nothing to explain
  t.setResults({rows[0]});
  EXPECT_EQ(t.notesText(), "");
  t.clear();
  EXPECT_EQ(t.notesText(), "");
}

TEST(ResultsTable, ExportWritesTheCsvAndNamesAnUnwritableFile) {
  test::TempDir tmp;
  ResultsTable t;
  t.setResults(labResults());
  const QString good = QString::fromStdString((tmp.path() / "results.csv").string());
  QString error;
  ASSERT_TRUE(t.exportCsv(good, &error)) << error.toStdString();
  QFile f(good);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const QByteArray bytes = f.readAll();
  EXPECT_FALSE(bytes.isEmpty());
  EXPECT_EQ(QString::fromUtf8(bytes), t.toCsv());

  const QString bad = QString::fromStdString((tmp.path() / "missing-folder" / "results.csv").string());
  error.clear();
  EXPECT_FALSE(t.exportCsv(bad, &error));
  EXPECT_TRUE(error.contains(bad)) << error.toStdString();
  EXPECT_FALSE(QFile::exists(bad));
}

TEST(ResultsTable, SortsNumericColumnsByValue) {
  ResultsTable t;
  // As text "10.00" < "100.00" < "2.00" < "35.00"; as numbers 2 < 10 < 35 < 100.
  t.setResults({synthetic("a", 10.0), synthetic("b", 100.0), synthetic("c", 2.0), synthetic("d", 35.0)});
  t.table()->sortByColumn(ResultsModel::Direction, Qt::AscendingOrder);
  const QAbstractItemModel* m = t.table()->model();
  QStringList order;
  for (int r = 0; r < m->rowCount(); ++r) order << m->index(r, ResultsModel::Method).data().toString();
  EXPECT_EQ(order.join(","), "c,a,d,b");

  // The real table by compute time: non-decreasing, unknown values last.
  t.setResults(labResults());
  for (const int column : {static_cast<int>(ResultsModel::Time), static_cast<int>(ResultsModel::DirectionError)}) {
    t.table()->sortByColumn(column, Qt::AscendingOrder);
    bool unknown_seen = false;
    double previous = -1e300;
    for (int r = 0; r < m->rowCount(); ++r) {
      const QVariant v = m->index(r, column).data(Qt::UserRole);
      if (!v.isValid()) {
        unknown_seen = true;
        continue;
      }
      EXPECT_FALSE(unknown_seen) << "a known value after an unknown one in column " << column;
      EXPECT_GE(v.toDouble(), previous) << "row " << r << " column " << column;
      previous = v.toDouble();
    }
  }
}

TEST(ResultsTable, SelectionReportsTheMethodAndCopies) {
  ResultsTable t;
  t.resize(900, 400);
  t.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&t));
  t.setResults(labResults());
  QSignalSpy selected(&t, &ResultsTable::methodSelected);

  const QModelIndex third = t.table()->model()->index(2, ResultsModel::Status);
  QTest::mouseClick(t.table()->viewport(), Qt::LeftButton, {}, t.table()->visualRect(third).center());
  ASSERT_EQ(selected.count(), 1);
  const std::string third_method = labResults()[2].method;
  EXPECT_EQ(selected.at(0).at(0).toString().toStdString(), third_method);

  t.selectMethod("rhsv");  // programmatic: no signal
  EXPECT_EQ(t.selectedMethod(), "rhsv");
  EXPECT_EQ(selected.count(), 1);
  t.copyToClipboard();
  const QStringList copied = QApplication::clipboard()->text().split('\n', Qt::SkipEmptyParts);
  ASSERT_EQ(copied.size(), 2);
  EXPECT_TRUE(copied[0].startsWith("method\tstatus\tdirection (deg)"));
  EXPECT_TRUE(copied[1].startsWith("rhsv\t"));

  t.selectMethod("no-such-method");
  EXPECT_EQ(t.selectedMethod(), "");
  t.copyToClipboard();  // nothing selected: every row
  EXPECT_EQ(QApplication::clipboard()->text().split('\n', Qt::SkipEmptyParts).size(), t.rowCount() + 1);
}

}  // namespace
}  // namespace hl
