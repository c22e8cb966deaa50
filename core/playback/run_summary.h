#pragma once
// What a playback run did, for people: the meaning of each stop reason and the per-step
// series the GUI's playback panel plots (distance to home, direction error, matches used,
// step time). Computed from a PlaybackRun alone, so a run read back from disk
// (eval/playback_read.h) gives the same series as the run itself.
//
//   hl::StepSeries s = hl::stepSeries(run);
//   plot(s.distance_m);  plot(s.direction_error_deg);   // NaN where the vector failed
//   label(hl::stopReasonMeaning(run.stop_reason));

#include <string>
#include <vector>

#include "playback/playback.h"

namespace hl {

struct StopReason {
  const char* name;
  const char* meaning;
};
// Every stop reason runPlayback gives, in the order of playback.h's list.
const std::vector<StopReason>& stopReasons();
// The meaning of a stop reason; "" for a name not in the table.
std::string stopReasonMeaning(const std::string& name);

struct StepSeries {
  std::vector<double> distance_m;           // PlaybackStep::error: ground-truth distance to home
  std::vector<double> direction_error_deg;  // |wrap(vector - true home direction)|; NaN when failed or at home
  std::vector<double> matches;              // correspondences given to the method
  std::vector<double> used;                 // of those, the ones the vector used (0 when it failed)
  std::vector<double> step_ms;              // whole step, wall clock
};
StepSeries stepSeries(const PlaybackRun& run);

// Wall-clock seconds of the whole run: the sum of its steps' times (step 0 includes the
// home's extraction).
double runSeconds(const PlaybackRun& run);

}  // namespace hl
