#include "homing/homing_method.h"

#include <chrono>
#include <cmath>

#include "geometry/angles.h"

namespace hl {

namespace {

bool finite(const std::optional<double>& v) { return !v || std::isfinite(*v); }

}  // namespace

HomingVector HomingMethod::compute(const HomingInput& input) const {
  const auto t0 = std::chrono::steady_clock::now();
  HomingVector v = run(input);
  v.flags.resize(input.matches.size());
  if (v.ok() && (!std::isfinite(v.direction) || !finite(v.distance) || !finite(v.heading_change) ||
                 !finite(v.relative_distance))) {
    v = failure(HomingStatus::Degenerate, name() + ": non-finite result", input.matches.size());
  }
  if (!v.ok()) {  // a failure carries no numbers, and nothing was used
    for (auto& f : v.flags) f.clear(MatchFlag::Used);
    v.direction = 0.0;
    v.distance.reset();
    v.relative_distance.reset();
    v.heading_change.reset();
  } else {
    v.direction = wrap(v.direction);
    if (v.heading_change) v.heading_change = wrap(*v.heading_change);
  }
  v.used = countUsed(v.flags);
  v.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return v;
}

}  // namespace hl
