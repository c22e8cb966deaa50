#include "homing/alv.h"

#include <cmath>

#include "homing/compass_bearings.h"

namespace hl {

std::string AlvOptions::check() const { return min_matches < 1 ? "min_matches must be >= 1" : ""; }

HomingVector AlvMethod::run(const HomingInput& in) const {
  std::string why;
  const auto b = compassBearings(in, &why);
  if (auto fail = checkBearingCount(b, why, o_.min_matches, in.matches.size())) return *fail;
  double x = 0, y = 0;
  for (size_t k = 0; k < b->target.size(); ++k) {
    x += std::cos(b->current[k]) - std::cos(b->target[k]);
    y += std::sin(b->current[k]) - std::sin(b->target[k]);
  }
  const double n = static_cast<double>(b->target.size());
  if (!(std::hypot(x, y) / n > 1e-12))
    return failure(HomingStatus::Degenerate, "average landmark vectors are equal (at home?)", in.matches.size());
  return compassResult(std::atan2(y, x), *b, in.matches.size());
}

}  // namespace hl
