#include "homing/hsv_core.h"

#include <cmath>

#include "geometry/angles.h"
#include "util/statistics.h"

namespace hl {

double hsvRotationTerm(const Eigen::Vector3d& h, const Eigen::Vector3d& c) {
  return wrap(std::atan2(c.y(), c.x()) - std::atan2(h.y(), h.x()));
}

double hsvDistanceTerm(const Eigen::Vector3d& h, const Eigen::Vector3d& c) {
  const double sx = h.x() >= 0 ? 1.0 : -1.0;
  return sx * (c.norm() - h.norm());
}

HomingVector hsvEstimate(const std::vector<HsvPair>& pairs, const HsvOptions& o, std::vector<MatchFlags> flags) {
  std::vector<bool> keep(pairs.size(), true);
  if (o.outlier_rejection == OutlierRejection::Ransac && pairs.size() >= 2) {
    std::vector<Eigen::Vector2d> h, c;
    std::vector<double> range;
    for (const auto& p : pairs) {
      h.push_back(p.home.head<2>());
      c.push_back(p.current.head<2>());
      range.push_back(p.current.head<2>().norm());
    }
    const auto fit = ransacPlanarMotion(h, c, range, o.ransac);
    if (!fit) {
      HomingVector v = failure(HomingStatus::Degenerate, "ransac found no consistent rigid motion", flags.size());
      v.flags = std::move(flags);
      return v;
    }
    keep = fit->inlier;
  }
  std::vector<double> rot, dist;
  for (size_t k = 0; k < pairs.size(); ++k) {
    MatchFlags& f = flags[pairs[k].match];
    if (!keep[k]) {
      f.set(MatchFlag::Outlier);
      continue;
    }
    rot.push_back(hsvRotationTerm(pairs[k].home, pairs[k].current));
    dist.push_back(hsvDistanceTerm(pairs[k].home, pairs[k].current));
    f.set(MatchFlag::Used);
  }
  if (static_cast<int>(rot.size()) < o.min_matches) {
    HomingVector v =
        failure(HomingStatus::TooFewMatches,
                std::to_string(rot.size()) + " usable matches, need " + std::to_string(o.min_matches), flags.size());
    for (auto& f : flags) f.clear(MatchFlag::Used);
    v.flags = std::move(flags);
    return v;
  }
  const bool med = o.aggregate == Aggregate::Median;
  // Eq. 3 averages angle differences: as angles (an arithmetic mean of wrapped differences
  // collapses to 0 when they straddle +-180 degrees, e.g. with home behind a turned robot).
  const double a = med ? circularMedian(rot) : circularMean(rot);
  const double d = med ? median(dist) : mean(dist);
  HomingVector v;
  v.heading_change = a;
  v.distance = std::abs(d);
  v.direction = d >= 0 ? a : wrap(a + kPi);
  v.flags = std::move(flags);
  return v;
}

}  // namespace hl
