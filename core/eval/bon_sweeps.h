#pragma once
// The settings swept in seed 002 section 4 (EVALUATION.md item 3), one variable at a time:
//   landmarks        N in {5, 10, 25, 50, 75, 100}, no compass error, correct matches (Fig. 3)
//   compass          compass noise sd in {0, 2, 4, 7, 10, 13, 16} deg, 25 landmarks (Figs. 4-A, 5 top)
//   wrong            wrong correspondences in {0, 10, 15, 20, 25, 30, 40, 50} %, 25 landmarks,
//                    no compass error (Figs. 4-B, 5 middle)
//   wrong-compass10  the same with 10 deg compass noise (Figs. 4-C, 5 bottom)
// The paper says "variance of compass noise ... degree"; a variance in degrees is read as the
// standard deviation, as EVALUATION.md does.
//
//   for (const hl::BonSetting& s : hl::bonSweep("compass", base)) run(s.sim);

#include <cstdint>
#include <string>
#include <vector>

#include "eval/bon_simulation.h"

namespace hl {

struct BonSetting {
  std::string sweep;     // sweep name, e.g. "compass"
  std::string variable;  // "landmarks", "compass_sd_deg" or "wrong_percent"
  double value = 0.0;    // in the variable's unit
  BonSimOptions sim;     // the simulation of this setting
};

std::vector<std::string> bonSweepNames();  // landmarks, compass, wrong, wrong-compass10

// The settings of sweep `name`: `base` gives the geometry (distances, grid); the landmark
// count, compass noise and wrong share are the sweep's. Throws std::invalid_argument for an
// unknown name (the message lists the known ones).
std::vector<BonSetting> bonSweep(const std::string& name, const BonSimOptions& base);

// A stable key of a setting (sweep and value), for deriving its simulations' seeds.
std::uint64_t bonSettingKey(const BonSetting& s);

}  // namespace hl
