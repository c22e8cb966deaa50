#pragma once
// The option table of the playback runner's own fields (PlaybackOptions: sections
// "playback" and "motion"); the method's options (presetFields) and the features
// (extractorOptionTable, matchOptionTable) have their own. CLI flags of `playback`, the GUI's
// Playback form and docs/options.md come from these rows.

#include "playback/environment.h"
#include "playback/playback.h"
#include "playback/route_following.h"
#include "util/option_table.h"

namespace hl {

const OptionTable<PlaybackOptions>& playbackOptionTable();

// A synthetic world's sensors, rendering and collisions (WorldEnvironmentOptions, section
// "world"): `playback --world`'s flags.
const OptionTable<WorldEnvironmentOptions>& worldEnvironmentOptionTable();

// Route following by perfect memory (RouteFollowOptions, section "route"): `route --world`'s flags.
const OptionTable<RouteFollowOptions>& routeOptionTable();

}  // namespace hl
