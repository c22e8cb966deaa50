#include "homing/hsv.h"

#include <cmath>
#include <sstream>

#include "homing/hsv_core.h"

namespace hl {

std::string toString(StopRule r) { return r == StopRule::Paper ? "paper" : "both-within"; }
std::string toString(Aggregate a) { return a == Aggregate::Median ? "median" : "mean"; }
std::string toString(OutlierRejection o) { return o == OutlierRejection::Ransac ? "ransac" : "none"; }

std::optional<StopRule> stopRuleFromString(const std::string& s) {
  if (s == "both-within") return StopRule::BothWithin;
  if (s == "paper") return StopRule::Paper;
  return std::nullopt;
}
std::optional<Aggregate> aggregateFromString(const std::string& s) {
  if (s == "mean") return Aggregate::Mean;
  if (s == "median") return Aggregate::Median;
  return std::nullopt;
}
std::optional<OutlierRejection> outlierRejectionFromString(const std::string& s) {
  if (s == "none") return OutlierRejection::None;
  if (s == "ransac") return OutlierRejection::Ransac;
  return std::nullopt;
}

std::string HsvOptions::check() const {
  std::ostringstream e;
  if (!(g_a > 0 && g_a <= 1)) e << "g_a must be in (0, 1]; ";
  if (!(g_d > 0 && g_d <= 1)) e << "g_d must be in (0, 1]; ";
  if (!(tol >= 0 && tol <= kPi)) e << "tol must be in [0, 180] deg; ";
  if (!(dtol >= 0) || !std::isfinite(dtol)) e << "dtol must be >= 0; ";
  if (min_matches < 1) e << "min_matches must be >= 1; ";
  if (outlier_rejection == OutlierRejection::Ransac) {
    if (const std::string r = ransac.check(); !r.empty()) e << "ransac: " << r << "; ";
  }
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

bool shouldStop(const HomingVector& v, const HsvOptions& o) {
  if (!v.ok() || !v.heading_change || !v.distance) return false;
  const bool a_in = std::abs(*v.heading_change) <= o.tol;
  const bool d_in = std::abs(*v.distance) <= o.dtol;
  return o.stop_rule == StopRule::Paper ? (a_in || d_in) : (a_in && d_in);
}

HsvMotion hsvMotion(const HomingVector& v, const HsvOptions& o) {
  if (!v.ok() || !v.heading_change || !v.distance) return {};
  const double a = *v.heading_change;
  const double sign = std::cos(v.direction - a) >= 0 ? 1.0 : -1.0;  // direction is a or a + pi
  return {o.g_a * a, o.g_d * sign * *v.distance};
}

HomingVector HsvMethod::run(const HomingInput& in) const {
  std::vector<MatchFlags> flags(in.matches.size());
  std::vector<HsvPair> pairs;
  for (size_t i = 0; i < in.matches.size(); ++i) {
    const auto h = pointOf(in.matches[i].home), c = pointOf(in.matches[i].current);
    if (!h || !c || h->head<2>().norm() == 0 || c->head<2>().norm() == 0) {
      flags[i].set(MatchFlag::NoDepth);
      continue;
    }
    pairs.push_back({i, *h, *c});
  }
  return hsvEstimate(pairs, o_, std::move(flags));
}

}  // namespace hl
