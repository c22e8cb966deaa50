#pragma once
// Checks across snapshots that no single row can make: loadDataset runs them on every format.
//
//   hl::checkConsistency(ds);   // throws DatasetError, or appends to ds.warnings
//
// Errors: two snapshots of one set in one grid cell (a grid holds one image per cell; the
// field would silently keep one). Warnings, since real recordings do this: a snapshot more
// than half a spacing from its cell's position (nominal cells, measured poses), sonar
// readings above 1.1 times the sensor's stated maximum range (often millimetres read as metres).

#include "dataset/dataset.h"

namespace hl {

void checkConsistency(Dataset& ds);

}  // namespace hl
