#include "homing/goedeme_ekf.h"

namespace hl {

HomingVector GoedemeEkfMethod::run(const HomingInput& in) const {
  GoedemeTracker tracker(o_);
  HomingVector v = tracker.start(in);
  if (!tracker.started()) return v;
  for (const TrackedFrame& f : in.track) tracker.step(f);
  return tracker.current();
}

}  // namespace hl
