#include "sim/sensors.h"

#include <algorithm>
#include <cmath>

#include "geometry/angles.h"
#include "sim/raycast.h"

namespace hl {

Tilt simulateImu(const Pose& p, const SensorNoise& n, Rng& rng) {
  Tilt t;
  t.roll = p.tilt.roll + rng.gaussian(n.imu_sigma);
  t.pitch = p.tilt.pitch + rng.gaussian(n.imu_sigma);
  return t;
}

double simulateCompass(const Pose& p, const SensorNoise& n, Rng& rng) {
  return wrap(p.heading + rng.gaussian(n.compass_sigma));
}

SonarRanges simulateSonar(const World& w, const Pose& p, const SonarConfig& cfg, const SensorNoise& n, Rng& rng) {
  const Eigen::Matrix3d r = p.rotation();
  const Eigen::Vector3d origin = p.robotToWorld({0, 0, kSonarHeight});
  SonarRanges out{};
  for (size_t k = 0; k < out.size(); ++k) {
    double range = cfg.max_range;
    for (int i = 0; i < kSonarRaysPerBeam; ++i) {
      const double f = kSonarRaysPerBeam == 1 ? 0.0 : 2.0 * i / (kSonarRaysPerBeam - 1) - 1.0;  // -1 .. 1
      const double a = cfg.angles[k] + f * cfg.half_beam;
      const Eigen::Vector3d dir = r * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
      if (const auto hit = castRay(w, origin, dir, range)) range = hit->distance;
    }
    out[k] = std::clamp(range + rng.gaussian(n.sonar_sigma), 0.0, cfg.max_range);
  }
  return out;
}

}  // namespace hl
