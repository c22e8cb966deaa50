#pragma once
// The HSV computation shared by HSV and RHSV: eqs. 3 and 4 over point pairs that are
// already expressed in the frames to compare (raw for HSV; levelled or eq. 7 for RHSV).
//
//   std::vector<hl::HsvPair> pairs = ...;             // one per usable match
//   hl::HomingVector v = hl::hsvEstimate(pairs, options, std::move(flags));

#include <vector>

#include <Eigen/Core>

#include "homing/homing_vector.h"
#include "homing/hsv.h"

namespace hl {

struct HsvPair {
  size_t match = 0;  // index into HomingInput::matches
  Eigen::Vector3d home, current;
};

// Per-match terms, current minus home: rotation wrap(beta(c) - beta(h)) and
// distance s_x(h) (|c| - |h|).
double hsvRotationTerm(const Eigen::Vector3d& h, const Eigen::Vector3d& c);
double hsvDistanceTerm(const Eigen::Vector3d& h, const Eigen::Vector3d& c);

// Applies outlier rejection and the aggregate, sets Used/Outlier in `flags` (sized to all
// matches, possibly carrying NoDepth/FilteredNear already) and builds the vector.
HomingVector hsvEstimate(const std::vector<HsvPair>& pairs, const HsvOptions& o, std::vector<MatchFlags> flags);

}  // namespace hl
