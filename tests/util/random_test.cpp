#include "util/random.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <set>
#include <vector>

#include <gtest/gtest.h>

namespace hl {
namespace {

TEST(Rng, SameSeedSameSequenceDifferentSeedDifferent) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    differs = differs || x != c.next();
  }
  EXPECT_TRUE(differs);
}

// Locks the exact stream: a change here changes every simulation's bytes.
TEST(Rng, GoldenValues) {
  Rng r(1);
  EXPECT_EQ(r.next(), 0xb3f2af6d0fc710c5ULL);
  EXPECT_EQ(r.next(), 0x853b559647364ceaULL);
  Rng g(7);
  EXPECT_DOUBLE_EQ(g.gaussian(1.0), -0.2790239910251982);
  uint64_t s = 0;
  EXPECT_EQ(splitmix64(s), 0xe220a8397b1dcdafULL);  // splitmix64 reference value for state 0
  EXPECT_EQ(hashCombine(1, 2), 0xe9ecf691d4932616ULL);
}

TEST(Rng, UniformRanges) {
  Rng r(3);
  double sum = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    const double v = r.uniform(-2.0, 5.0);
    ASSERT_GE(v, -2.0);
    ASSERT_LT(v, 5.0);
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  std::set<int> seen;
  for (int i = 0; i < 1000; ++i) {
    const int k = r.uniformInt(-2, 3);
    ASSERT_GE(k, -2);
    ASSERT_LE(k, 3);
    seen.insert(k);
  }
  EXPECT_EQ(seen.size(), 6u);
}

TEST(Rng, GaussianMoments) {
  Rng r(11);
  const int n = 200000;
  const double sigma = 0.3;
  double sum = 0, sum2 = 0, sum4 = 0;
  for (int i = 0; i < n; ++i) {
    const double g = r.gaussian(sigma);
    sum += g;
    sum2 += g * g;
    sum4 += g * g * g * g;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 4 * sigma / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(var), sigma, 0.01 * sigma);
  EXPECT_NEAR(sum4 / n / (var * var), 3.0, 0.05);  // kurtosis of a normal
  EXPECT_EQ(Rng(5).gaussian(0.0), 0.0);
}

TEST(Rng, HashCombineMixes) {
  EXPECT_NE(hashCombine(1, 2), hashCombine(2, 1));
  EXPECT_NE(hashCombine(1, 2), hashCombine(1, 3));
  // Avalanche: flipping any one bit of either input flips about half of the 64 output bits
  // (binomial(64, 1/2): mean 32, sd 4; the mean of 1,536 flips has sd 0.1).
  double flipped = 0;
  int fewest = 64, n = 0;
  for (const uint64_t a : {0ULL, 1ULL, 9ULL, 0xdeadbeefULL})
    for (const uint64_t b : {0ULL, 8ULL, 12345ULL})
      for (int k = 0; k < 64; ++k)
        for (const uint64_t other : {hashCombine(a ^ (1ULL << k), b), hashCombine(a, b ^ (1ULL << k))}) {
          const int bits = std::popcount(hashCombine(a, b) ^ other);
          flipped += bits;
          fewest = std::min(fewest, bits);
          ++n;
        }
  // Measured 32.08 and at least 20 (util_test, 2026-12-17).
  EXPECT_NEAR(flipped / n, 32.0, 0.5);
  EXPECT_GE(fewest, 18);
}

TEST(DeterministicMath, MatchesLibm) {
  for (double x : {1e-300, 1e-20, 0.001, 0.3, 0.5, 0.7071, 0.99999, 1.0, 1.5, 2.0, 1e5, 1e300})
    EXPECT_NEAR(detLog(x), std::log(x), 4e-16 * std::max(1.0, std::fabs(std::log(x)))) << x;
  for (int i = -200; i <= 200; ++i) {
    const double t = i * 0.00731;
    EXPECT_NEAR(detCos2Pi(t), std::cos(2 * 3.14159265358979323846 * t), 2e-15) << t;
  }
}

}  // namespace
}  // namespace hl
