#include "holistic/perfect_memory.h"

#include <cmath>
#include <stdexcept>

#include "jobs/parallel.h"

namespace hl {

namespace {

bool sameForm(const HolisticImage& a, const HolisticImage& b) {
  return a.pixels.size() == b.pixels.size() && std::abs(a.bearing0 - b.bearing0) < 1e-9;
}

}  // namespace

PerfectMemory::PerfectMemory(std::vector<HolisticImage> snapshots, IdfMetric metric)
    : snapshots_(std::move(snapshots)), metric_(metric) {
  if (snapshots_.empty()) throw std::invalid_argument("perfect memory needs at least one snapshot");
  for (const HolisticImage& s : snapshots_)
    if (!sameForm(s, snapshots_.front()))
      throw std::invalid_argument("perfect memory: the snapshots differ in size or column order");
}

MemoryMatch PerfectMemory::best(const HolisticImage& current, int threads) const {
  if (!sameForm(current, snapshots_.front()))
    throw std::invalid_argument(
        "perfect memory: the current panorama differs from the snapshots in size or column order");
  std::vector<RidfMinimum> minima(snapshots_.size());
  parallelFor(size(), threads, [&](int k) {
    const HolisticImage& s = snapshots_[static_cast<size_t>(k)];
    minima[static_cast<size_t>(k)] = ridfMinimum(rotationalIdf(s, current, metric_), s.step());
  });
  MemoryMatch m;
  m.differences.reserve(minima.size());
  for (size_t k = 0; k < minima.size(); ++k) {
    m.differences.push_back(minima[k].value);
    if (m.snapshot < 0 || minima[k].value < m.ridf.value) {
      m.snapshot = static_cast<int>(k);
      m.ridf = minima[k];
    }
  }
  return m;
}

}  // namespace hl
