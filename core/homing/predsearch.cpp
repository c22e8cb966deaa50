#include "homing/predsearch.h"

#include <cmath>
#include <sstream>

#include "homing/compass_bearings.h"

namespace hl {

std::string toString(PredSearchCost c) { return c == PredSearchCost::Absolute ? "absolute" : "squared"; }

std::optional<PredSearchCost> predSearchCostFromString(const std::string& s) {
  if (s == "squared") return PredSearchCost::Squared;
  if (s == "absolute") return PredSearchCost::Absolute;
  return std::nullopt;
}

std::string PredSearchOptions::check() const {
  std::ostringstream e;
  if (!(search_step > 0 && search_step <= kPi)) e << "search_step must be in (0, 180] deg; ";
  if (!(delta > 0) || !std::isfinite(delta)) e << "delta must be positive; ";
  if (!(distance > 0) || !std::isfinite(distance)) e << "distance must be positive; ";
  if (delta >= distance) e << "delta must be smaller than distance; ";
  if (min_matches < 1) e << "min_matches must be >= 1; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

HomingVector PredSearchMethod::run(const HomingInput& in) const {
  std::string why;
  const auto b = compassBearings(in, &why);
  if (auto fail = checkBearingCount(b, why, o_.min_matches, in.matches.size())) return *fail;
  const size_t n = b->target.size();
  std::vector<double> lx(n), ly(n);  // landmarks at the assumed distance D
  for (size_t i = 0; i < n; ++i) {
    lx[i] = o_.distance * std::cos(b->current[i]);
    ly[i] = o_.distance * std::sin(b->current[i]);
  }
  const int steps = std::max(1, static_cast<int>(std::lround(kTwoPi / o_.search_step)));
  const double step = kTwoPi / steps;
  double best_cost = 0, worst_cost = 0, best_phi = 0;
  for (int k = 0; k < steps; ++k) {
    const double phi = k * step;
    const double dx = o_.delta * std::cos(phi), dy = o_.delta * std::sin(phi);
    double cost = 0;
    for (size_t i = 0; i < n; ++i) {
      const double e = wrap(std::atan2(ly[i] - dy, lx[i] - dx) - b->target[i]);
      cost += o_.cost == PredSearchCost::Squared ? e * e : std::abs(e);
    }
    if (k == 0 || cost < best_cost) {
      best_cost = cost;
      best_phi = phi;
    }
    if (k == 0 || cost > worst_cost) worst_cost = cost;
  }
  if (!(worst_cost - best_cost > 1e-12 * (1.0 + worst_cost)))
    return failure(HomingStatus::Degenerate, "prediction cost is flat in every direction", in.matches.size());
  double stay = 0;  // the cost of not moving at all
  for (size_t i = 0; i < n; ++i) {
    const double e = wrap(b->current[i] - b->target[i]);
    stay += o_.cost == PredSearchCost::Squared ? e * e : std::abs(e);
  }
  if (best_cost >= stay)
    return failure(HomingStatus::Degenerate, "no direction predicts better than staying (within delta of home)",
                   in.matches.size());
  return compassResult(best_phi, *b, in.matches.size());
}

}  // namespace hl
