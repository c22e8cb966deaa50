#include "nav/sonar_histogram.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hl {

namespace {

constexpr double kEps = 1e-9;

int modBins(int b) {
  const int n = SonarHistogram::kBins;
  return ((b % n) + n) % n;
}

}  // namespace

std::string toString(SonarClearance c) { return c == SonarClearance::Body ? "body" : "angular"; }

std::optional<SonarClearance> sonarClearanceFromString(const std::string& s) {
  if (s == "angular") return SonarClearance::Angular;
  if (s == "body") return SonarClearance::Body;
  return std::nullopt;
}

std::string SonarHistogramOptions::check() const {
  std::ostringstream e;
  if (!(d0 > 0) || !std::isfinite(d0)) e << "d0 must be positive; ";
  if (!(valley_floor >= 0) || !std::isfinite(valley_floor)) e << "valley_floor must be >= 0; ";
  if (!(min_valley_width >= 0) || !(min_valley_width <= kTwoPi)) e << "min_valley_width must be in [0, 360] deg; ";
  if (!(side_clearance >= 0) || !(side_clearance < kPi)) e << "side_clearance must be in [0, 180) deg; ";
  if (!(robot_radius >= 0) || !std::isfinite(robot_radius)) e << "robot_radius must be >= 0; ";
  if (!(margin >= 0) || !std::isfinite(margin)) e << "margin must be >= 0; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

double SonarValley::start() const { return SonarHistogram::binAngle(first_bin); }
double SonarValley::end() const { return SonarHistogram::binAngle(modBins(first_bin + width_bins - 1)); }
double SonarValley::centre() const { return wrap(start() + deg2rad((width_bins - 1) / 2.0)); }

double SonarHistogram::binAngle(int bin) { return deg2rad(static_cast<double>(modBins(bin) - 179)); }

int SonarHistogram::binOf(double angle) {
  const long deg = std::lround(rad2deg(wrap(angle)));  // -180 .. 180
  return modBins(static_cast<int>(deg) + 179);
}

SonarHistogram::SonarHistogram(const SonarConfig& config, const SonarRanges& ranges,
                               const SonarHistogramOptions& options)
    : options_(options), h_(kBins, 0.0) {
  for (size_t k = 0; k < ranges.size(); ++k) {
    const double s = ranges[k];
    if (!std::isfinite(s) || s <= 0 || s >= options_.d0) continue;  // no echo, or beyond D0
    const double value = options_.d0 - s;
    double half = config.half_beam;
    if (options_.clearance == SonarClearance::Body)  // VFH+: where the disc would touch it
      half += std::asin(std::min(1.0, (options_.robot_radius + options_.margin) / s));
    for (int b = 0; b < kBins; ++b)
      if (std::abs(wrap(binAngle(b) - config.angles[k])) <= half + kEps)
        h_[static_cast<size_t>(b)] = std::max(h_[static_cast<size_t>(b)], value);
  }
}

int SonarHistogram::runLengthThrough(int bin) const {
  if (!isFree(bin)) return 0;
  int n = 1;
  for (int b = bin + 1; n < kBins && isFree(modBins(b)); ++b) ++n;
  for (int b = bin - 1; n < kBins && isFree(modBins(b)); --b) ++n;
  return n;
}

std::vector<SonarValley> SonarHistogram::valleys() const {
  std::vector<SonarValley> out;
  const int min_bins = static_cast<int>(std::ceil(rad2deg(options_.min_valley_width) - kEps));
  int occupied = -1;
  for (int b = 0; b < kBins; ++b)
    if (!isFree(b)) {
      occupied = b;
      break;
    }
  if (occupied < 0) return {SonarValley{0, kBins}};
  // Walk once around the circle starting just after an occupied bin.
  int run_start = -1, run = 0;
  for (int i = 1; i <= kBins; ++i) {
    const int b = modBins(occupied + i);
    if (isFree(b)) {
      if (run == 0) run_start = b;
      ++run;
    } else if (run > 0) {
      if (run >= min_bins) out.push_back({run_start, run});
      run = 0;
    }
  }
  std::sort(out.begin(), out.end(),
            [](const SonarValley& a, const SonarValley& b) { return a.first_bin < b.first_bin; });
  return out;
}

bool SonarHistogram::admissible(double heading) const {
  if (!std::isfinite(heading)) return false;
  const int centre = binOf(heading);
  if (options_.clearance == SonarClearance::Body) return isFree(centre);
  const double min_deg = rad2deg(options_.min_valley_width);
  if (runLengthThrough(centre) + kEps < min_deg) return false;
  const int reach = static_cast<int>(std::ceil(rad2deg(options_.side_clearance))) + 1;
  for (int o = -reach; o <= reach; ++o) {
    const int b = modBins(centre + o);
    if (std::abs(wrap(binAngle(b) - heading)) <= options_.side_clearance + kEps && !isFree(b)) return false;
  }
  return true;
}

std::optional<double> SonarHistogram::chooseHeading(double goal) const {
  if (!std::isfinite(goal)) return std::nullopt;
  if (admissible(goal)) return wrap(goal);
  std::optional<double> best;
  double best_dist = kTwoPi;
  for (int b = 0; b < kBins; ++b) {
    if (!admissible(binAngle(b))) continue;
    const double off = wrap(binAngle(b) - goal);  // > 0: counter-clockwise of the goal
    const double dist = std::abs(off);
    if (dist < best_dist - kEps || (std::abs(dist - best_dist) <= kEps && off > 0)) {
      best = binAngle(b);
      best_dist = dist;
    }
  }
  return best;
}

}  // namespace hl
