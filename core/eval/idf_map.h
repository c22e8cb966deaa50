#pragma once
// The image difference to a home over a grid database (Zeil, Hofmann & Chahl 2003, Fig. 4's
// difference surfaces): for every cell's snapshot, the IDF between the home panorama and the
// cell's, each turned into the home's orientation by the two true headings (whole columns), as
// the ridf method prepares and compares them. The GUI's image-difference panel draws it as a
// heat map beside the vector field (docs/evaluation.md).
//
//   hl::IdfMap m = hl::idfMap(ds, "g_4_8", "", homing.ridf, ctx);
//   std::optional<double> d = m.at({3, 8});

#include <optional>
#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "homing/holistic_methods.h"
#include "jobs/progress.h"

namespace hl {

struct IdfMap {
  GridLayout grid;
  std::string home;
  Eigen::Vector2d home_position{0, 0};        // m
  std::vector<std::optional<double>> values;  // nx * ny, index i + j * nx; none where no cell snapshot
  double min = 0.0, max = 0.0;                // over the values
  std::optional<double> at(GridCell c) const;
};

// Throws DatasetError without a grid, std::invalid_argument for an unknown home or view, a home
// without ground truth, a view that is not a panorama or invalid options; hl::Cancelled.
IdfMap idfMap(const Dataset& ds, const std::string& home, const std::string& view, const RidfOptions& ridf,
              const JobContext& ctx = {});

}  // namespace hl
