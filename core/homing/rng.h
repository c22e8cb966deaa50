#pragma once
// A tiny deterministic random generator for the homing module (RANSAC sampling, pair
// sampling, synthetic data): splitmix64 with explicit uniform and Gaussian transforms, so
// a seed gives the same numbers with any standard library (std:: distributions do not).
// Each user owns its generator; there is no global state.
//
//   hl::SplitMixRng rng(42);
//   int i = rng.below(n);              // [0, n)
//   double e = rng.gaussian(0.01);     // mean 0, sigma 0.01

#include <cmath>
#include <cstdint>

#include "geometry/angles.h"

namespace hl {

class SplitMixRng {
 public:
  explicit SplitMixRng(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  // [0, n) for n >= 1 (modulo bias below 2^-40 for the sizes used here).
  int below(int n) { return n <= 1 ? 0 : static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  // Box-Muller; one value per call (no cached second value, so streams stay simple).
  double gaussian(double sigma) {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
  }
  // Independent stream for sub-task `k` (e.g. one per trial), reproducible at any thread count.
  static std::uint64_t mix(std::uint64_t seed, std::uint64_t k) {
    SplitMixRng r(seed ^ (0xd1b54a32d192ed03ULL * (k + 1)));
    return r.next();
  }

 private:
  std::uint64_t state_;
};

}  // namespace hl
