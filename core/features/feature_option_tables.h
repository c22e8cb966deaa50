#pragma once
// The option tables of ExtractorOptions (section "extractor") and MatchOptions (section
// "match"): CLI flags (--features, --ratio, ... and --set extractor.sift_sigma=1.2), the GUI's
// Extractor and Matcher forms, JSON and docs/options.md come from these rows. Each
// extractor's own parameters apply only while it is selected (the form hides the others and
// ExtractorOptions::key() leaves them out, so cached features stay valid).
//
//   hl::setOptionText(hl::extractorOptionTable(), o, "extractor.orb_levels", "6");

#include "features/extractor.h"
#include "features/matcher.h"
#include "util/option_table.h"

namespace hl {

const OptionTable<ExtractorOptions>& extractorOptionTable();
const OptionTable<MatchOptions>& matchOptionTable();

}  // namespace hl
