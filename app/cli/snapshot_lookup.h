#pragma once
// A snapshot by id, for commands that take --home/--current: the error names the option,
// the dataset, and a few ids that do exist.
#include <string>

#include "dataset/dataset.h"

namespace hl::cli {

// Throws std::invalid_argument when there is no snapshot `id`.
const Snapshot& findSnapshot(const Dataset& ds, const std::string& id, const std::string& option);

}  // namespace hl::cli
