#include "homing/rigid.h"

#include <cmath>
#include <sstream>

namespace hl {

std::string RigidOptions::check() const {
  std::ostringstream e;
  if (const std::string r = ransac.check(); !r.empty()) e << "ransac: " << r << "; ";
  if (const std::string r = noise.check(); !r.empty()) e << "noise: " << r << "; ";
  if (!(gate > 0) || !std::isfinite(gate)) e << "gate must be positive; ";
  if (min_matches < 2) e << "min_matches must be >= 2; ";
  if (min_inliers < 2) e << "min_inliers must be >= 2; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

HomingVector RigidMethod::run(const HomingInput& in) const {
  const Eigen::Matrix3d lh = o_.level ? tiltToLevel(in.home_tilt.value_or(Tilt{})) : Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d lc = o_.level ? tiltToLevel(in.current_tilt.value_or(Tilt{})) : Eigen::Matrix3d::Identity();
  std::vector<MatchFlags> flags(in.matches.size());
  std::vector<Eigen::Vector2d> h, c;
  std::vector<size_t> index;
  for (size_t i = 0; i < in.matches.size(); ++i) {
    const auto ph = pointOf(in.matches[i].home), pc = pointOf(in.matches[i].current);
    if (!ph || !pc) {
      flags[i].set(MatchFlag::NoDepth);
      continue;
    }
    h.push_back((lh * *ph).head<2>());
    c.push_back((lc * *pc).head<2>());
    index.push_back(i);
  }
  if (static_cast<int>(h.size()) < o_.min_matches) {
    HomingVector v = failure(HomingStatus::TooFewMatches,
                             std::to_string(h.size()) + " matches with depth, need " + std::to_string(o_.min_matches),
                             in.matches.size());
    v.flags = std::move(flags);
    return v;
  }
  const auto fit = ransacPlanarMotionWeighted(h, c, o_.noise, o_.gate, o_.ransac);
  if (!fit || fit->inliers < o_.min_inliers) {
    HomingVector v = failure(HomingStatus::Degenerate, "no rigid motion with enough inliers", in.matches.size());
    v.flags = std::move(flags);
    return v;
  }
  for (size_t k = 0; k < index.size(); ++k) flags[index[k]].set(fit->inlier[k] ? MatchFlag::Used : MatchFlag::Outlier);
  HomingVector v;
  v.distance = fit->motion.t.norm();
  v.direction = *v.distance > 0 ? std::atan2(fit->motion.t.y(), fit->motion.t.x()) : 0.0;
  v.heading_change = fit->motion.theta;
  v.flags = std::move(flags);
  return v;
}

}  // namespace hl
