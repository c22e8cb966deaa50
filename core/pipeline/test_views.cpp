#include "pipeline/test_views.h"

#include <cmath>

#include "dataset/load.h"
#include "geometry/angles.h"
#include "pipeline/pair_matching.h"

namespace hl {

std::vector<TestView> gridTestViews(const Dataset& ds, const Snapshot& current, const std::string& view) {
  const int v = viewIndex(ds, view);
  if (!ds.grid || !current.cell || !current.ground_truth || ds.views[static_cast<size_t>(v)].kind != ViewKind::Panorama)
    return {};
  const Pose& c = *current.ground_truth;
  std::vector<TestView> out;
  for (const GridCell d : {GridCell{1, 0}, GridCell{0, 1}, GridCell{-1, 0}, GridCell{0, -1}}) {
    const GridCell want{current.cell->i + d.i, current.cell->j + d.j};
    for (const Snapshot& s : ds.snapshots) {
      if (!s.cell || !(*s.cell == want) || !s.ground_truth) continue;
      const Pose& n = *s.ground_truth;
      const double dx = n.x - c.x, dy = n.y - c.y, cs = std::cos(c.heading), sn = std::sin(c.heading);
      TestView t;
      t.view = loadViews(ds, s).at(static_cast<size_t>(v));
      t.offset = {cs * dx + sn * dy, -sn * dx + cs * dy};  // world -> current robot frame
      t.turn = wrap(n.heading - c.heading);
      out.push_back(std::move(t));
      break;
    }
  }
  return out;
}

}  // namespace hl
