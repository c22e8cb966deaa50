#pragma once
// The files of the bon-fields experiment: the CSV table (one row per method and setting), the
// JSON summary (options, program version, seed, compute time, results, rankings, speed), the figures (seed
// 002 Figs. 2-5 as SVG) and a terminal summary. All text is deterministic for a given result.
//
//   hl::BearingOnlyFieldsResult r = hl::runBearingOnlyFields(o, ctx);
//   std::string csv = hl::bearingOnlyFieldsCsv(r);
//   std::vector<hl::ExperimentFile> svgs = hl::bearingOnlyFieldsFigures(r, hl::bearingOnlyExample(o));

#include <string>
#include <vector>

#include "eval/experiment_output.h"
#include "experiments/bearing_only/bearing_only_fields.h"

namespace hl {

// Columns: method, sweep, variable, value, trials, ideal_{mean,sd,median,p90}_deg, pairs,
// pair_{mean,sd,median,p90}_deg, target_{mean,sd,median,p90}_m, return_ratio, failed_share,
// vectors, seconds, us_per_vector. Missing values are empty fields.
std::string bearingOnlyFieldsCsv(const BearingOnlyFieldsResult& r);
std::vector<std::string> bearingOnlyFieldsCsvColumns();

std::string bearingOnlyFieldsJson(const BearingOnlyFieldsResult& r);

// bon-fields-<sweep>.svg per sweep (pairwise and ideal comparison against the swept variable,
// Figs. 3-4), bon-fields-target.svg (implied-target distance, Fig. 5) and
// bon-fields-example.svg (a layout and its field, Fig. 2).
std::vector<ExperimentFile> bearingOnlyFieldsFigures(const BearingOnlyFieldsResult& r,
                                                     const BearingOnlyExample& example);

// Per sweep a table of the mean difference to the ideal field (deg) by value and method,
// then each sweep's ranking at its last value and the mean time per vector.
std::string bearingOnlyFieldsSummary(const BearingOnlyFieldsResult& r);

}  // namespace hl
