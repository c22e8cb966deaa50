#pragma once
// The bon-fields entry of the experiment registry (experiments.h): its options, and a run
// that turns them into BonFieldsOptions, runs the sweeps and returns bon-fields.csv,
// bon-fields.json and the SVG figures.
//
//   const hl::Experiment e = hl::bonFieldsExperiment();
//   hl::ExperimentArgs a = hl::defaultArgs(e);  a.values["trials"] = "4";
//   hl::ExperimentOutput out = e.run(a, {});

#include "eval/bon_fields.h"
#include "eval/experiments.h"

namespace hl {

Experiment bonFieldsExperiment();

// The options of a run (throws std::invalid_argument naming the option).
BonFieldsOptions bonFieldsOptions(const ExperimentArgs& a);

}  // namespace hl
