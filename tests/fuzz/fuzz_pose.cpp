// Pose files (pose.txt, TUM groundtruth.txt) and accelerometer files (TUM, EuRoC), and the
// robot poses and tilts made from them (which must be finite).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "util/errors.h"
#include "dataset/import_camera_pose.h"
#include "dataset/import_imu.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (bool ts : {false, true}) {
    try {
      for (const auto& r : hl::parsePoseRows(text, "pose.txt", ts))
        for (auto w : {hl::PoseWorld::YDown, hl::PoseWorld::ZUp}) {
          const hl::Pose p = hl::robotPoseFromCamera(r.q, r.t, w);
          if (!std::isfinite(p.heading) || !std::isfinite(p.tilt.roll) || !std::isfinite(p.tilt.pitch)) std::abort();
        }
    } catch (const hl::DatasetError&) {
    }
  }
  const Eigen::Matrix3d axes = hl::parseImuAxes("z,-x,-y");
  try {
    const auto s = hl::parseTumAccelerometer(text, "accelerometer.txt");
    for (const auto& a : s)
      if (auto t = hl::tiltAt(s, a.t, 0.02, axes); t && (!std::isfinite(t->roll) || !std::isfinite(t->pitch)))
        std::abort();
  } catch (const hl::DatasetError&) {
  }
  try {
    (void)hl::parseEurocImu(text, "imu0/data.csv");
  } catch (const hl::DatasetError&) {
  }
  return 0;
}
