#pragma once
// The results of several homing methods on one pair as a table model, one row per method.
// Display text is rounded for reading; Qt::UserRole gives the raw number for sorting and
// export (degrees, metres, milliseconds as the column names say; an invalid QVariant where
// the value is unknown) or, in the text columns, the text itself.
//
//   auto* m = new hl::ResultsModel(this);
//   m->setResults(hl::runMethods(input, hl::methodNames(), options, truth));
//   proxy->setSortRole(Qt::UserRole);  proxy->setSourceModel(m);

#include <optional>
#include <vector>

#include <QAbstractTableModel>
#include <QString>

#include "homing/comparison.h"

namespace hl {

class ResultsModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column {
    Method,
    Status,
    Direction,         // deg
    HeadingChange,     // deg
    Distance,          // m
    RelativeDistance,  // fraction of the first estimate
    Used,              // correspondences
    Time,              // ms
    DirectionError,    // deg
    HeadingError,      // deg
    DistanceError,     // m
    Note,              // HomingVector::reason
    ColumnCount
  };

  explicit ResultsModel(QObject* parent = nullptr);

  void setResults(std::vector<MethodResult> rows);
  const std::vector<MethodResult>& results() const { return rows_; }

  // "direction (deg)" etc.: the header, also the CSV header.
  static QString columnName(int column);
  static bool numericColumn(int column);
  // The raw value of a numeric cell (units as the column name says); nullopt where unknown.
  std::optional<double> value(int row, int column) const;
  // The text of a text cell (method, status, note).
  QString text(int row, int column) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 private:
  std::vector<MethodResult> rows_;
};

}  // namespace hl
