#pragma once
// Matching two feature sets: brute force or FLANN, Lowe's ratio test, mutual check,
// colour check and geometric verification, with a status on every candidate so views can
// show why each was kept or dropped. Deterministic at any thread count.
//
//   hl::MatchOptions o;                     // ratio 0.6 as in the original HSV code
//   hl::MatchResult r = hl::matchFeatures(home_view, home_f, current_view, current_f, o);
//   for (const hl::Match& m : r.matches) if (m.kept()) use(m.home, m.current);
#include <string>
#include <vector>

#include "dataset/view.h"
#include "features/feature_set.h"

namespace hl {

struct MatchOptions {
  std::string matcher = "bf";  // "bf" (exact) or "flann" (approximate, faster on large sets)
  double ratio = 0.6;          // Lowe's ratio test; 1 disables it
  bool mutual = true;          // keep only matches that are each other's best
  double max_colour_distance = 0.0;  // > 0: drop matches whose colour moments differ more (needs colour)
  // Geometric verification: "none", or "epipolar" (RANSAC on the essential matrix of the
  // views' unit rays; works for every view kind with a ray model).
  std::string geometric = "epipolar";
  double epipolar_threshold_deg = 1.0;  // angular residual of an inlier
  int ransac_iterations = 500;
  unsigned seed = 1;  // RANSAC sampling

  std::string check() const;
  std::string key() const;
};

// Why a candidate (each home feature's best current feature) was kept or dropped.
enum class MatchStatus { Kept, RatioTest, NotMutual, ColourMismatch, GeometricOutlier };
std::string toString(MatchStatus s);  // "kept", "ratio", "not-mutual", "colour", "geometric"

struct Match {
  int home = -1;     // index into the home FeatureSet
  int current = -1;  // index into the current FeatureSet
  float distance = 0.0f;         // descriptor distance to the best candidate
  float second_distance = 0.0f;  // to the second best (ratio test); +inf if none
  MatchStatus status = MatchStatus::Kept;
  bool home_depth = false;     // the home view has a valid depth reading at the feature
  bool current_depth = false;  // likewise in the current view
  bool kept() const { return status == MatchStatus::Kept; }
  bool hasDepth() const { return home_depth && current_depth; }
};

struct MatchResult {
  std::vector<Match> matches;  // one per home feature that had a candidate, in home order
  int kept() const;
};

// Throws std::invalid_argument for invalid options or incompatible descriptor types.
MatchResult matchFeatures(const View& home_view, const FeatureSet& home, const View& current_view,
                          const FeatureSet& current, const MatchOptions& options);

}  // namespace hl
