#pragma once
// The settings swept in Schroeter & Newman 2008 section 4 (docs/evaluation.md item 3), one variable at a time:
//   landmarks        N in {5, 10, 25, 50, 75, 100}, no compass error, correct matches (Fig. 3)
//   compass          compass noise {0, 2, 4, 7, 10, 13, 16} (Figs. 4-A, 5 top), 25 landmarks
//   wrong            wrong correspondences in {0, 10, 15, 20, 25, 30, 40, 50} %, 25 landmarks,
//                    no compass error (Figs. 4-B, 5 middle)
//   wrong-compass10  the same with compass noise 10 (Figs. 4-C, 5 bottom)
// The paper gives compass noise as a "variance of compass noise = {0, 2, ..., 16} degree"
// and "10 degree compass error variance". CompassReading says how those numbers are read:
//   variance  as written: a variance in square degrees, sd = sqrt(value) deg (the default);
//   sd        a standard deviation in degrees, sd = value deg (the reading of our first runs).
// The swept value stays the printed number either way; the variable's name says the reading.
//
//   for (const hl::BearingOnlySetting& s : hl::bearingOnlySweep("compass", base)) run(s.sim);

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "experiments/bearing_only/bearing_only_simulation.h"

namespace hl {

enum class CompassReading { Variance, Sd };
std::string toString(CompassReading r);  // "variance", "sd"
std::optional<CompassReading> compassReadingFromString(const std::string& s);
// The compass noise's standard deviation (rad) for the printed number `value`.
double compassSigma(double value, CompassReading r);

struct BearingOnlySetting {
  std::string sweep;          // sweep name, e.g. "compass"
  std::string variable;       // "landmarks", "compass_variance_deg2", "compass_sd_deg" or "wrong_percent"
  double value = 0.0;         // in the variable's unit
  BearingOnlySimOptions sim;  // the simulation of this setting
};

std::vector<std::string> bearingOnlySweepNames();  // landmarks, compass, wrong, wrong-compass10

// The settings of sweep `name`: `base` gives the geometry (distances, grid); the landmark
// count, compass noise and wrong share are the sweep's. Throws std::invalid_argument for an
// unknown name (the message lists the known ones).
std::vector<BearingOnlySetting> bearingOnlySweep(const std::string& name, const BearingOnlySimOptions& base,
                                                 CompassReading reading = CompassReading::Variance);

// A stable key of a setting (sweep and value), for deriving its simulations' seeds.
std::uint64_t bearingOnlySettingKey(const BearingOnlySetting& s);

}  // namespace hl
