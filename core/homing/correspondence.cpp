#include "homing/correspondence.h"

#include <cmath>

namespace hl {

std::optional<Eigen::Vector3d> pointOf(const FeatureObservation& o) {
  if (o.point && o.point->allFinite()) return o.point;
  return std::nullopt;
}

std::optional<double> bearingOf(const FeatureObservation& o) {
  if (o.bearing && std::isfinite(*o.bearing)) return o.bearing;
  const auto p = pointOf(o);
  if (p && (p->x() != 0 || p->y() != 0)) return std::atan2(p->y(), p->x());
  return std::nullopt;
}

std::optional<double> elevationOf(const FeatureObservation& o) {
  if (o.elevation && std::isfinite(*o.elevation)) return o.elevation;
  const auto p = pointOf(o);
  if (p && p->norm() > 0) return std::atan2(p->z(), std::hypot(p->x(), p->y()));
  return std::nullopt;
}

}  // namespace hl
