#pragma once
// Deterministic choice of index pairs (i < j) for RANSAC and pair-sum methods: every pair
// in order when there are at most `limit`, otherwise `limit` pairs drawn with a fixed seed.
//
//   for (auto [i, j] : hl::samplePairs(n, 200, seed)) try(i, j);

#include <cstdint>
#include <utility>
#include <vector>

#include "util/random.h"

namespace hl {

inline std::vector<std::pair<int, int>> samplePairs(int n, long long limit, std::uint64_t seed) {
  std::vector<std::pair<int, int>> out;
  if (n < 2 || limit <= 0) return out;
  const long long all = static_cast<long long>(n) * (n - 1) / 2;
  if (all <= limit) {
    out.reserve(static_cast<size_t>(all));
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) out.emplace_back(i, j);
    return out;
  }
  SplitMixRng rng(seed);
  out.reserve(static_cast<size_t>(limit));
  for (long long k = 0; k < limit; ++k) {
    const int i = rng.below(n);
    int j = rng.below(n - 1);
    if (j >= i) ++j;
    out.emplace_back(std::min(i, j), std::max(i, j));
  }
  return out;
}

}  // namespace hl
