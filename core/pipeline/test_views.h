#pragma once
// DID's views a short step away on a grid database (docs/algorithms.md 7.7): the current
// cell's four neighbours (i +- 1, j +- 1) that have a snapshot with ground truth, each with
// its offset in the current robot frame and its heading relative to the current one.
//
//   std::vector<hl::TestView> t = hl::gridTestViews(ds, current, "pano");
//   input.test_views = t;   // then DidMethod

#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "homing/homing_input.h"

namespace hl {

// Empty when the dataset has no grid, `current` no cell or no ground truth, or `view` is not a
// panorama. `view` names a view ("" = the first); an unknown one throws std::invalid_argument.
// Throws DatasetError for an unreadable neighbour image.
std::vector<TestView> gridTestViews(const Dataset& ds, const Snapshot& current, const std::string& view);

}  // namespace hl
