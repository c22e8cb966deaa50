#include "widgets/display_format.h"

#include <cmath>

#include "geometry/angles.h"

namespace hl {

namespace {
bool present(const std::optional<double>& v) { return v && std::isfinite(*v); }
}  // namespace

QString absentText() { return QStringLiteral("\u2014"); }

QString formatDegrees(std::optional<double> radians, int decimals) {
  if (!present(radians)) return absentText();
  return QString::number(rad2deg(*radians), 'f', decimals) + QStringLiteral("\u00b0");
}

QString formatMetres(std::optional<double> metres, int decimals) {
  if (!present(metres)) return absentText();
  return QString::number(*metres, 'f', decimals) + QStringLiteral(" m");
}

QString formatSeconds(std::optional<double> seconds, int decimals) {
  if (!present(seconds)) return absentText();
  return QString::number(*seconds, 'f', decimals) + QStringLiteral(" s");
}

}  // namespace hl
