#pragma once
// Homing methods by name.
//
//   for (const std::string& n : hl::methodNames()) { auto m = hl::makeMethod(n); ... }
//   auto rhsv = hl::makeMethod("rhsv", options);   // throws std::invalid_argument if the
//                                                  // name is unknown or its options are invalid

#include <memory>
#include <string>
#include <vector>

#include "homing/homing_method.h"
#include "homing/homing_options.h"

namespace hl {

// "hsv", "rhsv", "argyros", "goedeme-ransac", "goedeme-ekf", "alv", "predsearch",
// "grad-aw", "grad-nw", "grad-kw", "rigid".
std::vector<std::string> methodNames();

std::unique_ptr<HomingMethod> makeMethod(const std::string& name, const HomingOptions& options = {});

// check() of the options `name` uses ("" if valid; the unknown-name message otherwise).
std::string checkMethodOptions(const std::string& name, const HomingOptions& options);

}  // namespace hl
