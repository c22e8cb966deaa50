#pragma once
// Kept matches as the homing methods' input: each feature's pixel plus the bearing,
// elevation, 3D point and scale its view provides (docs/algorithms.md "Correspondence input").
//
//   auto c = hl::toCorrespondences(home_view, home_f, current_view, current_f, result);
//   hl::HomingInput in;  in.matches = c;          // c[k].index is the index into result.matches
#include <optional>
#include <vector>

#include "dataset/view.h"
#include "features/feature_set.h"
#include "features/matcher.h"
#include "homing/correspondence.h"

namespace hl {

// What a view knows about one of its pixels: bearing and elevation from the spec (nullopt
// where it has none, e.g. a panorama without elevation model), the robot-frame point where
// the view has a valid depth reading, and the given scale.
FeatureObservation observe(const View& view, cv::Point2d pixel, std::optional<double> scale = std::nullopt);

// One Correspondence per kept match, in match order; index = position in result.matches,
// scale = keypoint size (px; none where the size is not positive). Throws
// std::invalid_argument if a match indexes outside its set.
std::vector<Correspondence> toCorrespondences(const View& home_view, const FeatureSet& home, const View& current_view,
                                              const FeatureSet& current, const MatchResult& result);

}  // namespace hl
