#pragma once
// The experiments' figures as SVG (on SvgWriter): line plots with error bars, one series per
// method (Schroeter & Newman 2008 Figs. 3-5), and quiver plots of homing vector fields with landmarks
// (Schroeter & Newman 2008 Fig. 2). Panels are laid out in a grid in one document.
//
//   hl::LinePlot p;  p.title = "vs ideal";  p.x_label = "landmarks";  p.y_label = "deg";
//   p.series.push_back({"alv", {5, 10, 25}, {30, 20, 12}, {4, 3, 2}});
//   std::string svg = hl::linePlotsSvg({p}, /*columns=*/1);
//
//   hl::QuiverPlot q;  q.field = field;  q.points = landmarks_xy;  q.home = Eigen::Vector2d(0, 0);
//   std::string svg2 = hl::quiverPlotsSvg({q}, 1);

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "eval/vector_field.h"
#include "util/svg.h"

namespace hl {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;
  std::vector<double> error;  // empty, or one half-length per y: error bars (e.g. a standard deviation)
};

struct LinePlot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<PlotSeries> series;
  std::optional<double> y_min;  // axis range; default from the data (from 0 when all y >= 0)
  std::optional<double> y_max;
};

// Draws `p` into the rectangle (x, y, w, h) of `svg`. Throws std::invalid_argument if a
// series' x, y (and error) sizes differ or a value is not finite.
void drawLinePlot(SvgWriter& svg, const LinePlot& p, double x, double y, double w, double h);
std::string linePlotsSvg(const std::vector<LinePlot>& panels, int columns, double panel_w = 520, double panel_h = 340);

struct QuiverPlot {
  std::string title;
  std::optional<VectorField> field;           // arrows (unit length, scaled to the cell size)
  int stride = 1;                             // draw every stride-th cell along each axis
  std::vector<Eigen::Vector2d> points;        // e.g. landmarks: crosses
  std::vector<bool> marked;                   // per point: a square instead of a cross (wrong match)
  std::optional<Eigen::Vector2d> home;        // drawn as a circle
  std::optional<Eigen::AlignedBox2d> area;    // drawn as a dashed rectangle (e.g. the field's grid)
  std::optional<Eigen::AlignedBox2d> extent;  // world area shown; default the field's grid or the points
};

void drawQuiverPlot(SvgWriter& svg, const QuiverPlot& q, double x, double y, double w, double h);
std::string quiverPlotsSvg(const std::vector<QuiverPlot>& panels, int columns, double panel_px = 420);

// The colour of series k (a fixed 8-colour palette, repeating).
std::string seriesColour(size_t k);

}  // namespace hl
