#pragma once
// How `hominglab-cli home` prints one pair's methods (a table or JSON) and the errors of every
// ordered pair of a dataset (--all-pairs).
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dataset/dataset.h"
#include "homing/comparison.h"
#include "homing/homing_options.h"

namespace hl::cli {

struct FeatureFlags;
struct Io;

// One row per method: status, used, direction, distance, heading change, time and, with
// `truth`, the errors against ground truth.
void printMethodTable(const std::vector<MethodResult>& rows, bool truth, std::ostream& o);
// One method's result, degrees and metres, null where the method gives nothing.
nlohmann::json methodResultJson(const MethodResult& r);
// --all-pairs: every ordered pair of snapshots with ground truth, one row per pair and
// method, then median / mean / max errors per method (or all of it as JSON).
int printAllPairs(const Dataset& ds, const std::vector<std::string>& names, const HomingOptions& options,
                  const FeatureFlags& features, bool json, Io io);

}  // namespace hl::cli
