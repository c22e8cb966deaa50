#include "dataset/consistency.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "util/errors.h"
#include "util/number_format.h"

namespace hl {

namespace {

std::string snapshotAt(const Snapshot& s) {
  return "'" + s.id + "'" + (s.line > 0 ? " (line " + std::to_string(s.line) + ")" : "");
}

std::string cellName(const GridCell& c) { return "(" + std::to_string(c.i) + ", " + std::to_string(c.j) + ")"; }

std::string pointText(double x, double y) { return "(" + formatShort(x, 3) + ", " + formatShort(y, 3) + ") m"; }

void checkCells(const Dataset& ds) {
  std::map<std::pair<std::string, std::pair<int, int>>, const Snapshot*> seen;
  for (const Snapshot& s : ds.snapshots) {
    if (!s.cell) continue;
    const auto [it, fresh] = seen.emplace(std::make_pair(s.set, std::make_pair(s.cell->i, s.cell->j)), &s);
    if (!fresh)
      throw DatasetError(ds.table, s.line, "cell",
                         "snapshots " + snapshotAt(*it->second) + " and " + snapshotAt(s) + " of set '" + s.set +
                             "' are both in grid cell " + cellName(*s.cell) + "; a cell holds one snapshot of a set");
  }
}

void warnCellsOffPose(Dataset& ds) {
  if (!ds.grid) return;
  const GridLayout& g = *ds.grid;
  int off = 0;
  std::string first;
  for (const Snapshot& s : ds.snapshots) {
    if (!s.cell || !s.ground_truth) continue;
    const Eigen::Vector2d at = g.position(*s.cell), d = Eigen::Vector2d(s.ground_truth->x, s.ground_truth->y) - at;
    if (std::abs(d.x()) <= 0.5 * g.spacing.x() && std::abs(d.y()) <= 0.5 * g.spacing.y()) continue;
    if (off++ == 0)
      first = snapshotAt(s) + ": cell " + cellName(*s.cell) + " is at " + pointText(at.x(), at.y()) + ", its pose at " +
              pointText(s.ground_truth->x, s.ground_truth->y);
  }
  if (off > 0)
    ds.warnings.push_back(ds.table.string() + ": " + std::to_string(off) +
                          " snapshot(s) lie more than half a grid spacing from their cell's position (first " + first +
                          "); field measures angular errors at the pose but walks the return ratio by cells");
}

void warnSonarBeyondRange(Dataset& ds) {
  constexpr double kSlack = 1.1;  // a reading at the stated maximum (no echo) plus rounding is normal
  const double limit = kSlack * ds.sonar.max_range;
  int readings = 0, snapshots = 0;
  double largest = 0;
  const Snapshot* at = nullptr;
  for (const Snapshot& s : ds.snapshots) {
    if (!s.sonar) continue;
    const int before = readings;
    for (double r : *s.sonar)
      if (r > limit) {
        ++readings;
        if (r > largest) largest = r, at = &s;
      }
    if (readings > before) ++snapshots;
  }
  if (readings == 0) return;
  const bool units = largest >= 100 * ds.sonar.max_range;
  ds.warnings.push_back(ds.table.string() + ": " + std::to_string(readings) + " sonar reading(s) in " +
                        std::to_string(snapshots) + " snapshot(s) exceed the stated maximum range of " +
                        formatShort(ds.sonar.max_range, 3) + " m (largest " + formatShort(largest, 4) + " m, " +
                        snapshotAt(*at) + ")" +
                        (units ? "; ranges are in pointText: were these written in millimetres?" : ""));
}

}  // namespace

void checkConsistency(Dataset& ds) {
  checkCells(ds);
  warnCellsOffPose(ds);
  warnSonarBeyondRange(ds);
}

}  // namespace hl
