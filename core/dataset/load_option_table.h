#pragma once
// The option table of LoadOptions (section "load"): every command that opens a dataset takes
// its rows as flags (--format, --spacing, ...), and docs/options.md lists them. Fields that
// may be unset (the dataset's side files then decide) are text, "" meaning unset.
//
//   hl::LoadOptions o;
//   hl::setOptionText(hl::loadOptionTable(), o, "load.spacing_m", "0.3");

#include "dataset/import_options.h"
#include "util/option_table.h"

namespace hl {

const OptionTable<LoadOptions>& loadOptionTable();

}  // namespace hl
