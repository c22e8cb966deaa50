#pragma once
// Deterministic random numbers: the one generator family of HomingLab. Only integer
// arithmetic and basic IEEE operations (no std:: distributions, no libm) are used, so a
// seed gives the same numbers on every platform and standard library. Each user owns its
// generator; there is no global state.
//
//   hl::Rng rng(hl::hashCombine(seed, trial));     // simulations, experiments
//   double noise = rng.gaussian(hl::deg2rad(2.0));
//   hl::SplitMixRng s(hl::SplitMixRng::mix(seed, pair));   // sampling inside a method
//   int i = s.below(n);                              // [0, n)
//
// Two engines share the draws below: xoshiro256** (Rng: long period, for worlds, noise and
// trials) and splitmix64 (SplitMixRng: one word of state, cheap to derive per RANSAC run or
// pair). The sequences each engine gives for a seed are part of every recorded result.

#include <array>
#include <cstdint>

namespace hl {

// One splitmix64 step: advances `state` and returns a well-mixed 64-bit value.
uint64_t splitmix64(uint64_t& state);

// Mixes two 64-bit values into one; used to derive independent seeds (world, surface, trial).
uint64_t hashCombine(uint64_t a, uint64_t b);

// Portable natural logarithm and cosine (basic IEEE operations only), exposed for tests.
// detLog needs x > 0; detCos2Pi(t) = cos(2 pi t).
double detLog(double x);
double detCos2Pi(double t);

// The draws, over an engine's next() (64 random bits).
template <class Engine>
class RandomDraws {
 public:
  // [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine().next() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  // [lo, hi], inclusive, lo <= hi: multiply-shift of the high 32 bits (bias < span / 2^32).
  int uniformInt(int lo, int hi) {
    const uint64_t span = static_cast<uint64_t>(static_cast<int64_t>(hi) - lo) + 1;
    const uint64_t r = ((engine().next() >> 32) * span) >> 32;
    return static_cast<int>(lo + static_cast<int64_t>(r));
  }
  // [0, n) for n >= 1 by modulo (bias below 2^-40 for the sizes used here).
  int below(int n) { return n <= 1 ? 0 : static_cast<int>(engine().next() % static_cast<uint64_t>(n)); }
  // Mean 0, standard deviation sigma: Box-Muller, two draws per value (no cached second).
  double gaussian(double sigma);

 private:
  Engine& engine() { return static_cast<Engine&>(*this); }
};

// xoshiro256** seeded through splitmix64.
class Rng : public RandomDraws<Rng> {
 public:
  explicit Rng(uint64_t seed);
  uint64_t next();

 private:
  std::array<uint64_t, 4> s_{};
};

// splitmix64 itself.
class SplitMixRng : public RandomDraws<SplitMixRng> {
 public:
  explicit SplitMixRng(uint64_t seed) : state_(seed) {}
  uint64_t next() { return splitmix64(state_); }
  // Independent stream for sub-task `k` (e.g. one per trial), reproducible at any thread count.
  static uint64_t mix(uint64_t seed, uint64_t k) {
    SplitMixRng r(seed ^ (0xd1b54a32d192ed03ULL * (k + 1)));
    return r.next();
  }

 private:
  uint64_t state_;
};

extern template class RandomDraws<Rng>;
extern template class RandomDraws<SplitMixRng>;

}  // namespace hl
