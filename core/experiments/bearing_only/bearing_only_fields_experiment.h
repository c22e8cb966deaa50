#pragma once
// The bon-fields entry of the experiment registry (experiments.h): its options, and its units
// (one per setting of the chosen sweeps, bearing_only_fields_units.h), so that a run resumes after a
// kill and splits into shards; the report returns bon-fields.csv, bon-fields.json and the
// SVG figures, the same bytes however the units were run.
//
//   const hl::Experiment e = hl::bearingOnlyFieldsExperiment();
//   hl::ExperimentArgs a = hl::defaultArgs(e);  a.values["trials"] = "4";
//   hl::ExperimentOutput out = hl::runExperiment(e, a, /*journal=*/nullptr, {});

#include "experiments/bearing_only/bearing_only_fields.h"
#include "experiments/experiments.h"

namespace hl {

Experiment bearingOnlyFieldsExperiment();

// The option table (section "bon-fields") and the options of a run (throws
// std::invalid_argument naming the option).
const OptionTable<BearingOnlyFieldsOptions>& bearingOnlyFieldsOptionTable();
BearingOnlyFieldsOptions bearingOnlyFieldsOptions(const ExperimentArgs& a);

}  // namespace hl
