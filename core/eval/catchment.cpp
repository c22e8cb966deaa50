#include "eval/catchment.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace hl {

namespace {

// The grid cell nearest to p (clamped to the grid: beyond its edge the edge's images are nearest).
GridCell nearestCell(const GridLayout& g, const Eigen::Vector2d& p) {
  const auto axis = [](double v, double origin, double spacing, int n) {
    const double k = std::round((v - origin) / spacing);
    return static_cast<int>(std::clamp(k, 0.0, static_cast<double>(n - 1)));
  };
  return {axis(p.x(), g.origin.x(), g.spacing.x(), g.nx), axis(p.y(), g.origin.y(), g.spacing.y(), g.ny)};
}

long long cellKey(const GridLayout& g, GridCell c) { return static_cast<long long>(c.j) * g.nx + c.i; }

// The rows of one home and method by cell: as many entries as rows, whatever the grid's size.
std::unordered_map<long long, std::optional<double>> cellDirections(const GridLayout& g,
                                                                    const std::vector<const FieldRow*>& mine,
                                                                    const Dataset& ds) {
  std::unordered_map<long long, std::optional<double>> out;
  out.reserve(mine.size());
  for (const FieldRow* r : mine) {
    requireInside(g, *r, ds);
    out[cellKey(g, r->cell)] = r->direction;
  }
  return out;
}

}  // namespace

std::string ReturnRatioOptions::check() const {
  if (step && !(std::isfinite(*step) && *step > 0)) return "step: must be > 0 m";
  if (radius && !(std::isfinite(*radius) && *radius > 0)) return "radius: must be > 0 m";
  if (max_steps && *max_steps < 1) return "max_steps: must be >= 1, got " + std::to_string(*max_steps);
  return "";
}

std::optional<double> Catchment::ratio() const {
  if (starts == 0) return std::nullopt;
  return static_cast<double>(returned.size()) / static_cast<double>(starts);
}

void requireInside(const GridLayout& g, const FieldRow& r, const Dataset& ds) {
  if (r.cell.i < 0 || r.cell.j < 0 || r.cell.i >= g.nx || r.cell.j >= g.ny)
    throw std::invalid_argument("field rows: cell (" + std::to_string(r.cell.i) + ", " + std::to_string(r.cell.j) +
                                ") of " + r.current + " lies outside the grid of dataset " + ds.root.string());
}

Catchment catchmentOf(const GridLayout& g, const std::vector<const FieldRow*>& starts, const Eigen::Vector2d& home,
                      const ReturnRatioOptions& rr, const Dataset& ds) {
  const auto field = cellDirections(g, starts, ds);
  const double spacing = std::min(g.spacing.x(), g.spacing.y());
  const double step = rr.step.value_or(spacing), radius = rr.radius.value_or(1.5 * spacing);
  const int max_steps = rr.max_steps.value_or(2 * (g.nx + g.ny));
  Catchment c;
  c.starts = static_cast<int>(starts.size());
  for (const FieldRow* r : starts) {
    if (!r->direction) continue;  // the method gave nothing here: not even a start home counts
    Eigen::Vector2d p = r->position;
    for (int s = 0;; ++s) {
      if ((p - home).norm() <= radius) {
        c.returned.push_back(r->cell);
        break;
      }
      if (s == max_steps) break;
      const auto it = field.find(cellKey(g, nearestCell(g, p)));
      if (it == field.end() || !it->second) break;
      p += step * Eigen::Vector2d(std::cos(*it->second), std::sin(*it->second));
    }
  }
  c.area_m2 = static_cast<double>(c.returned.size()) * g.spacing.x() * g.spacing.y();
  return c;
}

}  // namespace hl
