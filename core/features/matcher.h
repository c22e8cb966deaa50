#pragma once
// Matching two feature sets: brute force or FLANN, Lowe's ratio test, mutual check,
// colour check and geometric verification, with a status on every candidate so views can
// show why each was kept or dropped. Deterministic at any thread count.
//
//   hl::MatchOptions o;                     // ratio 0.6 as in the original HSV code
//   hl::MatchResult r = hl::matchFeatures(home_view, home_f, current_view, current_f, o);
//   for (const hl::Match& m : r.matches) if (m.kept()) use(m.home, m.current);
//
// Stages, each seeing only what passed the earlier ones (a candidate's status is the first
// stage it fails): nearest two current features of each home feature (k = 2), ratio test,
// mutual check (the current feature's nearest home feature is this one), colour check, then
// epipolar RANSAC (epipolar_ransac.h) over the survivors' rays (ViewSpec::ray of each
// keypoint). Verification only flags outliers of a model that at least 8 matches support;
// with fewer candidates, a degenerate configuration or a weak model it keeps the earlier
// stages' result, and MatchResult::geometric says which. A survivor without a ray in either
// view cannot be judged and stays kept.
//
// Speed: brute force on float descriptors of whole numbers in [0, 255] (SIFT's) takes both
// directions from one pass of an int16 SIMD kernel (nearest_whole.h) whose distances are
// BFMatcher's bit for bit; other descriptors go through cv::BFMatcher, forward then backward.
//
// Determinism: ties in descriptor distance go to the lower index (for FLANN, among the
// neighbours its search returns). Brute force is exact and independent of
// cv::setNumThreads. FLANN (KD-trees for float descriptors, LSH for binary) builds its
// index from OpenCV's thread-local cv::theRNG(), so unseeded, two calls in one process give
// different neighbours; the matcher seeds it from `seed` while building each index and
// restores it afterwards, so FLANN results are repeatable run to run and at any thread
// count too, though approximate: they can differ from brute force.
#include <optional>
#include <string>
#include <vector>

#include "dataset/view.h"
#include "features/epipolar_ransac.h"
#include "features/feature_set.h"
#include "features/nearest_whole.h"

namespace hl {

struct MatchOptions {
  std::string matcher = "bf";        // "bf" (exact) or "flann" (approximate; slower than bf on SIFT, see options.md)
  double ratio = 0.6;                // Lowe's ratio test; 1 disables it
  bool mutual = true;                // keep only matches that are each other's best
  double max_colour_distance = 0.0;  // > 0: drop matches whose colour moments differ more (needs colour)
  // Geometric verification: "none", or "epipolar" (RANSAC on the essential matrix of the
  // views' unit rays; works for every view kind with a ray model).
  std::string geometric = "epipolar";
  double epipolar_threshold_deg = 1.0;  // angular residual of an inlier (ray to epipolar plane, both views)
  int ransac_iterations = 500;          // 8-point samples drawn (always all of them)
  unsigned seed = 1;                    // RANSAC sampling and FLANN index construction

  std::string check() const;  // "" or the offending field
  std::string key() const;    // canonical text of every field (caches, reports)
};

// Why a candidate (each home feature's best current feature) was kept or dropped.
enum class MatchStatus { Kept, RatioTest, NotMutual, ColourMismatch, GeometricOutlier };
std::string toString(MatchStatus s);  // "kept", "ratio", "not-mutual", "colour", "geometric"

struct Match {
  int home = -1;                 // index into the home FeatureSet
  int current = -1;              // index into the current FeatureSet
  float distance = 0.0f;         // descriptor distance to the best candidate
  float second_distance = 0.0f;  // to the second best (ratio test); +inf if none
  MatchStatus status = MatchStatus::Kept;
  bool home_depth = false;     // the home view has a valid depth reading at the feature
  bool current_depth = false;  // likewise in the current view
  bool kept() const { return status == MatchStatus::Kept; }
  bool hasDepth() const { return home_depth && current_depth; }
};

struct MatchResult {
  std::vector<Match> matches;                           // one per home feature that had a candidate, in home order
  bool colour_checked = false;                          // max_colour_distance > 0 and both sets had colour rows
  EpipolarOutcome geometric = EpipolarOutcome::NotRun;  // Verified, or why nothing was flagged
  int kept() const;
  int count(MatchStatus s) const;
};

// Throws std::invalid_argument for invalid options, a malformed set (descriptor rows or
// colour rows not one per keypoint, descriptors neither CV_32F nor CV_8U) or sets whose
// descriptor types or widths differ. An empty set gives an empty result.
MatchResult matchFeatures(const View& home_view, const FeatureSet& home, const View& current_view,
                          const FeatureSet& current, const MatchOptions& options);

// A set's descriptors packed for the exact brute-force kernel (nullopt when it does not apply:
// FLANN, binary or non-whole descriptors). For a set matched against many, pack it once and
// pass it; matchFeatures packs what it is not given.
using PackedDescriptors = std::optional<detail::WholeDescriptors>;
PackedDescriptors packForMatching(const FeatureSet& f, const MatchOptions& options);
MatchResult matchFeatures(const View& home_view, const FeatureSet& home, const PackedDescriptors* home_packed,
                          const View& current_view, const FeatureSet& current, const PackedDescriptors* current_packed,
                          const MatchOptions& options);

}  // namespace hl
