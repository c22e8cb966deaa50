#include "widgets/results_model.h"

#include <cmath>

#include <QBrush>
#include <QColor>
#include <QFont>

#include "geometry/angles.h"

namespace hl {

namespace {

std::optional<double> degrees(const std::optional<double>& radians) {
  if (!radians) return std::nullopt;
  return rad2deg(*radians);
}

// Decimals shown per numeric column (the raw value stays available under Qt::UserRole).
int decimals(int column) {
  switch (column) {
    case ResultsModel::Distance:
    case ResultsModel::DistanceError:
    case ResultsModel::RelativeDistance: return 3;
    case ResultsModel::Used: return 0;
    default: return 2;
  }
}

}  // namespace

ResultsModel::ResultsModel(QObject* parent) : QAbstractTableModel(parent) {}

void ResultsModel::setResults(std::vector<MethodResult> rows) {
  beginResetModel();
  rows_ = std::move(rows);
  endResetModel();
}

QString ResultsModel::columnName(int column) {
  switch (column) {
    case Method: return QStringLiteral("method");
    case Status: return QStringLiteral("status");
    case Direction: return QStringLiteral("direction (deg)");
    case HeadingChange: return QStringLiteral("heading change (deg)");
    case Distance: return QStringLiteral("distance (m)");
    case RelativeDistance: return QStringLiteral("relative distance");
    case Used: return QStringLiteral("used");
    case Time: return QStringLiteral("time (ms)");
    case DirectionError: return QStringLiteral("direction error (deg)");
    case HeadingError: return QStringLiteral("heading error (deg)");
    case DistanceError: return QStringLiteral("distance error (m)");
    case Note: return QStringLiteral("note");
    default: return {};
  }
}

bool ResultsModel::numericColumn(int column) { return column >= Direction && column <= DistanceError; }

std::optional<double> ResultsModel::value(int row, int column) const {
  if (row < 0 || static_cast<std::size_t>(row) >= rows_.size()) return std::nullopt;
  const MethodResult& r = rows_[static_cast<std::size_t>(row)];
  const HomingVector& v = r.vector;
  std::optional<double> out;
  switch (column) {
    // A failed method's direction is a placeholder 0, not an estimate.
    case Direction: out = v.ok() && v.has_direction ? std::optional<double>(rad2deg(v.direction)) : std::nullopt; break;
    case HeadingChange: out = degrees(v.heading_change); break;
    case Distance: out = v.distance; break;
    case RelativeDistance: out = v.relative_distance; break;
    case Used: out = static_cast<double>(v.used); break;
    case Time: out = v.seconds * 1000.0; break;
    case DirectionError: out = r.errors ? degrees(r.errors->direction) : std::nullopt; break;
    case HeadingError: out = r.errors ? degrees(r.errors->heading_change) : std::nullopt; break;
    case DistanceError: out = r.errors ? r.errors->distance : std::nullopt; break;
    default: break;
  }
  if (out && !std::isfinite(*out)) return std::nullopt;
  return out;
}

QString ResultsModel::text(int row, int column) const {
  if (row < 0 || static_cast<std::size_t>(row) >= rows_.size()) return {};
  const MethodResult& r = rows_[static_cast<std::size_t>(row)];
  switch (column) {
    case Method: return QString::fromStdString(r.method);
    case Status: return QString::fromStdString(toString(r.vector.status));
    case Note: return QString::fromStdString(r.vector.reason);
    default: return {};
  }
}

int ResultsModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int ResultsModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant ResultsModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const int row = index.row(), column = index.column();
  const bool ok = rows_[static_cast<std::size_t>(row)].vector.ok();
  switch (role) {
    case Qt::DisplayRole:
      if (!numericColumn(column)) return text(row, column);
      if (auto v = value(row, column)) return QString::number(*v, 'f', decimals(column));
      return QString();
    case Qt::UserRole:
      if (!numericColumn(column)) return text(row, column);
      if (auto v = value(row, column)) return *v;
      return {};
    case Qt::ToolTipRole:
      if (column == Note || column == Status) return text(row, Note);
      return {};
    case Qt::TextAlignmentRole:
      return QVariant::fromValue(Qt::AlignVCenter | (numericColumn(column) ? Qt::AlignRight : Qt::AlignLeft));
    case Qt::ForegroundRole:
      if (!ok) return QBrush(QColor(170, 30, 30));
      return {};
    case Qt::FontRole:
      if (!ok) {
        QFont f;
        f.setItalic(true);
        return f;
      }
      return {};
    default: return {};
  }
}

QVariant ResultsModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  // The unit on a second line keeps numeric columns about as wide as their numbers.
  if (role == Qt::DisplayRole) return columnName(section).replace(QStringLiteral(" ("), QStringLiteral("\n("));
  if (role == Qt::TextAlignmentRole)
    return QVariant::fromValue(Qt::AlignVCenter | (numericColumn(section) ? Qt::AlignRight : Qt::AlignLeft));
  return {};
}

}  // namespace hl
