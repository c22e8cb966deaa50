#pragma once
// The holistic-sweep experiment (docs/evaluation.md): correspondence and whole-image methods
// side by side on panoramas rendered over the room-grid world's grid, for every view width
// and every change of light between home and current views (sim/illumination.h). Each
// (width, light) is one unit: render home (unchanged light) and every `cell_stride`-th cell
// (the changed light), match, run every method with its panorama preparation at the view's
// own width, and summarise the field (AAE, return ratio, catchment) as `field` does.
//
//   hl::HolisticSweepOptions o;  o.widths = {72, 144};  o.lights = {"none", "side"};
//   std::vector<hl::SweepRow> rows = hl::runHolisticSweepUnit(o, 0, ctx);   // width 72, light none

#include <string>
#include <vector>

#include "jobs/progress.h"

namespace hl {

struct HolisticSweepOptions {
  std::vector<int> widths{72, 144, 288};  // panorama columns (height: 75/360 of it), multiples of 72
  std::vector<std::string> lights{"none", "dim", "bright", "gamma", "side"};
  std::vector<std::string> methods{"argyros", "alv", "did", "mfdid", "warping", "minwarping"};
  int cell_stride = 2;  // every n-th cell of the 10 x 17 grid (0.3 m) in each direction
  std::string check() const;
  int units() const { return static_cast<int>(widths.size() * lights.size()); }
};

struct SweepRow {
  int width = 0;
  std::string light, method;
  int cells = 0, failed = 0;
  double aae = 0.0, median = 0.0;  // rad (degrees in the CSV), NaN when no cell has a direction
  double return_ratio = 0.0;
  int catchment_cells = 0;
};

// The unit's rows, one per method in options order. Unit u is width u / lights.size(),
// light u % lights.size(). Throws std::invalid_argument for bad options; hl::Cancelled.
std::vector<SweepRow> runHolisticSweepUnit(const HolisticSweepOptions& o, int unit, const JobContext& ctx);

std::string sweepRowsCsv(const std::vector<SweepRow>& rows, bool header);
// Throws std::invalid_argument naming the row that is not one sweepRowsCsv wrote.
std::vector<SweepRow> parseSweepRows(const std::string& text);

}  // namespace hl
