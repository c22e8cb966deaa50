#pragma once
// Simulated non-visual sensors with Gaussian noise: IMU (roll, pitch), compass (heading)
// and the 16-transducer sonar ring. Each reading draws from the caller's Rng in a fixed
// order (IMU: roll then pitch; sonar: one draw per transducer in cfg order), even when
// sigma is 0, so changing one noise level never shifts the other streams.
//
//   hl::Rng rng(seed);
//   hl::SensorNoise noise{.imu_sigma = hl::deg2rad(1), .compass_sigma = hl::deg2rad(2), .sonar_sigma = 0.02};
//   hl::Tilt imu = hl::simulateImu(pose, noise, rng);
//   hl::SonarRanges s = hl::simulateSonar(world, pose, hl::SonarConfig::pioneer3at(), noise, rng);

#include "dataset/dataset.h"
#include "dataset/snapshot.h"
#include "geometry/pose.h"
#include "sim/world.h"
#include "util/random.h"

namespace hl {

struct SensorNoise {
  double imu_sigma = 0.0;      // rad, on roll and on pitch
  double compass_sigma = 0.0;  // rad
  double sonar_sigma = 0.0;    // m
};

// Sonar transducers: on the robot's vertical axis at this height (robot frame),
// horizontal in the robot frame, so ranges are from the robot's centre.
inline constexpr double kSonarHeight = 0.25;  // m
inline constexpr int kSonarRaysPerBeam = 7;   // odd: the axis ray is one of them

Tilt simulateImu(const Pose& p, const SensorNoise& n, Rng& rng);
double simulateCompass(const Pose& p, const SensorNoise& n, Rng& rng);  // wrap(heading + noise)

// Each transducer reads the nearest hit over kSonarRaysPerBeam rays spread evenly across
// its beam (axis +- cfg.half_beam, in the robot's horizontal plane), capped at
// cfg.max_range (nothing hit = max_range), plus noise, clamped to [0, max_range].
SonarRanges simulateSonar(const World& w, const Pose& p, const SonarConfig& cfg, const SensorNoise& n, Rng& rng);

}  // namespace hl
