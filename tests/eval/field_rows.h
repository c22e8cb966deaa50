#pragma once
// Hand-made field rows over small synthetic grids, for the field report tests.
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "eval/grid_field.h"
#include "geometry/angles.h"
#include "util/statistics.h"

namespace hl::test {

// An nx x ny grid at 1 m from (0, 0) with a snapshot "g_i_j" per cell (ground truth, heading 0).
inline Dataset gridDataset(int nx, int ny) {
  Dataset ds;
  ds.root = "synthetic";
  ds.table = "synthetic/snapshots.csv";
  ds.grid = GridLayout{{0, 0}, {1, 1}, nx, ny};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      Snapshot s;
      s.id = "g_" + std::to_string(i) + "_" + std::to_string(j);
      s.ground_truth = Pose{.x = static_cast<double>(i), .y = static_cast<double>(j)};
      s.cell = GridCell{i, j};
      ds.snapshots.push_back(s);
    }
  return ds;
}

// Rows of `home` for `method`: direction = true direction + offset(cell), or failed where
// offset returns nullopt. Pair k is the k-th cell in table order after home's.
inline std::vector<FieldRow> makeRows(const Dataset& ds, const std::string& home, const std::string& method,
                                      const std::function<std::optional<double>(GridCell)>& offset,
                                      long long first_pair = 0, long long pair_stride = 1) {
  const Pose h = *ds.find(home)->ground_truth;
  std::vector<FieldRow> rows;
  long long k = 0;
  for (const Snapshot& s : ds.snapshots) {
    if (s.id == home) continue;
    FieldRow r;
    r.pair = first_pair + pair_stride * k++;
    r.home = home;
    r.current = s.id;
    r.cell = *s.cell;
    r.position = {s.ground_truth->x, s.ground_truth->y};
    r.method = method;
    r.kept = 40;
    r.truth = std::atan2(h.y - r.position.y(), h.x - r.position.x());
    if (const auto o = offset(r.cell)) {
      r.used = 30;
      r.direction = wrap(r.truth + *o);
      r.error = angularError(*r.direction, r.truth);
    } else {
      r.status = HomingStatus::TooFewMatches;
    }
    r.method_seconds = 0.002;
    r.match_seconds = 0.01;
    rows.push_back(r);
  }
  return rows;
}

inline std::optional<double> none(GridCell) { return 0.0; }

inline bool sameRow(const FieldRow& a, const FieldRow& b) {
  return a.pair == b.pair && a.home == b.home && a.current == b.current && a.cell == b.cell &&
         a.position == b.position && a.method == b.method && a.status == b.status && a.kept == b.kept &&
         a.used == b.used && a.direction == b.direction && a.truth == b.truth && a.error == b.error &&
         a.heading_change == b.heading_change && a.compass_error == b.compass_error &&
         a.method_seconds == b.method_seconds && a.match_seconds == b.match_seconds;
}

}  // namespace hl::test
