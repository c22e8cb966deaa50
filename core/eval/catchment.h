#pragma once
// The catchment area of a home in a field over a grid database: the start cells from which a
// walker following the field reaches home, and their area (cells times the grid cell's area,
// as BoB robotics' navbench counts it). The field's return ratio is the share of starts that
// return (Schroeter & Newman 2008's measure); both come from this one walk.
//
//   hl::Catchment c = hl::catchmentOf(grid, rows_of_home_and_method, home_xy, {}, ds);
//   print(c.returned.size(), c.area_m2, c.ratio());

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dataset/dataset.h"
#include "eval/grid_field.h"

namespace hl {

struct ReturnRatioOptions {
  std::optional<double> step;    // m; default the smaller grid spacing
  std::optional<double> radius;  // m; default 1.5 x the smaller grid spacing
  std::optional<int> max_steps;  // default 2 (nx + ny)
  std::string check() const;
};

struct Catchment {
  std::vector<GridCell> returned;       // start cells whose walk reached home, in the rows' order
  int starts = 0;                       // rows walked from
  double area_m2 = 0.0;                 // returned cells x spacing.x x spacing.y
  std::optional<double> ratio() const;  // returned / starts; none without starts
};

// From every row's cell, step `rr.step` at a time along the direction of the cell nearest to
// the walker; a walk returns when it comes within `rr.radius` of home within `rr.max_steps`
// steps, and is lost at a cell without a direction (a failed one, home's own, or one without
// a row). Throws std::invalid_argument when a row's cell lies outside the grid.
Catchment catchmentOf(const GridLayout& g, const std::vector<const FieldRow*>& starts, const Eigen::Vector2d& home,
                      const ReturnRatioOptions& rr, const Dataset& ds);

// Throws std::invalid_argument naming the row's snapshot when its cell lies outside the grid.
void requireInside(const GridLayout& g, const FieldRow& r, const Dataset& ds);

}  // namespace hl
