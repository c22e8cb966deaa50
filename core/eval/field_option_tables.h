#pragma once
// The option tables of a vector-field run: "field" (GridFieldOptions' own fields: methods,
// threads, shard; its homing and feature options are those tables') and "return_ratio"
// (ReturnRatioOptions; an empty text leaves the value to the grid's spacing and size).
// `hominglab-cli field` and `merge` take their flags from them; docs/options.md lists them.
//
//   hl::GridFieldOptions o;
//   hl::setOptionText(hl::fieldOptionTable(), o, "field.methods", "alv,grad-nw");
//   hl::setOptionText(hl::fieldOptionTable(), o, "field.shard", "2/4");   // shard 1 of 4 (0-based)

#include "eval/field_report.h"
#include "eval/grid_field.h"
#include "util/option_table.h"

namespace hl {

const OptionTable<GridFieldOptions>& fieldOptionTable();
const OptionTable<ReturnRatioOptions>& returnRatioOptionTable();

}  // namespace hl
