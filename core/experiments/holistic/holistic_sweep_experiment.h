#pragma once
// The holistic-sweep experiment's registry entry and option table (holistic_sweep.h).
#include "experiments/experiments.h"
#include "experiments/holistic/holistic_sweep.h"

namespace hl {

const OptionTable<HolisticSweepOptions>& holisticSweepOptionTable();
Experiment holisticSweepExperiment();

}  // namespace hl
