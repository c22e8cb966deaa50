#include "experiments/bearing_only/bearing_only_sweeps.h"

#include <cmath>
#include <stdexcept>

#include "geometry/angles.h"
#include "util/number_format.h"

namespace hl {

std::vector<std::string> bearingOnlySweepNames() { return {"landmarks", "compass", "wrong", "wrong-compass10"}; }

std::string toString(CompassReading r) { return r == CompassReading::Sd ? "sd" : "variance"; }

std::optional<CompassReading> compassReadingFromString(const std::string& s) {
  if (s == "variance") return CompassReading::Variance;
  if (s == "sd") return CompassReading::Sd;
  return std::nullopt;
}

double compassSigma(double value, CompassReading r) {
  return deg2rad(r == CompassReading::Sd ? value : std::sqrt(value));
}

std::vector<BearingOnlySetting> bearingOnlySweep(const std::string& name, const BearingOnlySimOptions& base,
                                                 CompassReading reading) {
  std::vector<BearingOnlySetting> out;
  const char* compass_variable = reading == CompassReading::Sd ? "compass_sd_deg" : "compass_variance_deg2";
  auto add = [&](const char* variable, double value, int landmarks, double compass, double wrong_percent) {
    BearingOnlySetting s;
    s.sweep = name;
    s.variable = variable;
    s.value = value;
    s.sim = base;
    s.sim.landmarks = landmarks;
    s.sim.compass_sigma = compassSigma(compass, reading);
    s.sim.wrong_fraction = wrong_percent / 100.0;
    out.push_back(s);
  };
  if (name == "landmarks") {
    for (int n : {5, 10, 25, 50, 75, 100}) add("landmarks", n, n, 0, 0);
  } else if (name == "compass") {
    for (double c : {0, 2, 4, 7, 10, 13, 16}) add(compass_variable, c, 25, c, 0);
  } else if (name == "wrong" || name == "wrong-compass10") {
    const double compass = name == "wrong" ? 0.0 : 10.0;
    for (double w : {0, 10, 15, 20, 25, 30, 40, 50}) add("wrong_percent", w, 25, compass, w);
  } else {
    std::string known;
    for (const auto& n : bearingOnlySweepNames()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown sweep '" + name + "'; known: " + known);
  }
  return out;
}

std::uint64_t bearingOnlySettingKey(const BearingOnlySetting& s) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a 64
  for (char c : s.sweep + "=" + formatShort(s.value)) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace hl
