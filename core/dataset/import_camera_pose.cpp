#include "dataset/import_camera_pose.h"

#include <cmath>

#include "dataset/import_text.h"
#include "util/errors.h"

namespace hl {

std::vector<PoseRow> parsePoseRows(const std::string& text, const std::filesystem::path& file, bool timestamped) {
  const size_t n = timestamped ? 8 : 7;
  std::vector<PoseRow> out;
  const char* names[] = {"timestamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
  for (const TextRow& r : parseTextTable(text, file, n, n)) {
    PoseRow p;
    p.line = r.line;
    const size_t o = timestamped ? 1 : 0;
    if (timestamped) {
      p.timestamp = rowNumber(file, r, 0, "timestamp");
      p.timestamp_text = r.fields[0];
    }
    double v[7];
    for (size_t k = 0; k < 7; ++k) v[k] = rowNumber(file, r, o + k, names[k + 1]);
    p.t = {v[0], v[1], v[2]};
    Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
    const double norm = q.norm();
    if (!(std::abs(norm - 1.0) < 0.01))
      throw DatasetError(file, r.line, "qw",
                         "quaternion (qx qy qz qw) has norm " + std::to_string(norm) + ", expected a unit quaternion");
    p.q = q.normalized();
    out.push_back(p);
  }
  return out;
}

Pose robotPoseFromCamera(const Eigen::Quaterniond& q_wc, const Eigen::Vector3d& t_wc, PoseWorld world) {
  const Eigen::Matrix3d m = world == PoseWorld::YDown ? opticalToRobot() : Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d r_wr = m * q_wc.toRotationMatrix() * opticalToRobot().transpose();
  const Eigen::Vector3d t = m * t_wc;
  Pose p;
  p.x = t.x();
  p.y = t.y();
  p.z = t.z();
  p.heading = wrap(std::atan2(r_wr(1, 0), r_wr(0, 0)));
  p.tilt = tiltOf(r_wr);
  return p;
}

}  // namespace hl
