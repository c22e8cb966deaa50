#pragma once
// Synthetic correspondences from a known geometry, for tests and experiments: landmarks in
// the world, a home and a current pose (optionally tilted), and the matches a stereo strip
// or a panorama would see, with exact ground truth. Deterministic for a given seed.
//
//   auto lm = hl::randomLandmarks(25, {0, 0}, 5.0, 20.0, 0.0, 3.0, /*seed=*/7);   // Schroeter & Newman 2008 layout
//   hl::SyntheticOptions o;  o.view.kind = hl::SyntheticView::Panorama;  o.compass_sigma = hl::deg2rad(10);
//   hl::SyntheticPair p = hl::makeSyntheticPair(lm, home_pose, current_pose, o);
//   hl::HomingVector v = method->compute(p.input);
//   double err = std::abs(hl::wrap(v.direction - p.truth.direction));
//
// Geometry follows core/geometry: robot frame x forward, y left, z up, the robot frame
// origin on the ground (pose.z), the camera `camera_height` above it on the z axis, tilt as
// Pose::rotation(). Bearings, elevations and pixels are those of the camera centre (so a
// pixel maps back to its bearing through the view's ViewSpec); 3D points are robot-frame.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "dataset/view_spec.h"
#include "geometry/pose.h"
#include "homing/homing_input.h"
#include "util/random.h"

namespace hl {

// n landmarks at evenly spaced bearings on a circle (heights uniform in [z_min, z_max]).
std::vector<Eigen::Vector3d> ringLandmarks(int n, const Eigen::Vector2d& centre, double radius, double z_min,
                                           double z_max, std::uint64_t seed);
// n landmarks uniform in bearing with distances uniform in [r_min, r_max] (Schroeter & Newman 2008 section 4.1).
std::vector<Eigen::Vector3d> randomLandmarks(int n, const Eigen::Vector2d& centre, double r_min, double r_max,
                                             double z_min, double z_max, std::uint64_t seed);

enum class SyntheticView { StereoStrip, Panorama };

struct SyntheticViewOptions {
  // strip: Fang & Lyons' 5 x 320 x 240 images of 66 deg (270 deg, elevations +-26 deg);
  // panorama: 720 x 150, 360 deg, elevations +-51.6 deg.
  SyntheticView kind = SyntheticView::StereoStrip;
  double camera_height = 0.4;    // m above the robot frame origin
  double min_range = 0.3;        // m, nearer points are not seen
  double max_range = 40.0;       // m, farther points are not seen
  double bearing_sigma = 0.0;    // rad, noise of each bearing (and pixel, point)
  double elevation_sigma = 0.0;  // rad
  double range_sigma_rel = 0.0;  // relative noise of the 3D point's range
  bool points = true;            // give 3D points (stereo / RGB-D); false for a plain panorama
};

struct SyntheticOptions {
  SyntheticViewOptions view;
  double compass_sigma = 0.0;   // rad, noise of each view's compass heading
  double imu_sigma = 0.0;       // rad, noise of each roll and pitch reading
  double wrong_fraction = 0.0;  // share of matches whose current side is another landmark
  std::uint64_t seed = 1;
};

struct SyntheticPair {
  HomingInput input;
  HomingTruth truth;                  // from geometry/pose.h
  std::vector<int> home_landmark;     // per match: landmark seen in the home view
  std::vector<int> current_landmark;  // per match: landmark seen in the current view
  std::vector<bool> wrong;            // per match: injected wrong correspondence
};

// The ViewSpec whose pixels the generator reports (mount at the camera height).
ViewSpec syntheticViewSpec(const SyntheticViewOptions& o);

// Observation of a world point from a pose, if the view sees it. `rng` adds the noise.
std::optional<FeatureObservation> observe(const Eigen::Vector3d& world, const Pose& pose, const ViewSpec& spec,
                                          const SyntheticViewOptions& o, SplitMixRng* rng);

SyntheticPair makeSyntheticPair(const std::vector<Eigen::Vector3d>& landmarks, const Pose& home, const Pose& current,
                                const SyntheticOptions& o);

// One KLT frame (Goedemé et al. 2005) for the matches of `pair`: each match follows its current-side
// landmark; a landmark the view cannot see is lost (std::nullopt).
TrackedFrame makeTrackedFrame(const SyntheticPair& pair, const std::vector<Eigen::Vector3d>& landmarks,
                              const Pose& pose, double dt, double turn_rate, const SyntheticViewOptions& view,
                              SplitMixRng& rng);

}  // namespace hl
