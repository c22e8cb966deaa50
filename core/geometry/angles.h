#pragma once
// Angle helpers. Radians inside the code, degrees only in files and on screen.
//
//   double a = hl::wrap(3.5);            // -> 3.5 - 2*pi, in (-pi, pi]
//   double d = hl::angleDiff(b, a);      // wrap(b - a)
//   double r = hl::deg2rad(15.0);

#include <cmath>
#include <numbers>

namespace hl {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

constexpr double deg2rad(double deg) { return deg * (kPi / 180.0); }
constexpr double rad2deg(double rad) { return rad * (180.0 / kPi); }

// Maps any finite angle to (-pi, pi]. Non-finite input is returned unchanged so that
// callers' validation (not this helper) decides what to do with it.
inline double wrap(double a) {
  // What remainder() gives, without its cost, for the common cases: one turn or less away
  // (a -/+ 2 pi is exact there by Sterbenz's lemma, and -pi maps to pi as below).
  if (a > -kPi && a <= kPi) return a;
  if (a > kPi && a <= kTwoPi) return a - kTwoPi;
  if (a > -kTwoPi && a <= -kPi) return a + kTwoPi;
  if (!std::isfinite(a)) return a;
  double r = std::remainder(a, kTwoPi);  // in [-pi, pi]
  if (r <= -kPi) r += kTwoPi;
  return r;
}

// Smallest signed rotation taking `from` to `to`, in (-pi, pi].
inline double angleDiff(double to, double from) { return wrap(to - from); }

// Maps to [0, 2*pi): used for column lookups in panoramas.
inline double wrapPositive(double a) {
  double r = std::fmod(a, kTwoPi);
  if (r < 0) r += kTwoPi;
  return r;
}

}  // namespace hl
