#pragma once
// The one interface of all homing methods. compute() is non-virtual: it times the method,
// sizes the flags, and turns any non-finite result into a Degenerate status, so that every
// method keeps the HomingVector contract (never NaN) without repeating that code.
// Methods hold only their options: compute() is const and safe to call from many threads.
//
//   std::unique_ptr<hl::HomingMethod> m = hl::makeMethod("rhsv");
//   hl::HomingVector v = m->compute(input);

#include <string>

#include "homing/homing_input.h"
#include "homing/homing_vector.h"

namespace hl {

class HomingMethod {
 public:
  virtual ~HomingMethod() = default;
  HomingVector compute(const HomingInput& input) const;
  virtual std::string name() const = 0;  // registry name, e.g. "hsv"

 protected:
  // The method proper. It may leave `seconds` and `used` unset (compute() fills them).
  virtual HomingVector run(const HomingInput& input) const = 0;
};

}  // namespace hl
