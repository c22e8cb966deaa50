#pragma once
// Homing vector fields (Schroeter & Newman 2008 section 4.1): a grid of positions, each with the direction
// (world frame) a method would drive from there, and the measures between fields.
//
//   hl::VectorField ideal = hl::idealField(grid, home);          // every vector points at home
//   std::optional<double> d = hl::fieldDifference(field, ideal);  // eq. 5, rad
//   std::optional<Eigen::Vector2d> v = hl::sampleField(field, {1.03, -2.4});
//
// Cells are row-major: cell (i, j) is direction[j * nx + i] at grid.position({i, j}).

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "dataset/dataset.h"

namespace hl {

struct VectorField {
  GridLayout grid;
  std::vector<std::optional<double>> direction;  // rad, world frame; nullopt: none (home, failed)

  size_t index(int i, int j) const {
    return static_cast<size_t>(j) * static_cast<size_t>(grid.nx) + static_cast<size_t>(i);
  }
  const std::optional<double>& at(int i, int j) const { return direction[index(i, j)]; }
  size_t cells() const { return direction.size(); }
};

// An empty field (no directions) on `grid`.
VectorField emptyField(const GridLayout& grid);

// Every vector points straight at `home`; the cell at home (within 1e-9 m) has none.
VectorField idealField(const GridLayout& grid, const Eigen::Vector2d& home);

// Schroeter & Newman 2008 eq. 5: the mean absolute angle difference |wrap(theta_1 - theta_2)| (rad, in
// [0, pi]) over the cells where both fields have a direction. The printed eq. 6 uses
// arctan(v_y / v_x), which cannot tell opposite vectors apart; atan2 is used instead, so
// that a vector pointing away from home counts as 180 degrees. Throws std::invalid_argument
// if the grids differ; std::nullopt when no cell has both.
std::optional<double> fieldDifference(const VectorField& a, const VectorField& b);

// Per cell |wrap(a - b)| where both have a direction (rad), in cell order.
std::vector<double> cellDifferences(const VectorField& a, const VectorField& b);

// Bilinear interpolation of the unit vectors of the four surrounding cells (a cell without a
// direction contributes a zero vector, so the field fades out towards home). std::nullopt
// outside the grid. The result is not normalised: near a sink it tends to zero.
std::optional<Eigen::Vector2d> sampleField(const VectorField& f, const Eigen::Vector2d& p);

// sampleField for many points of one field (a walk along it): each cell's unit vector is
// computed once, the samples are sampleField's bit for bit.
class FieldSampler {
 public:
  explicit FieldSampler(const VectorField& f);
  std::optional<Eigen::Vector2d> operator()(const Eigen::Vector2d& p) const;

 private:
  GridLayout grid_;
  std::vector<std::optional<Eigen::Vector2d>> units_;  // per cell, VectorField's order
};

}  // namespace hl
