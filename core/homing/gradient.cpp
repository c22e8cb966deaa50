#include "homing/gradient.h"

#include <cmath>
#include <sstream>

#include "homing/compass_bearings.h"

namespace hl {

std::string toString(GradientWeighting w) {
  switch (w) {
    case GradientWeighting::AngleWeighting: return "aw";
    case GradientWeighting::NoWeighting: return "nw";
    case GradientWeighting::KernelWeighting: return "kw";
  }
  return "aw";
}

std::optional<GradientWeighting> gradientWeightingFromString(const std::string& s) {
  for (auto w : {GradientWeighting::AngleWeighting, GradientWeighting::NoWeighting, GradientWeighting::KernelWeighting})
    if (toString(w) == s) return w;
  return std::nullopt;
}

std::string GradientOptions::check() const {
  std::ostringstream e;
  if (!(kernel_k > 0 && kernel_k <= kPi)) e << "kernel_k must be in (0, 180] deg; ";
  if (min_matches < 1) e << "min_matches must be >= 1; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

double gradientWeight(double d, const GradientOptions& o) {
  // Differences within rounding of zero count as zero, or NW would turn noise into a vector.
  constexpr double kZero = 1e-9;
  const double sign = d > kZero ? 1.0 : (d < -kZero ? -1.0 : 0.0);
  switch (o.weighting) {
    case GradientWeighting::AngleWeighting: return d;
    case GradientWeighting::NoWeighting: return sign;
    case GradientWeighting::KernelWeighting: return sign * d * d / (o.kernel_k * o.kernel_k + d * d);
  }
  return d;
}

HomingVector GradientMethod::run(const HomingInput& in) const {
  std::string why;
  const auto b = compassBearings(in, &why);
  if (auto fail = checkBearingCount(b, why, o_.min_matches, in.matches.size())) return *fail;
  double gx = 0, gy = 0;  // grad F up to the positive factor 2 / D
  for (size_t k = 0; k < b->target.size(); ++k) {
    const double w = gradientWeight(wrap(b->target[k] - b->current[k]), o_);
    gx += w * -std::sin(b->current[k]);
    gy += w * std::cos(b->current[k]);
  }
  if (!(std::hypot(gx, gy) > 1e-12))
    return failure(HomingStatus::Degenerate, "gradient is zero (at home?)", in.matches.size());
  return compassResult(std::atan2(-gy, -gx), *b, in.matches.size());
}

}  // namespace hl
