#include "homing/rhsv.h"

#include <cmath>
#include <sstream>

#include "homing/hsv_core.h"

namespace hl {

std::string toString(TiltModel t) { return t == TiltModel::PaperEq6 ? "paper-eq6" : "level"; }

std::optional<TiltModel> tiltModelFromString(const std::string& s) {
  if (s == "level") return TiltModel::Level;
  if (s == "paper-eq6") return TiltModel::PaperEq6;
  return std::nullopt;
}

std::string RhsvOptions::check() const {
  std::ostringstream e;
  if (const std::string h = hsv.check(); !h.empty()) e << h << "; ";
  if (!(near_start >= 0) || !std::isfinite(near_start)) e << "near_start must be >= 0; ";
  if (!(g_c > 0 && g_c <= 1)) e << "g_c must be in (0, 1]; ";
  if (const std::string s = sonar.check(); !s.empty()) e << "sonar: " << s << "; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

Eigen::Matrix3d paperRP(double alpha, double beta) {
  const double ca = std::cos(alpha), sa = std::sin(alpha), cb = std::cos(beta), sb = std::sin(beta);
  Eigen::Matrix3d m;          // eq. 6 as printed
  m << cb, -sb, 0,            //
      ca * sb, ca * cb, -sa,  //
      sa * sb, sa * cb, ca;
  return m;
}

double nearFilterDistance(const HomingInput& in, const RhsvOptions& o) {
  if (in.step <= 0 || !in.previous_distance || !std::isfinite(*in.previous_distance)) return o.near_start;
  return o.g_c * std::abs(*in.previous_distance);
}

std::optional<double> rhsvTravelHeading(const HomingVector& v, const HomingInput& in, const RhsvOptions& o) {
  if (!v.ok() || !v.heading_change) return std::nullopt;
  const double back = std::cos(v.direction - *v.heading_change) < 0 ? kPi : 0.0;
  const double goal = wrap(o.hsv.g_a * *v.heading_change + back);
  if (!in.sonar) return goal;
  return SonarHistogram(in.sonar_config, *in.sonar, o.sonar).chooseHeading(goal);
}

HomingVector RhsvMethod::run(const HomingInput& in) const {
  const Tilt th = in.home_tilt.value_or(Tilt{}), tc = in.current_tilt.value_or(Tilt{});
  Eigen::Matrix3d to_home = Eigen::Matrix3d::Identity(), to_cur = Eigen::Matrix3d::Identity();
  if (o_.tilt_model == TiltModel::Level) {
    to_home = tiltToLevel(th);
    to_cur = tiltToLevel(tc);
  } else {
    to_cur = paperRP(tc.roll, tc.pitch) * paperRP(th.roll, th.pitch).inverse();  // eq. 7
  }
  const double dc = o_.near_filter ? nearFilterDistance(in, o_) : 0.0;
  std::vector<MatchFlags> flags(in.matches.size());
  std::vector<HsvPair> pairs;
  for (size_t i = 0; i < in.matches.size(); ++i) {
    const auto h = pointOf(in.matches[i].home), c = pointOf(in.matches[i].current);
    if (!h || !c) {
      flags[i].set(MatchFlag::NoDepth);
      continue;
    }
    if (c->norm() < dc) {  // eq. 8
      flags[i].set(MatchFlag::FilteredNear);
      continue;
    }
    const Eigen::Vector3d hp = to_home * *h, cp = to_cur * *c;
    if (hp.head<2>().norm() == 0 || cp.head<2>().norm() == 0) {
      flags[i].set(MatchFlag::NoDepth);
      continue;
    }
    pairs.push_back({i, hp, cp});
  }
  return hsvEstimate(pairs, o_.hsv, std::move(flags));
}

}  // namespace hl
