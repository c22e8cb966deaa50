#include "dataset/dataset.h"

#include <algorithm>

#include "geometry/angles.h"

namespace hl {

std::string gridSizeProblem(const std::vector<long long>& sizes) {
  long long cells = 1;
  std::string text;
  for (long long n : sizes) {
    cells = n > 0 && cells <= kMaxGridCells ? cells * n : kMaxGridCells + 1;  // stops before overflow
    text += (text.empty() ? "" : " x ") + std::to_string(n);
  }
  if (cells <= kMaxGridCells) return "";
  return text + " cells is above the limit of " + std::to_string(kMaxGridCells) + " (2048 x 2048)";
}

SonarConfig SonarConfig::pioneer3at() {
  // Front ring then rear ring, as the Pioneer 3-AT numbers them (docs/algorithms.md section 2).
  const double deg[kSonarCount] = {90, 50, 30, 10, -10, -30, -50, -90, -90, -130, -150, -170, 170, 150, 130, 90};
  SonarConfig c;
  for (int k = 0; k < kSonarCount; ++k) c.angles[static_cast<size_t>(k)] = deg2rad(deg[k]);
  c.half_beam = deg2rad(15.0);
  c.max_range = 5.0;
  return c;
}

const Snapshot* Dataset::find(const std::string& id) const {
  for (const auto& s : snapshots)
    if (s.id == id) return &s;
  return nullptr;
}

int Dataset::viewIndex(const std::string& n) const {
  for (size_t i = 0; i < views.size(); ++i)
    if (views[i].name == n) return static_cast<int>(i);
  return -1;
}

std::vector<std::string> Dataset::sets() const {
  std::vector<std::string> out;
  for (const auto& s : snapshots)
    if (!s.set.empty() && std::find(out.begin(), out.end(), s.set) == out.end()) out.push_back(s.set);
  return out;
}

}  // namespace hl
