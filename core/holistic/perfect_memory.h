#pragma once
// Perfect memory (route following by scene familiarity, the baseline of Baddeley et al.
// 2012 and of BoB robotics): every snapshot of a route is kept; the current panorama is
// compared with each of them by the rotational IDF (Zeil et al. 2003), and the snapshot
// whose RIDF minimum is smallest gives the heading to take, the heading that snapshot was
// taken at (docs/algorithms.md 7.6).
//
//   hl::PerfectMemory memory(route_images, hl::IdfMetric::Rms);      // prepared panoramas
//   hl::MemoryMatch m = memory.best(current, threads);
//   robot.turn(m.heading_change);   // now facing as snapshot m.snapshot was taken

#include <vector>

#include "holistic/image_difference.h"
#include "holistic/panorama.h"

namespace hl {

struct MemoryMatch {
  int snapshot = -1;  // index into the memory; ties: the first
  RidfMinimum ridf;   // of that snapshot: heading_change = wrap(theta_snapshot - theta_current)
  // Every snapshot's RIDF minimum value, in memory order (the familiarity profile along the route).
  std::vector<double> differences;
};

class PerfectMemory {
 public:
  // All snapshots of one size and bearing order; throws std::invalid_argument otherwise or
  // when `snapshots` is empty.
  PerfectMemory(std::vector<HolisticImage> snapshots, IdfMetric metric);

  // The best-matching snapshot for `current` (same size as the snapshots, else
  // std::invalid_argument). Parallel over snapshots; the same result at any thread count.
  MemoryMatch best(const HolisticImage& current, int threads = 0) const;

  int size() const { return static_cast<int>(snapshots_.size()); }
  const HolisticImage& snapshot(int k) const { return snapshots_.at(static_cast<size_t>(k)); }

 private:
  std::vector<HolisticImage> snapshots_;
  IdfMetric metric_;
};

}  // namespace hl
