#include "homing/comparison.h"

#include <cmath>
#include <memory>

#include "geometry/angles.h"
#include "homing/registry.h"

namespace hl {

std::optional<MethodErrors> errorsAgainst(const HomingVector& v, const HomingTruth& truth) {
  if (!v.ok()) return std::nullopt;
  MethodErrors e;
  if (truth.distance > 0 && v.has_direction) e.direction = std::abs(wrap(v.direction - truth.direction));
  if (v.heading_change) e.heading_change = std::abs(wrap(*v.heading_change - truth.heading_change));
  if (v.distance) e.distance = std::abs(*v.distance - truth.distance);
  return e;
}

std::vector<MethodResult> runMethods(const HomingInput& input, const std::vector<std::string>& names,
                                     const HomingOptions& options, const std::optional<HomingTruth>& truth) {
  std::vector<std::unique_ptr<HomingMethod>> methods;
  for (const auto& n : names) methods.push_back(makeMethod(n, options));
  std::vector<MethodResult> rows;
  for (size_t i = 0; i < names.size(); ++i) {
    MethodResult r{names[i], methods[i]->compute(input), std::nullopt};
    if (truth) r.errors = errorsAgainst(r.vector, *truth);
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace hl
