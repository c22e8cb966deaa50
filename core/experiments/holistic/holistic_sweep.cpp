#include "experiments/holistic/holistic_sweep.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "eval/field_report.h"
#include "geometry/angles.h"
#include "homing/comparison.h"
#include "homing/registry.h"
#include "playback/home_matcher.h"
#include "sim/illumination.h"
#include "sim/render.h"
#include "sim/views.h"
#include "sim/world.h"
#include "util/csv.h"
#include "util/errors.h"
#include "util/number_format.h"
#include "util/statistics.h"

namespace hl {

namespace {

constexpr int kSearchSteps = 72;  // MinWarping's and warping's directions and turns: divide every width

// Every whole-image method at the view's own width (no resizing), searches at 72 steps.
HomingOptions sweepHoming() {
  HomingOptions h;
  h.ridf.prep.width = h.did.prep.width = h.mfdid.prep.width = h.warping.prep.width = h.minwarping.prep.width = 0;
  h.minwarping.search.direction_steps = h.minwarping.search.compass_steps = kSearchSteps;
  h.warping.search.direction_steps = h.warping.search.compass_steps = kSearchSteps;
  return h;
}

std::string deg(double rad) { return std::isfinite(rad) ? formatFixed(rad2deg(rad), 3) : ""; }

}  // namespace

std::string HolisticSweepOptions::check() const {
  if (widths.empty() || lights.empty() || methods.empty()) return "widths, lights and methods must not be empty";
  for (int w : widths)
    if (w < 72 || w > 1440 || w % kSearchSteps != 0) return "widths must be multiples of 72 from 72 to 1440";
  for (const auto& l : lights)
    if (!illuminationByName(l)) return "unknown light '" + l + "'";
  for (const auto& m : methods) {
    const auto& table = methodTable();
    const auto it = std::find_if(table.begin(), table.end(), [&](const MethodInfo& i) { return i.name == m; });
    if (it == table.end()) return "unknown method '" + m + "'";
    if (it->motion == MotionKind::HeadingOnly) return "method '" + m + "' gives no direction";
  }
  if (cell_stride < 1 || cell_stride > 8) return "cell_stride must be 1 to 8";
  return {};
}

std::vector<SweepRow> runHolisticSweepUnit(const HolisticSweepOptions& o, int unit, const JobContext& ctx) {
  if (std::string e = o.check(); !e.empty()) throw std::invalid_argument("holistic-sweep: " + e);
  if (unit < 0 || unit >= o.units()) throw std::invalid_argument("holistic-sweep: no unit " + std::to_string(unit));
  const int width = o.widths[static_cast<size_t>(unit) / o.lights.size()];
  const std::string light = o.lights[static_cast<size_t>(unit) % o.lights.size()];
  const World world = makeWorld("room-grid");
  const ViewSpec spec = simPanoramaSpec(width, std::max(8, static_cast<int>(std::lround(width * 75.0 / 360.0))));
  const RenderOptions quick{.supersample = 1, .threads = 1};

  // The sub-grid: every cell_stride-th cell of the world's grid; home at its middle cell.
  Dataset ds;
  ds.name = "holistic-sweep";
  const GridLayout& g = *world.grid;
  ds.grid = GridLayout{g.origin, g.spacing * static_cast<double>(o.cell_stride),
                       (g.nx + o.cell_stride - 1) / o.cell_stride, (g.ny + o.cell_stride - 1) / o.cell_stride};
  for (int j = 0; j < ds.grid->ny; ++j)
    for (int i = 0; i < ds.grid->nx; ++i) {
      Snapshot s;
      s.id = "g_" + std::to_string(i) + "_" + std::to_string(j);
      s.cell = GridCell{i, j};
      const Eigen::Vector2d p = ds.grid->position(*s.cell);
      s.ground_truth = Pose{.x = p.x(), .y = p.y()};
      ds.snapshots.push_back(s);
    }
  const GridCell home_cell{ds.grid->nx / 2, ds.grid->ny / 2};
  const Snapshot& home = *ds.find("g_" + std::to_string(home_cell.i) + "_" + std::to_string(home_cell.j));

  // Views: home in the unchanged light, every cell in the changed one (DID's neighbours too).
  const Illumination change = *illuminationByName(light);
  std::map<std::string, View> views;
  for (const Snapshot& s : ds.snapshots) {
    ctx.throwIfCancelled();
    View v = render(world, spec, *s.ground_truth, quick);
    relight(v, change);
    views.emplace(s.id, std::move(v));
  }
  const View home_view = render(world, spec, *home.ground_truth, quick);
  const HomeMatcher matcher(home_view, FeatureOptions{}, nullptr);
  const HomingOptions homing = sweepHoming();
  std::vector<FieldRow> rows;
  long long pair = 0;
  for (const Snapshot& s : ds.snapshots) {
    if (s.id == home.id) continue;
    ctx.throwIfCancelled();
    HomingInput in;
    in.matches = matcher.match(views.at(s.id)).correspondences;
    in.home_compass = in.current_compass = 0.0;  // the world's exact compass (every view faces +x)
    in.home_panorama = home_view;
    in.current_panorama = views.at(s.id);
    for (const GridCell d : {GridCell{1, 0}, GridCell{0, 1}, GridCell{-1, 0}, GridCell{0, -1}})
      if (const Snapshot* n = ds.find("g_" + std::to_string(s.cell->i + d.i) + "_" + std::to_string(s.cell->j + d.j)))
        in.test_views.push_back({views.at(n->id), ds.grid->position(*n->cell) - ds.grid->position(*s.cell), 0.0});
    const HomingTruth truth = homingTruth(*s.ground_truth, *home.ground_truth);
    for (const MethodResult& r : runMethods(in, o.methods, homing, truth)) {
      FieldRow row;
      row.pair = pair;
      row.home = home.id;
      row.current = s.id;
      row.cell = *s.cell;
      row.position = {s.ground_truth->x, s.ground_truth->y};
      row.method = r.method;
      row.status = r.vector.status;
      row.truth = truth.direction;  // heading 0: the robot frame is the world frame
      if (r.vector.ok() && r.vector.has_direction) {
        row.direction = wrap(r.vector.direction);
        row.error = angularError(*row.direction, row.truth);
      }
      rows.push_back(row);
    }
    ++pair;
    ctx.report(static_cast<double>(pair) / static_cast<double>(ds.snapshots.size() - 1), s.id);
  }
  std::vector<SweepRow> out;
  for (const FieldSummary& f : summarizeField(rows, ds, {})) {
    SweepRow r;
    r.width = width;
    r.light = light;
    r.method = f.method;
    r.cells = f.cells;
    r.failed = f.failed;
    r.aae = f.aae_mean.value_or(NAN);
    r.median = f.aae_median.value_or(NAN);
    r.return_ratio = f.return_ratio.value_or(0.0);
    r.catchment_cells = f.catchment_cells;
    out.push_back(r);
  }
  return out;
}

std::string sweepRowsCsv(const std::vector<SweepRow>& rows, bool header) {
  std::ostringstream o;
  if (header) o << "width,light,method,cells,failed,aae_deg,median_deg,return_ratio,catchment_cells\n";
  for (const SweepRow& r : rows)
    o << r.width << "," << r.light << "," << r.method << "," << r.cells << "," << r.failed << "," << deg(r.aae) << ","
      << deg(r.median) << "," << formatFixed(r.return_ratio, 4) << "," << r.catchment_cells << "\n";
  return o.str();
}

std::vector<SweepRow> parseSweepRows(const std::string& text) {
  try {
    const CsvTable t = parseCsv(sweepRowsCsv({}, true) + text, "holistic-sweep rows");
    const auto count = [&](const CsvRow& row, int col, const char* name) {
      const auto v = csvOptionalInt(t, row, col, name);
      if (!v || *v < 0)
        throw std::invalid_argument("holistic-sweep rows, line " + std::to_string(row.line) + ": " + name);
      return *v;
    };
    std::vector<SweepRow> out;
    for (const CsvRow& row : t.rows) {
      SweepRow r;
      r.width = count(row, 0, "width");
      r.light = csvText(row, 1);
      r.method = csvText(row, 2);
      r.cells = count(row, 3, "cells");
      r.failed = count(row, 4, "failed");
      r.aae = deg2rad(csvOptionalNumber(t, row, 5, "aae_deg").value_or(NAN));
      r.median = deg2rad(csvOptionalNumber(t, row, 6, "median_deg").value_or(NAN));
      r.return_ratio = csvNumber(t, row, 7, "return_ratio");
      r.catchment_cells = count(row, 8, "catchment_cells");
      out.push_back(r);
    }
    return out;
  } catch (const DatasetError& e) {
    throw std::invalid_argument(e.what());
  }
}

}  // namespace hl
