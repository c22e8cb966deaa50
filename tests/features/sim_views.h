#pragma once
// Rendered views of the synthetic worlds for feature tests (cached per process: rendering
// a strip takes a few hundred milliseconds).
//
//   const hl::View& v = hl::testing::simView("lab", hl::simStripSpec(160, 120), hl::Pose{.x = 0.5});
#include <string>

#include "dataset/view.h"
#include "geometry/pose.h"

namespace hl::testing {

// Renders (supersample 2) or returns the cached rendering of `world` seen through `spec` from `pose`.
const View& simView(const std::string& world, const ViewSpec& spec, const Pose& pose);

}  // namespace hl::testing
