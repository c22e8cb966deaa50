#include "homing/argyros.h"

#include <cmath>
#include <sstream>

#include <Eigen/Core>

#include "geometry/angles.h"
#include "homing/pair_sampler.h"

namespace hl {

std::string ArgyrosOptions::check() const {
  std::ostringstream e;
  if (max_pairs < 1) e << "max_pairs must be >= 1; ";
  if (min_matches < 2) e << "min_matches must be >= 2; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

HomingVector ArgyrosMethod::run(const HomingInput& in) const {
  std::vector<double> present, goal;
  std::vector<size_t> index;
  for (size_t i = 0; i < in.matches.size(); ++i) {
    const auto p = bearingOf(in.matches[i].current), g = bearingOf(in.matches[i].home);
    if (!p || !g) continue;
    present.push_back(*p);
    goal.push_back(*g);
    index.push_back(i);
  }
  const int n = static_cast<int>(present.size());
  if (n < o_.min_matches)
    return failure(HomingStatus::TooFewMatches,
                   std::to_string(n) + " matches with bearings, need " + std::to_string(o_.min_matches),
                   in.matches.size());
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  std::vector<bool> used(static_cast<size_t>(n), false);
  for (auto [i, j] : samplePairs(n, o_.max_pairs, o_.seed)) {
    const auto ui = static_cast<size_t>(i), uj = static_cast<size_t>(j);
    const double pij = std::abs(wrap(present[uj] - present[ui]));  // [0, pi]
    const double gij = std::abs(wrap(goal[uj] - goal[ui]));
    const Eigen::Vector2d bis(std::cos(present[ui]) + std::cos(present[uj]),
                              std::sin(present[ui]) + std::sin(present[uj]));
    if (bis.norm() < 1e-9) continue;  // opposite bearings: no bisector
    sum += (gij - pij) * bis.normalized();
    used[ui] = used[uj] = true;
  }
  if (!(sum.norm() > 1e-12))
    return failure(HomingStatus::Degenerate, "pair contributions cancel (at home, or no usable pair)",
                   in.matches.size());
  HomingVector v;
  v.direction = std::atan2(sum.y(), sum.x());
  v.flags.resize(in.matches.size());
  for (size_t k = 0; k < index.size(); ++k)
    if (used[k]) v.flags[index[k]].set(MatchFlag::Used);
  return v;
}

}  // namespace hl
