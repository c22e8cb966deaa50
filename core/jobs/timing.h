#pragma once
// Wall time of a piece of work, for the timings results report (never for results).
//
//   const auto t0 = std::chrono::steady_clock::now();  work();  double s = hl::secondsSince(t0);
#include <chrono>

namespace hl {

inline double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace hl
