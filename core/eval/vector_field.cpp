#include "eval/vector_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/angles.h"

namespace hl {

namespace {

void requireSameGrid(const VectorField& a, const VectorField& b) {
  const bool same = a.grid.nx == b.grid.nx && a.grid.ny == b.grid.ny && a.grid.origin == b.grid.origin &&
                    a.grid.spacing == b.grid.spacing && a.cells() == b.cells();
  if (!same) throw std::invalid_argument("fieldDifference: the two fields have different grids");
}

}  // namespace

VectorField emptyField(const GridLayout& grid) {
  if (grid.nx < 1 || grid.ny < 1) throw std::invalid_argument("VectorField: grid needs nx, ny >= 1");
  VectorField f;
  f.grid = grid;
  f.direction.assign(static_cast<size_t>(grid.nx) * static_cast<size_t>(grid.ny), std::nullopt);
  return f;
}

VectorField idealField(const GridLayout& grid, const Eigen::Vector2d& home) {
  VectorField f = emptyField(grid);
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) {
      const Eigen::Vector2d d = home - grid.position({i, j});
      if (d.norm() > 1e-9) f.direction[f.index(i, j)] = std::atan2(d.y(), d.x());
    }
  return f;
}

std::vector<double> cellDifferences(const VectorField& a, const VectorField& b) {
  requireSameGrid(a, b);
  std::vector<double> out;
  out.reserve(a.cells());
  for (size_t k = 0; k < a.cells(); ++k)
    if (a.direction[k] && b.direction[k]) out.push_back(std::abs(wrap(*a.direction[k] - *b.direction[k])));
  return out;
}

std::optional<double> fieldDifference(const VectorField& a, const VectorField& b) {
  requireSameGrid(a, b);
  double sum = 0.0;
  size_t n = 0;
  for (size_t k = 0; k < a.cells(); ++k)
    if (a.direction[k] && b.direction[k]) {
      sum += std::abs(wrap(*a.direction[k] - *b.direction[k]));
      ++n;
    }
  if (n == 0) return std::nullopt;
  return sum / static_cast<double>(n);
}

namespace {

// Bilinear blend of the unit vectors of the four cells around p; unit(i, j) is a cell's.
template <class Unit>
std::optional<Eigen::Vector2d> blend(const GridLayout& g, const Eigen::Vector2d& p, const Unit& unit) {
  const double fx = (p.x() - g.origin.x()) / g.spacing.x(), fy = (p.y() - g.origin.y()) / g.spacing.y();
  constexpr double kEdge = 1e-9;  // a point on the last row or column is inside
  if (!(fx >= -kEdge && fy >= -kEdge && fx <= g.nx - 1 + kEdge && fy <= g.ny - 1 + kEdge)) return std::nullopt;
  const int i0 = std::clamp(static_cast<int>(std::floor(fx)), 0, std::max(0, g.nx - 2));
  const int j0 = std::clamp(static_cast<int>(std::floor(fy)), 0, std::max(0, g.ny - 2));
  const double tx = std::clamp(fx - i0, 0.0, 1.0), ty = std::clamp(fy - j0, 0.0, 1.0);
  Eigen::Vector2d v(0, 0);
  for (int dj = 0; dj <= 1; ++dj)
    for (int di = 0; di <= 1; ++di) {
      const int i = std::min(i0 + di, g.nx - 1), j = std::min(j0 + dj, g.ny - 1);
      const std::optional<Eigen::Vector2d> u = unit(i, j);
      if (!u) continue;
      const double w = (di ? tx : 1.0 - tx) * (dj ? ty : 1.0 - ty);
      v += w * *u;
    }
  return v;
}

std::optional<Eigen::Vector2d> unitOf(const std::optional<double>& d) {
  if (!d) return std::nullopt;
  return Eigen::Vector2d(std::cos(*d), std::sin(*d));
}

}  // namespace

std::optional<Eigen::Vector2d> sampleField(const VectorField& f, const Eigen::Vector2d& p) {
  return blend(f.grid, p, [&](int i, int j) { return unitOf(f.at(i, j)); });
}

FieldSampler::FieldSampler(const VectorField& f) : grid_(f.grid) {
  units_.reserve(f.cells());
  for (const std::optional<double>& d : f.direction) units_.push_back(unitOf(d));
}

std::optional<Eigen::Vector2d> FieldSampler::operator()(const Eigen::Vector2d& p) const {
  return blend(grid_, p, [&](int i, int j) {
    return units_[static_cast<size_t>(j) * static_cast<size_t>(grid_.nx) + static_cast<size_t>(i)];
  });
}

}  // namespace hl
