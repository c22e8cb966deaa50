#include "homing/compass_bearings.h"

#include <cmath>

namespace hl {

std::optional<CompassBearings> compassBearings(const HomingInput& in, std::string* why) {
  const bool finite_compass =
      in.home_compass && in.current_compass && std::isfinite(*in.home_compass) && std::isfinite(*in.current_compass);
  if (!finite_compass) {
    if (why) *why = "needs the home and current compass headings";
    return std::nullopt;
  }
  CompassBearings b;
  b.home_compass = *in.home_compass;
  b.current_compass = *in.current_compass;
  for (size_t i = 0; i < in.matches.size(); ++i) {
    const auto t = bearingOf(in.matches[i].home), r = bearingOf(in.matches[i].current);
    if (!t || !r) continue;
    b.target.push_back(wrap(*t + b.home_compass));
    b.current.push_back(wrap(*r + b.current_compass));
    b.index.push_back(i);
  }
  return b;
}

std::optional<HomingVector> checkBearingCount(const std::optional<CompassBearings>& b, const std::string& why,
                                              int min_matches, size_t n_matches) {
  if (!b) return failure(HomingStatus::Degenerate, why, n_matches);
  if (static_cast<int>(b->target.size()) < min_matches)
    return failure(HomingStatus::TooFewMatches,
                   std::to_string(b->target.size()) + " matches with bearings, need " + std::to_string(min_matches),
                   n_matches);
  return std::nullopt;
}

HomingVector compassResult(double compass_direction, const CompassBearings& b, size_t n_matches) {
  HomingVector v;
  v.direction = toRobotFrame(compass_direction, b);
  v.heading_change = wrap(b.home_compass - b.current_compass);
  v.flags.resize(n_matches);
  for (size_t i : b.index) v.flags[i].set(MatchFlag::Used);
  return v;
}

}  // namespace hl
