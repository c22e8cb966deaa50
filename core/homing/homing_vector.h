#pragma once
// The one result type of every homing method (docs/algorithms.md "Conventions").
//
//   hl::HomingVector v = method->compute(input);
//   if (v.ok()) drive(v.direction, v.distance.value_or(step_length));
//   else log(toString(v.status) + ": " + v.reason);
//   for (size_t i = 0; i < v.flags.size(); ++i) if (v.flags[i].has(hl::MatchFlag::Outlier)) ...
//
// direction is the translation direction towards home in the current robot frame (rad,
// wrapped). distance is metres when the method knows the scale, std::nullopt ("unknown
// scale") otherwise; relative_distance is the remaining distance as a fraction of the
// method's first estimate (Goedemé et al.'s EKF, which only knows the scale up to that).
// heading_change estimates wrap(theta_home - theta_current). Nothing here is ever NaN:
// a failed method says so in status and reason, with direction 0.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hl {

enum class HomingStatus { Ok, TooFewMatches, Degenerate };
std::string toString(HomingStatus s);  // "ok", "too-few-matches", "degenerate"

// What a method did with one correspondence (bits; several may be set).
enum class MatchFlag : std::uint8_t {
  Used = 1,          // contributed to the result
  Outlier = 2,       // rejected by outlier rejection (RANSAC)
  FilteredNear = 4,  // removed by RHSV's near-feature filter (eq. 8)
  NoDepth = 8,       // lacks the depth cue the method needs (3D point, or elevation)
};

struct MatchFlags {
  std::uint8_t bits = 0;
  bool has(MatchFlag f) const { return (bits & static_cast<std::uint8_t>(f)) != 0; }
  void set(MatchFlag f) { bits = static_cast<std::uint8_t>(bits | static_cast<std::uint8_t>(f)); }
  void clear(MatchFlag f) { bits = static_cast<std::uint8_t>(bits & ~static_cast<std::uint8_t>(f)); }
  bool operator==(const MatchFlags&) const = default;
};
std::string toString(MatchFlags f);  // e.g. "used", "outlier|no-depth", "" for none

struct HomingVector {
  double direction = 0.0;                   // rad, towards home, current robot frame
  std::optional<double> distance;           // m; nullopt = unknown scale
  std::optional<double> relative_distance;  // fraction of the first estimate (scale-free methods)
  std::optional<double> heading_change;     // rad; nullopt = unknown
  bool has_direction = true;                // false: a visual compass (ridf), direction means nothing
  int used = 0;                             // correspondences that contributed
  HomingStatus status = HomingStatus::Ok;
  std::string reason;             // why, when status != Ok (may also note caveats when Ok)
  std::vector<MatchFlags> flags;  // parallel to HomingInput::matches
  double seconds = 0.0;           // compute time measured by the method itself

  bool ok() const { return status == HomingStatus::Ok; }
};

// A failed result with every flag cleared (flags sized to `n` matches).
HomingVector failure(HomingStatus status, std::string reason, size_t n);

// Count of matches flagged Used.
int countUsed(const std::vector<MatchFlags>& flags);

}  // namespace hl
