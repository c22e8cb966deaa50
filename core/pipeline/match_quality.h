#pragma once
// Is a match correct? With ground-truth depth in the home view and both true poses, the
// home feature's 3D point is carried into the current view and compared with the ray of
// the matched current feature. This is how the synthetic worlds grade extractors.
//
//   hl::MatchGrades g = hl::gradeMatches(pair, home_pose, current_pose);
//   double share = g.correct / double(g.correct + g.wrong);
#include <optional>
#include <vector>

#include "geometry/pose.h"
#include "pipeline/pair_matching.h"

namespace hl {

struct MatchGrades {
  int correct = 0, wrong = 0;
  int ungraded = 0;                          // no home depth at the feature: cannot tell
  std::vector<std::optional<double>> error;  // rad, per kept match (correspondence order)
  double correctShare() const { return correct + wrong > 0 ? double(correct) / (correct + wrong) : 0.0; }
};

// A match is correct when the predicted and observed current rays differ by at most
// `threshold` (rad; default 1 degree, about 3 px in the simulated views). Occlusion is not
// modelled: a match to a point hidden in the current view is still graded by its angle.
MatchGrades gradeMatches(const PairMatches& pair, const Pose& home_pose, const Pose& current_pose,
                         double threshold = 0.017453292519943295);

}  // namespace hl
