#include "dataset/import_imu.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dataset/import_text.h"
#include "util/csv.h"
#include "util/errors.h"

namespace hl {

namespace fs = std::filesystem;

Eigen::Matrix3d parseImuAxes(const std::string& text) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  std::vector<std::string> parts;
  for (size_t b = 0;;) {
    const size_t c = text.find(',', b);
    parts.push_back(trim(text.substr(b, c == std::string::npos ? std::string::npos : c - b)));
    if (c == std::string::npos) break;
    b = c + 1;
  }
  if (parts.size() != 3) throw std::invalid_argument("IMU axes '" + text + "' must be three axes like z,-x,-y");
  for (int r = 0; r < 3; ++r) {
    const std::string& p = parts[static_cast<size_t>(r)];
    const bool neg = !p.empty() && p[0] == '-';
    const std::string a = (neg || (!p.empty() && p[0] == '+')) ? p.substr(1) : p;
    if (a != "x" && a != "y" && a != "z")
      throw std::invalid_argument("IMU axis '" + p + "' is not x, y or z (with a sign)");
    m(r, a[0] - 'x') = neg ? -1.0 : 1.0;
  }
  if (std::abs(m.determinant() - 1.0) > 1e-9)
    throw std::invalid_argument("IMU axes '" + text + "' do not form a right-handed rotation");
  return m;
}

Tilt tiltFromAccel(const Eigen::Vector3d& a) {
  Tilt t;
  t.roll = std::atan2(a.y(), a.z());
  t.pitch = std::atan2(-a.x(), std::hypot(a.y(), a.z()));
  return t;
}

namespace {

void checkMagnitude(const fs::path& file, int line, const Eigen::Vector3d& a) {
  // Far below gravity the direction of the vector says nothing about tilt (or the sensor failed).
  if (!(a.norm() >= 1.0) || a.norm() > 1000.0)
    throw DatasetError(file, line, "a", "acceleration of " + std::to_string(a.norm()) + " m/s^2 cannot give a tilt");
}

}  // namespace

std::vector<AccelSample> parseTumAccelerometer(const std::string& text, const fs::path& file) {
  std::vector<AccelSample> out;
  for (const TextRow& r : parseTextTable(text, file, 4, 4)) {
    AccelSample s;
    s.line = r.line;
    s.t = rowNumber(file, r, 0, "timestamp");
    s.a = {rowNumber(file, r, 1, "ax"), rowNumber(file, r, 2, "ay"), rowNumber(file, r, 3, "az")};
    checkMagnitude(file, r.line, s.a);
    out.push_back(s);
  }
  sortByTime(out, file);
  return out;
}

std::vector<AccelSample> parseEurocImu(const std::string& text, const fs::path& file) {
  std::vector<AccelSample> out;
  for (const TextRow& r : parseTextTable(text, file, 7, 7, true)) {
    AccelSample s;
    s.line = r.line;
    const auto ns = parseInteger(r.fields[0]);
    if (!ns || *ns < 0)
      throw DatasetError(file, r.line, "timestamp [ns]", "expected an integer, got '" + r.fields[0] + "'");
    s.t = static_cast<double>(*ns) * 1e-9;
    for (size_t k = 1; k <= 3; ++k) (void)rowNumber(file, r, k, "w");
    s.a = {rowNumber(file, r, 4, "a_x"), rowNumber(file, r, 5, "a_y"), rowNumber(file, r, 6, "a_z")};
    checkMagnitude(file, r.line, s.a);
    out.push_back(s);
  }
  sortByTime(out, file);
  return out;
}

void sortByTime(std::vector<AccelSample>& s, const fs::path& file) {
  std::stable_sort(s.begin(), s.end(), [](const AccelSample& a, const AccelSample& b) { return a.t < b.t; });
  for (size_t i = 1; i < s.size(); ++i)
    if (s[i].t == s[i - 1].t)
      throw DatasetError(
          file, std::max(s[i].line, s[i - 1].line), "timestamp",
          "duplicate timestamp (also on line " + std::to_string(std::min(s[i].line, s[i - 1].line)) + ")");
}

std::optional<Tilt> tiltAt(const std::vector<AccelSample>& s, double t, double gap, const Eigen::Matrix3d& axes) {
  auto it = std::lower_bound(s.begin(), s.end(), t - gap, [](const AccelSample& a, double v) { return a.t < v; });
  Eigen::Vector3d sum(0, 0, 0);
  int n = 0;
  for (; it != s.end() && it->t <= t + gap; ++it, ++n) sum += it->a;
  if (n == 0) return std::nullopt;
  return tiltFromAccel(axes * (sum / n));
}

}  // namespace hl
