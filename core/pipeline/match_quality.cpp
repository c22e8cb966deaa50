#include "pipeline/match_quality.h"

#include <algorithm>
#include <cmath>

namespace hl {

MatchGrades gradeMatches(const PairMatches& pair, const Pose& home_pose, const Pose& current_pose, double threshold) {
  MatchGrades g;
  const ViewSpec& spec = pair.current_view.spec;
  for (const Correspondence& c : pair.correspondences) {
    const auto home_point = pointOf(c.home);
    const auto observed = spec.ray(c.current.pixel);
    if (!home_point || !observed) {
      ++g.ungraded;
      g.error.emplace_back();
      continue;
    }
    // The home point seen from the current camera centre, in the current robot frame.
    const Eigen::Vector3d q = current_pose.worldToRobot(home_pose.robotToWorld(*home_point)) - spec.mount.position;
    const double cosine = std::clamp(q.normalized().dot(observed->normalized()), -1.0, 1.0);
    const double e = std::acos(cosine);
    g.error.emplace_back(e);
    (e <= threshold ? g.correct : g.wrong)++;
  }
  return g;
}

}  // namespace hl
