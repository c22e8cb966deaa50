#include "util/random.h"

#include <cmath>
#include <limits>

#include "geometry/angles.h"

namespace hl {

uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

uint64_t hashCombine(uint64_t a, uint64_t b) {
  // Not symmetric on purpose: hashCombine(a, b) != hashCombine(b, a).
  uint64_t s = a ^ (b * 0xff51afd7ed558ccdULL + 0x9e3779b97f4a7c15ULL);
  const uint64_t h = splitmix64(s);
  s ^= h + (b << 7) + (b >> 3);
  return splitmix64(s);
}

Rng::Rng(uint64_t seed) {
  uint64_t sm = seed;
  for (auto& w : s_) w = splitmix64(sm);  // splitmix never yields an all-zero xoshiro state in practice
}

namespace {
constexpr uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

uint64_t Rng::next() {
  const uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

template <class Engine>
double RandomDraws<Engine>::gaussian(double sigma) {
  const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * detLog(u1));  // sqrt is correctly rounded by IEEE 754
  return sigma * r * detCos2Pi(u2);
}

template class RandomDraws<Rng>;
template class RandomDraws<SplitMixRng>;

double detLog(double x) {
  if (!(x > 0.0)) return x == 0.0 ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(x)) return x;
  int e = 0;
  double m = std::frexp(x, &e);  // exact: x = m * 2^e, m in [0.5, 1)
  if (m < 0.70710678118654752440) {
    m *= 2.0;
    --e;
  }
  // log(m) = 2 atanh(s), s = (m - 1) / (m + 1), |s| <= 0.1716: the series converges fast.
  const double s = (m - 1.0) / (m + 1.0);
  const double s2 = s * s;
  double sum = 0.0;
  for (int k = 23; k >= 1; k -= 2) sum = sum * s2 + 1.0 / k;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln 2 split so e * hi is exact
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  const double de = static_cast<double>(e);
  return de * kLn2Hi + (2.0 * s * sum + de * kLn2Lo);
}

namespace {

// Taylor coefficients, computed at compile time: sin x = x * sum s_k x^2k, cos x = sum c_k x^2k.
constexpr int kTerms = 10;  // enough for full double precision on [0, pi/4]
constexpr std::array<double, kTerms> taylor(int first) {
  std::array<double, kTerms> c{};
  double term = 1.0;
  for (int k = 0; k < kTerms; ++k) {
    c[static_cast<size_t>(k)] = term;
    term /= -static_cast<double>((2 * k + first + 1) * (2 * k + first + 2));
  }
  return c;
}
constexpr auto kSin = taylor(1), kCos = taylor(0);

double series(const std::array<double, kTerms>& c, double x2) {
  double sum = 0.0;
  for (int k = kTerms - 1; k >= 0; --k) sum = sum * x2 + c[static_cast<size_t>(k)];
  return sum;
}
double sinSeries(double x) { return x * series(kSin, x * x); }
double cosSeries(double x) { return series(kCos, x * x); }

}  // namespace

double detCos2Pi(double t) {
  double w = t - std::floor(t + 0.5);  // [-0.5, 0.5), exact
  w = std::fabs(w);                    // cos is even
  double sign = 1.0;
  if (w > 0.25) {  // cos(2 pi w) = -cos(2 pi (0.5 - w))
    w = 0.5 - w;
    sign = -1.0;
  }
  // w in [0, 0.25]: x = 2 pi w in [0, pi/2]; use sin(pi/2 - x) above pi/4.
  if (w > 0.125) return sign * sinSeries(kTwoPi * (0.25 - w));
  return sign * cosSeries(kTwoPi * w);
}

}  // namespace hl
