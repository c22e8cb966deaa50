#pragma once
// Several methods on one homing input, each with its errors against ground truth when the
// truth is known: the table behind `hominglab-cli home`, the GUI's results table and the
// per-pair rows of the evaluation.
//
//   auto rows = hl::runMethods(input, hl::methodNames(), options, hl::homingTruth(cur, home));
//   for (const auto& r : rows) print(r.method, r.vector.direction, r.errors->direction.value_or(0));
#include <optional>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "homing/homing_input.h"
#include "homing/homing_options.h"
#include "homing/homing_vector.h"

namespace hl {

struct MethodErrors {
  std::optional<double> direction;        // rad, |wrap(estimated - true)|; none when already home
  std::optional<double> heading_change;   // rad, |wrap(estimated - true)|, if the method estimates it
  std::optional<double> distance;         // m, |estimated - true|, if the method knows the scale
};

// Errors of one result; std::nullopt when the method failed (status != Ok).
std::optional<MethodErrors> errorsAgainst(const HomingVector& v, const HomingTruth& truth);

struct MethodResult {
  std::string method;
  HomingVector vector;
  std::optional<MethodErrors> errors;  // when truth was given and the method succeeded
};

// One result per name, in the given order. Throws std::invalid_argument for an unknown name
// or invalid options (before running anything).
std::vector<MethodResult> runMethods(const HomingInput& input, const std::vector<std::string>& names,
                                     const HomingOptions& options, const std::optional<HomingTruth>& truth);

}  // namespace hl
