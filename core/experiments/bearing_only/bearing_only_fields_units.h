#pragma once
// The bon-fields experiment's units as text: one unit is one setting of the chosen sweeps
// (bearingOnlyFieldsSettings), and its text is that setting's rows as CSV lines without a header, every
// number written exactly (shortest round-trip form), so that the report of journalled or
// sharded units is byte for byte the report of a run in one piece.
//
//   hl::BearingOnlyFieldsResult one = hl::runBearingOnlyFieldsSetting(o, u, ctx);
//   std::string text = hl::bearingOnlyUnitText(one);                      // journalled / in a shard file
//   hl::BearingOnlyFieldsResult all = hl::parseBearingOnlyUnits(o, texts);        // texts of every unit, in order

#include <string>
#include <vector>

#include "experiments/bearing_only/bearing_only_fields.h"

namespace hl {

// Columns: method, sweep, variable, value, trials, then n, mean, sd, median, p90, min, max of
// ideal_deg, pair_deg and target_m (prefixed ideal_, pair_, target_; all empty when absent),
// return_ratio, failed_share, seconds, vectors, setting_seconds (the setting's compute time,
// the same on each of its rows).
std::vector<std::string> bearingOnlyUnitCsvColumns();

// `setting`'s rows (those of runBearingOnlyFieldsSetting), one '\n'-terminated line each.
std::string bearingOnlyUnitText(const BearingOnlyFieldsResult& setting);

// Every unit's text in unit order back into the run's result (options `o`, the rows of all
// settings, seconds summed over the units). Throws std::invalid_argument naming the unit when
// the texts are not one per setting of bearingOnlyFieldsSettings(o), a text does not hold exactly
// o.methods' rows of its setting, or a field does not parse.
BearingOnlyFieldsResult parseBearingOnlyUnits(const BearingOnlyFieldsOptions& o, const std::vector<std::string>& texts);

}  // namespace hl
