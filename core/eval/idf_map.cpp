#include "eval/idf_map.h"

#include <algorithm>

#include "dataset/load.h"
#include "geometry/angles.h"
#include "holistic/mfdid.h"
#include "pipeline/pair_matching.h"
#include "util/errors.h"

namespace hl {

std::optional<double> IdfMap::at(GridCell c) const {
  if (c.i < 0 || c.j < 0 || c.i >= grid.nx || c.j >= grid.ny) return std::nullopt;
  return values[static_cast<size_t>(c.i + c.j * grid.nx)];
}

IdfMap idfMap(const Dataset& ds, const std::string& home, const std::string& view, const RidfOptions& ridf,
              const JobContext& ctx) {
  if (std::string e = ridf.check(); !e.empty()) throw std::invalid_argument("ridf: " + e);
  if (!ds.grid) throw DatasetError(ds.table.empty() ? ds.root : ds.table, 0, "layout", "the dataset has no grid");
  const Snapshot* h = ds.find(home);
  if (!h) throw std::invalid_argument("image difference map: no snapshot '" + home + "'");
  if (!h->ground_truth) throw std::invalid_argument("image difference map: home '" + home + "' has no ground truth");
  const int v = viewIndex(ds, view);
  const HolisticImage hi = preparePanorama(loadViews(ds, *h).at(static_cast<size_t>(v)), ridf.prep);
  IdfMap m;
  m.grid = *ds.grid;
  m.home = home;
  m.home_position = {h->ground_truth->x, h->ground_truth->y};
  m.values.assign(static_cast<size_t>(m.grid.nx * m.grid.ny), std::nullopt);
  const size_t n = ds.snapshots.size();
  for (size_t k = 0; k < n; ++k) {
    const Snapshot& s = ds.snapshots[k];
    ctx.throwIfCancelled();
    if (!s.cell || !s.ground_truth || s.cell->i < 0 || s.cell->j < 0 || s.cell->i >= m.grid.nx ||
        s.cell->j >= m.grid.ny)
      continue;
    const HolisticImage c = preparePanorama(loadViews(ds, s).at(static_cast<size_t>(v)), ridf.prep);
    if (c.pixels.size() != hi.pixels.size()) continue;
    const HolisticImage aligned = alignToHome(c, wrap(h->ground_truth->heading - s.ground_truth->heading));
    m.values[static_cast<size_t>(s.cell->i + s.cell->j * m.grid.nx)] =
        imageDifference(hi.pixels, aligned.pixels, ridf.metric);
    ctx.report(static_cast<double>(k + 1) / static_cast<double>(n), "image differences");
  }
  bool first = true;
  for (const auto& d : m.values)
    if (d) {
      m.min = first ? *d : std::min(m.min, *d);
      m.max = first ? *d : std::max(m.max, *d);
      first = false;
    }
  return m;
}

}  // namespace hl
