#pragma once
// Deterministic random numbers for simulations: xoshiro256** seeded through splitmix64.
// Only integer arithmetic and basic IEEE operations (no std:: distributions, no libm) are
// used, so a seed gives the same numbers on every platform and standard library.
//
//   hl::Rng rng(hl::hashCombine(seed, trial));
//   double noise = rng.gaussian(hl::deg2rad(2.0));
//   double x = rng.uniform(-2.0, 2.0);

#include <array>
#include <cstdint>

namespace hl {

// One splitmix64 step: advances `state` and returns a well-mixed 64-bit value.
uint64_t splitmix64(uint64_t& state);

// Mixes two 64-bit values into one; used to derive independent seeds (world, surface, trial).
uint64_t hashCombine(uint64_t a, uint64_t b);

class Rng {
 public:
  explicit Rng(uint64_t seed);

  uint64_t next();                     // 64 random bits
  double uniform();                    // [0, 1), 53-bit resolution
  double uniform(double a, double b);  // [a, b)
  int uniformInt(int lo, int hi);      // [lo, hi], inclusive; lo <= hi
  double gaussian(double sigma);       // mean 0, standard deviation sigma (Box-Muller, 2 draws)

 private:
  std::array<uint64_t, 4> s_{};
};

// Portable natural logarithm and cosine (basic IEEE operations only), exposed for tests.
// detLog needs x > 0; detCos2Pi(t) = cos(2 pi t).
double detLog(double x);
double detCos2Pi(double t);

}  // namespace hl
