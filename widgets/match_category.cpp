#include "widgets/match_category.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <QStringList>

#include "geometry/angles.h"

namespace hl {

MatchCategory matchCategory(const MatchFlags& flags) {
  // A rejection explains more than "used" (a method never uses what it rejected, but be safe).
  if (flags.has(MatchFlag::Outlier)) return MatchCategory::Outlier;
  if (flags.has(MatchFlag::FilteredNear)) return MatchCategory::FilteredNear;
  if (flags.has(MatchFlag::NoDepth)) return MatchCategory::NoDepth;
  if (flags.has(MatchFlag::Used)) return MatchCategory::Used;
  return MatchCategory::Kept;
}

MatchCategory categoryAt(int index) {
  if (index < 0 || index >= kMatchCategoryCount)
    throw std::invalid_argument("categoryAt: index " + std::to_string(index) + " is not a match category");
  return static_cast<MatchCategory>(index);
}

QString categoryName(MatchCategory c) {
  switch (c) {
    case MatchCategory::Used: return QStringLiteral("used");
    case MatchCategory::Outlier: return QStringLiteral("outlier");
    case MatchCategory::FilteredNear: return QStringLiteral("filtered (near)");
    case MatchCategory::NoDepth: return QStringLiteral("no depth");
    case MatchCategory::Kept: return QStringLiteral("kept");
  }
  return {};
}

QColor categoryColour(MatchCategory c) {
  // Saturated and light enough to stand out on grey and colour photos alike.
  switch (c) {
    case MatchCategory::Used: return QColor(40, 220, 70);
    case MatchCategory::Outlier: return QColor(240, 50, 50);
    case MatchCategory::FilteredNear: return QColor(255, 150, 20);
    case MatchCategory::NoDepth: return QColor(120, 150, 210);
    case MatchCategory::Kept: return QColor(250, 230, 40);
  }
  return {};
}

QString describeObservation(const FeatureObservation& o, std::optional<double> depth) {
  const auto finite = [](const std::optional<double>& v) { return v && std::isfinite(*v); };
  QStringList parts;
  parts << QStringLiteral("u %1, v %2").arg(o.pixel.x, 0, 'f', 1).arg(o.pixel.y, 0, 'f', 1);
  if (finite(o.bearing)) parts << QStringLiteral("bearing %1\u00b0").arg(rad2deg(*o.bearing), 0, 'f', 1);
  if (finite(o.elevation)) parts << QStringLiteral("elevation %1\u00b0").arg(rad2deg(*o.elevation), 0, 'f', 1);
  if (finite(depth)) parts << QStringLiteral("depth %1 m").arg(*depth, 0, 'f', 2);
  if (o.point && o.point->allFinite())
    parts << QStringLiteral("point (%1, %2, %3) m")
                 .arg(o.point->x(), 0, 'f', 2)
                 .arg(o.point->y(), 0, 'f', 2)
                 .arg(o.point->z(), 0, 'f', 2);
  return parts.join(QStringLiteral(" \u00b7 "));
}

}  // namespace hl
