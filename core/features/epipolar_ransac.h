#pragma once
// Geometric verification of matches between two central views: RANSAC over the essential
// matrix E of the views' unit rays (robot frame, from each camera centre), so panoramas,
// stereo strips, RGB-D and omni images are all handled alike.
//
//   hl::EpipolarOptions o;  o.threshold_deg = 1.0;
//   hl::EpipolarFit fit = hl::verifyEpipolar(home_rays, current_rays, o);
//   for (size_t i = 0; i < fit.inlier.size(); ++i) if (!fit.inlier[i]) drop(i);
//
// Convention: c^T E h = 0 for a home ray h and its current ray c (E = [t]x R with R taking
// home robot-frame directions to the current robot frame).
//
// Planar motion with nearly horizontal rays is close to degenerate (every horizontal ray
// pair lies in the horizontal epipolar plane), and the constraint never sees an error along
// the epipolar plane, nor a ray matched to its antipode. So verification only ever removes
// matches when it is confident: with fewer than 8 candidates, no non-degenerate sample or a
// best model with fewer than 8 inliers, every candidate is kept and the outcome says why.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hl {

inline constexpr int kEpipolarMinMatches = 8;  // the linear 8-point solve

struct EpipolarOptions {
  double threshold_deg = 1.0;  // inlier: angle between each ray and its epipolar plane, both views
  int iterations = 500;        // RANSAC samples drawn (fixed count, no early stop: same work every run)
  unsigned seed = 1;           // std::mt19937 seed of the sampling

  std::string check() const;  // "" or the offending field
};

// What verification did; anything but Verified means every candidate was kept.
enum class EpipolarOutcome {
  NotRun,            // not requested
  Verified,          // a model with >= 8 inliers was found; its outliers are flagged
  TooFewCandidates,  // fewer than 8 matches (with rays) to fit
  Degenerate,        // every sample was rank deficient (e.g. all rays horizontal under planar motion)
  TooFewInliers,     // the best model explained fewer than 8 matches
};
std::string toString(EpipolarOutcome o);  // "not-run", "verified", "too-few-candidates", ...

struct EpipolarFit {
  EpipolarOutcome outcome = EpipolarOutcome::NotRun;
  std::vector<bool> inlier;                             // parallel to the input; all true unless Verified
  Eigen::Matrix3d essential = Eigen::Matrix3d::Zero();  // unit Frobenius norm; zero unless Verified
  int inliers = 0;                                      // count of true entries in `inlier`
};

// Linear 8-point solve of c^T E h = 0 over the pairs `which` (>= 8), projected onto the
// essential manifold (singular values 1, 1, 0). Returns false (E untouched) when the
// system is rank deficient. Rays must be unit length.
bool essentialFromRays(const std::vector<Eigen::Vector3d>& home, const std::vector<Eigen::Vector3d>& current,
                       const std::vector<int>& which, Eigen::Matrix3d* essential);

// Symmetric angular residual (rad): the larger of the angles between c and the plane with
// normal E h, and between h and the plane with normal E^T c. 0 where a normal vanishes (the
// ray is the epipole: any partner is consistent).
double epipolarResidual(const Eigen::Matrix3d& essential, const Eigen::Vector3d& home, const Eigen::Vector3d& current);

// RANSAC (MSAC scoring: sum of min(residual^2, threshold^2), ties keep the earlier sample),
// then one least-squares refit on the inliers, kept if it explains at least as many.
// Deterministic for a given input and seed. Throws std::invalid_argument if the options are
// invalid or the ray lists differ in length.
EpipolarFit verifyEpipolar(const std::vector<Eigen::Vector3d>& home, const std::vector<Eigen::Vector3d>& current,
                           const EpipolarOptions& options);

}  // namespace hl
