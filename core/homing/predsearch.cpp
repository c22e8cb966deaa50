#include "homing/predsearch.h"

#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "homing/compass_bearings.h"

namespace hl {

namespace {
// atan(u) = u (1 - u^2 / 3 + u^4 / 5 - ...): the first omitted term of degree 2T + 1 is below
// double's rounding (u^2T / (2T + 1) < 2^-56) for |u| <= 0.045 at T = 6 (r = delta / D up
// to 0.045, the paper's 10-40 cm at D = 10 m) and |u| <= 0.2 at T = 12.
constexpr double kAtanSeries[12] = {1.0,      -1.0 / 3,  1.0 / 5,  -1.0 / 7,  1.0 / 9,  -1.0 / 11,
                                    1.0 / 13, -1.0 / 15, 1.0 / 17, -1.0 / 19, 1.0 / 21, -1.0 / 23};

// err[i] = e0[i] + atan(u_i), u_i = -r sin(phi - c_i) / (1 - r cos(phi - c_i)), to T terms.
template <int T>
void predictedErrors(double cp, double sp, double r, const std::vector<double>& cc, const std::vector<double>& sc,
                     const std::vector<double>& e0, std::vector<double>& err) {
  for (size_t i = 0; i < err.size(); ++i) {
    const double sa = sp * cc[i] - cp * sc[i], ca = cp * cc[i] + sp * sc[i];  // of phi - c
    const double u = -r * sa / (1.0 - r * ca), u2 = u * u;
    double poly = kAtanSeries[T - 1];
    for (int t = T - 2; t >= 0; --t) poly = poly * u2 + kAtanSeries[t];
    err[i] = e0[i] + u * poly;
  }
}

// cos and sin of the candidate directions k 2 pi / steps, kept per thread between calls.
const std::vector<std::pair<double, double>>& directions(int steps) {
  thread_local int cached = 0;
  thread_local std::vector<std::pair<double, double>> table;
  if (cached != steps) {
    const double step = kTwoPi / steps;
    table.resize(static_cast<size_t>(steps));
    for (int k = 0; k < steps; ++k) table[static_cast<size_t>(k)] = {std::cos(k * step), std::sin(k * step)};
    cached = steps;
  }
  return table;
}
}  // namespace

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
  // A landmark at distance D along bearing c, seen after a move delta along phi, appears at
  // c + atan(u) with u = -r sin(phi - c) / (1 - r cos(phi - c)), r = delta / D < 1 (exactly
  // atan2(D sin c - delta sin phi, D cos c - delta cos phi)). For small r, |u| <= r / sqrt(1 - r^2)
  // and atan's odd series (kAtanSeries) is exact to the last bit: no atan2 per landmark
  // and direction (it was 82 % of the time), and a loop the compiler vectorises.
  const double r = o_.delta / o_.distance;
  const double u_max = r / std::sqrt(1.0 - r * r);
  std::vector<double> cc(n), sc(n), e0(n), err(n);
  for (size_t i = 0; i < n; ++i) {
    cc[i] = std::cos(b->current[i]);
    sc[i] = std::sin(b->current[i]);
    e0[i] = b->current[i] - b->target[i];
  }
  const int steps = std::max(1, static_cast<int>(std::lround(kTwoPi / o_.search_step)));
  const double step = kTwoPi / steps;
  const auto& dirs = directions(steps);
  double best_cost = 0, worst_cost = 0, best_phi = 0;
  for (int k = 0; k < steps; ++k) {
    const double phi = k * step;
    const auto [cp, sp] = dirs[static_cast<size_t>(k)];
    if (u_max <= 0.045) {
      predictedErrors<6>(cp, sp, r, cc, sc, e0, err);
    } else if (u_max <= 0.2) {
      predictedErrors<12>(cp, sp, r, cc, sc, e0, err);
    } else {  // r close to 1: the series converges too slowly
      const double dx = o_.delta * cp, dy = o_.delta * sp;
      for (size_t i = 0; i < n; ++i)
        err[i] = std::atan2(o_.distance * sc[i] - dy, o_.distance * cc[i] - dx) - b->target[i];
    }
    double cost = 0;
    for (size_t i = 0; i < n; ++i) {
      const double w = wrap(err[i]);
      cost += o_.cost == PredSearchCost::Squared ? w * w : std::abs(w);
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
