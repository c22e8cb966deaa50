#pragma once
// Field results as users read them: per (home, method) the average angular error (mean,
// median, 90th percentile) and the return ratio, the rows as CSV (and back, for `merge`),
// a JSON summary and quiver plots (SVG and PNG) with the home marked and arrows coloured by
// their angular error.
//
//   auto sums = hl::summarizeField(rows, ds, {});
//   std::string csv = hl::fieldRowsCsv(rows);
//   std::vector<hl::FieldRow> back = hl::parseFieldRowsCsv(csv, "field.csv");
//   std::string svg = hl::fieldQuiverSvg(rows, ds, "g_0_0", "alv");
//
// Return ratio (docs/evaluation.md): from every cell but home, walk with a fixed step using the
// vector of the cell nearest to the walker (the database image a robot there would see);
// a walk returns when it comes within `radius` of home within `max_steps` steps (a start
// already that close counts as returned). The nearest cell is the grid cell nearest to the
// walker, clamped to the grid; a cell without a vector (failed, home's own, no snapshot)
// ends the walk unreturned, and a start whose own vector failed never counts as returned
// (so a method that fails everywhere has a return ratio of 0).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include "dataset/dataset.h"
#include "eval/catchment.h"
#include "eval/grid_field.h"
#include "eval/vector_field.h"

namespace hl {

struct FieldSummary {
  std::string home, method;
  int cells = 0;                                        // rows (current cells) for this home and method
  int failed = 0;                                       // rows without a direction
  std::optional<double> aae_mean, aae_median, aae_p90;  // rad, over cells with a direction (beta)
  std::optional<double> compass_mean, compass_median;   // rad, compass error (psi), over cells with one
  std::optional<double> return_ratio;                   // share of start cells that returned
  int catchment_cells = 0;                              // start cells that returned (eval/catchment.h)
  double catchment_m2 = 0.0;                            // their area: cells x spacing x spacing
  double mean_method_seconds = 0.0;
};

// One summary per (home, method) in order of first appearance in `rows` sorted (stably) by
// pair, so the concatenation of shard rows in any order gives the full run's summaries.
// AAE is over the rows with a direction; failed rows count in `failed` and as unreturned
// starts. Throws std::invalid_argument when a (pair, method) appears twice, a home is not a
// snapshot with ground truth or a cell is outside the grid; DatasetError without a grid.
std::vector<FieldSummary> summarizeField(const std::vector<FieldRow>& rows, const Dataset& ds,
                                         const ReturnRatioOptions& rr);

// The rows of one home and method as a VectorField on the dataset's grid (home: none).
VectorField fieldOf(const std::vector<FieldRow>& rows, const Dataset& ds, const std::string& home,
                    const std::string& method);

// CSV with a header: pair, home, current, i, j, x_m, y_m, method, status, kept, used,
// direction_deg, truth_deg, error_deg, heading_change_deg, compass_error_deg, method_ms,
// match_ms. Angles in degrees, angles and positions with 6 decimals, times with 3; direction
// and error empty when the method failed, heading change and compass error empty when the
// method estimates no heading change (or failed).
// fieldRowsCsv(parseFieldRowsCsv(t)) == t for any t this wrote; computeGridField's rows have
// been through this text already, so parsing its CSV gives them back exactly.
std::string fieldRowsCsv(const std::vector<FieldRow>& rows);
// Parses fieldRowsCsv() output; throws DatasetError naming `file`, the line and the column.
std::vector<FieldRow> parseFieldRowsCsv(const std::string& text, const std::string& file);

// {"program", "dataset", "options": <options_json verbatim>, "summaries": [...]}, degrees.
std::string fieldJson(const std::vector<FieldSummary>& sums, const Dataset& ds, const std::string& options_json);

// Terminal table: home, method, cells, failed, AAE mean/median/p90 (deg), return ratio.
// With `catchment`, two more columns: the cells that return and their area (eval/catchment.h);
// with `compass`, the compass error's mean and median ("-" for methods without a compass estimate).
std::string fieldTable(const std::vector<FieldSummary>& sums, bool catchment = false, bool compass = false);

// Colour of an angular error (rad, clamped to [0, pi]): green (0) through yellow (90 deg) to
// red (180 deg), as 8-bit RGB and as "#rrggbb".
std::array<std::uint8_t, 3> errorColour(double error);
std::string errorColourHex(double error);

// Pixel geometry shared by the SVG and PNG quiver plots (and usable by a GUI map view): y
// points down, `cell_px` pixels per grid spacing (the smaller one), margins for the title,
// the axis labels and the colour legend on the right.
struct FieldArrow {
  std::string current;
  Eigen::Vector2d centre{0, 0}, tail{0, 0}, tip{0, 0};  // px; tail == tip == centre when failed
  std::optional<double> direction, error;               // rad, world frame; none when failed
};
struct FieldPlotLayout {
  FieldSummary summary;                        // with default return-ratio options
  std::string title;                           // "METHOD, home HOME: AAE ..., RR ..."
  Eigen::AlignedBox2d area;                    // m, the rows' cells +- half a spacing, and home
  GridCell first, last;                        // the corners of the rows' cells (the axes' ticks)
  Eigen::Vector2d home{0, 0};                  // m
  double scale = 1.0;                          // px per m
  double left = 0, top = 0;                    // px, where area's (min x, max y) corner is drawn
  double width = 0, height = 0;                // px, the whole figure
  double legend_x = 0;                         // px, left edge of the colour legend
  double arrow_px = 0;                         // px, arrow length
  std::vector<FieldArrow> arrows;              // one per row of the home and method, by pair
  std::vector<Eigen::AlignedBox2d> catchment;  // px, the cells whose walk returns (shaded)
  Eigen::Vector2d px(const Eigen::Vector2d& world) const {
    return {left + scale * (world.x() - area.min().x()), top + scale * (area.max().y() - world.y())};
  }
};
// Largest side of a plot's area (px): cells far apart on a large grid get smaller than cell_px.
inline constexpr double kMaxFieldPlotPx = 4000;
// Throws std::invalid_argument when no row has this home and method (or cell_px < 4).
// `rr` as given to summarizeField (the title's return ratio).
FieldPlotLayout fieldPlotLayout(const std::vector<FieldRow>& rows, const Dataset& ds, const std::string& home,
                                const std::string& method, double cell_px, const ReturnRatioOptions& rr = {});

// Quiver plot of one home and method: unit arrows at the cells, coloured from green (0 deg)
// through yellow to red (180 deg), failed cells as grey dots, home as a ring with a dot, a
// colour legend; the title gives AAE and return ratio. Exactly one <polygon> (arrow head)
// per cell with a direction. Throws std::invalid_argument when no row has home and method.
// The PNG version draws the same with OpenCV (anti-aliased arrows), `cell_px` per spacing.
std::string fieldQuiverSvg(const std::vector<FieldRow>& rows, const Dataset& ds, const std::string& home,
                           const std::string& method, const ReturnRatioOptions& rr = {});
cv::Mat fieldQuiverImage(const std::vector<FieldRow>& rows, const Dataset& ds, const std::string& home,
                         const std::string& method, int cell_px = 40, const ReturnRatioOptions& rr = {});  // BGR

}  // namespace hl
