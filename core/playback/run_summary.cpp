#include "playback/run_summary.h"

#include <limits>

#include "geometry/angles.h"
#include "geometry/pose.h"
#include "homing/comparison.h"

namespace hl {

const std::vector<StopReason>& stopReasons() {
  static const std::vector<StopReason> table = {
      {"stop-rule", "the method's own rule said stop"},
      {"step-halved", "bearing-only: the halved step fell below min_step (home was passed often)"},
      {"at-home-view", "grid database: the nearest snapshot is the home snapshot itself"},
      {"max-steps", "max_steps views without a stop"},
      {"collision", "a move touched the scene"},
      {"blocked", "RHSV: no admissible sonar heading"},
      {"left-area", "a move left the environment's area"},
      {"lost-matches", "max_failures failed vectors in a row, the last for too few matches"},
      {"method-failed",
       "max_failures failed vectors in a row, the last for another reason (degenerate geometry, "
       "matches the method cannot use)"},
  };
  return table;
}

std::string stopReasonMeaning(const std::string& name) {
  for (const StopReason& r : stopReasons())
    if (name == r.name) return r.meaning;
  return {};
}

StepSeries stepSeries(const PlaybackRun& run) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  StepSeries s;
  for (const PlaybackStep& step : run.steps) {
    s.distance_m.push_back(step.error);
    const auto errors = errorsAgainst(step.vector, homingTruth(step.pose, run.home));
    s.direction_error_deg.push_back(errors && errors->direction ? rad2deg(*errors->direction) : nan);
    s.matches.push_back(step.matches);
    s.used.push_back(step.vector.ok() ? step.vector.used : 0);
    s.step_ms.push_back(step.seconds * 1000.0);
  }
  return s;
}

double runSeconds(const PlaybackRun& run) {
  double total = 0.0;
  for (const PlaybackStep& step : run.steps) total += step.seconds;
  return total;
}

}  // namespace hl
