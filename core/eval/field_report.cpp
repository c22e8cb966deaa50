#include "eval/field_report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "geometry/angles.h"
#include "homing/registry.h"
#include "hominglab/version.h"
#include "util/csv.h"
#include "util/errors.h"
#include "util/number_format.h"
#include "util/statistics.h"
#include "util/svg.h"

namespace hl {

namespace {

const char* const kColumns[] = {"pair",
                                "home",
                                "current",
                                "i",
                                "j",
                                "x_m",
                                "y_m",
                                "method",
                                "status",
                                "kept",
                                "used",
                                "direction_deg",
                                "truth_deg",
                                "error_deg",
                                "heading_change_deg",
                                "compass_error_deg",
                                "method_ms",
                                "match_ms"};

std::optional<HomingStatus> statusFromString(const std::string& s) {
  for (HomingStatus st : {HomingStatus::Ok, HomingStatus::TooFewMatches, HomingStatus::Degenerate})
    if (toString(st) == s) return st;
  return std::nullopt;
}

std::string optionalFixed(const std::optional<double>& v, int decimals, double scale) {
  return v ? formatFixed(*v * scale, decimals) : std::string();
}

// Rows of one home and method, by pair. Throws std::invalid_argument when a (pair, method)
// appears twice (the same shard merged twice, say).
std::vector<const FieldRow*> rowsOf(const std::vector<FieldRow>& rows, const std::string& home,
                                    const std::string& method) {
  std::vector<const FieldRow*> out;
  for (const FieldRow& r : rows)
    if (r.home == home && r.method == method) out.push_back(&r);
  std::stable_sort(out.begin(), out.end(), [](const FieldRow* a, const FieldRow* b) { return a->pair < b->pair; });
  for (size_t k = 1; k < out.size(); ++k)
    if (out[k]->pair == out[k - 1]->pair)
      throw std::invalid_argument("field rows: pair " + std::to_string(out[k]->pair) + " (home " + home + ", method " +
                                  method + ") appears twice");
  return out;
}

const GridLayout& requireGrid(const Dataset& ds) {
  if (!ds.grid)
    throw DatasetError(ds.table.empty() ? ds.root : ds.table, 0, "layout",
                       "dataset has no grid layout (a vector field needs a grid database)");
  return *ds.grid;
}

Eigen::Vector2d homePosition(const Dataset& ds, const std::string& home) {
  const Snapshot* h = ds.find(home);
  if (!h || !h->ground_truth)
    throw std::invalid_argument("field rows: home '" + home + "' is not a snapshot with ground truth of dataset " +
                                ds.root.string());
  return {h->ground_truth->x, h->ground_truth->y};
}

nlohmann::json scaledOrNull(const std::optional<double>& v, double scale = 1.0) {
  return v ? nlohmann::json(*v * scale) : nlohmann::json(nullptr);
}

std::string cellText(const std::optional<double>& v, int decimals, double scale) {
  return v ? formatFixed(*v * scale, decimals) : "-";
}

}  // namespace

std::vector<FieldSummary> summarizeField(const std::vector<FieldRow>& rows, const Dataset& ds,
                                         const ReturnRatioOptions& rr) {
  if (std::string e = rr.check(); !e.empty()) throw std::invalid_argument("ReturnRatioOptions: " + e);
  // Sorted (stably) by pair, so that shard files concatenated in any order give the full
  // run's summaries in its order, with the sums taken in the same order.
  std::vector<const FieldRow*> sorted;
  for (const FieldRow& r : rows) sorted.push_back(&r);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const FieldRow* a, const FieldRow* b) { return a->pair < b->pair; });
  std::map<std::pair<std::string, std::string>, std::vector<const FieldRow*>> groups;
  std::vector<std::pair<std::string, std::string>> keys;  // order of first appearance
  for (const FieldRow* r : sorted) {
    auto [it, fresh] = groups.try_emplace({r->home, r->method});
    if (fresh) keys.push_back(it->first);
    if (!it->second.empty() && it->second.back()->pair == r->pair)
      throw std::invalid_argument("field rows: pair " + std::to_string(r->pair) + " (home " + r->home + ", method " +
                                  r->method + ") appears twice");
    it->second.push_back(r);
  }
  const GridLayout& grid = requireGrid(ds);
  std::vector<FieldSummary> out;
  for (const auto& key : keys) {
    const std::vector<const FieldRow*>& mine = groups[key];
    FieldSummary s;
    s.home = key.first;
    s.method = key.second;
    s.cells = static_cast<int>(mine.size());
    std::vector<double> errors, compass;
    double seconds = 0;
    for (const FieldRow* r : mine) {
      if (r->error) errors.push_back(*r->error);
      if (r->compass_error) compass.push_back(*r->compass_error);
      if (!r->direction) ++s.failed;
      seconds += r->method_seconds;
    }
    s.mean_method_seconds = seconds / static_cast<double>(mine.size());
    if (const auto sum = summarize(errors)) {
      s.aae_mean = sum->mean;
      s.aae_median = sum->median;
      s.aae_p90 = sum->p90;
    }
    if (const auto sum = summarize(compass)) {
      s.compass_mean = sum->mean;
      s.compass_median = sum->median;
    }
    const Catchment c = catchmentOf(grid, mine, homePosition(ds, s.home), rr, ds);
    s.return_ratio = c.ratio();
    s.catchment_cells = static_cast<int>(c.returned.size());
    s.catchment_m2 = c.area_m2;
    out.push_back(std::move(s));
  }
  return out;
}

VectorField fieldOf(const std::vector<FieldRow>& rows, const Dataset& ds, const std::string& home,
                    const std::string& method) {
  const GridLayout& g = requireGrid(ds);
  VectorField f = emptyField(g);
  for (const FieldRow* r : rowsOf(rows, home, method)) {
    requireInside(g, *r, ds);
    f.direction[f.index(r->cell.i, r->cell.j)] = r->direction;
  }
  return f;
}

std::string fieldRowsCsv(const std::vector<FieldRow>& rows) {
  std::string s;
  for (const char* c : kColumns) s += (s.empty() ? "" : ",") + std::string(c);
  s += "\n";
  const double deg = rad2deg(1.0);
  for (const FieldRow& r : rows) {
    s += std::to_string(r.pair) + "," + csvEscape(r.home) + "," + csvEscape(r.current) + "," +
         std::to_string(r.cell.i) + "," + std::to_string(r.cell.j) + "," + formatFixed(r.position.x(), 6) + "," +
         formatFixed(r.position.y(), 6) + "," + csvEscape(r.method) + "," + toString(r.status) + "," +
         std::to_string(r.kept) + "," + std::to_string(r.used) + "," + optionalFixed(r.direction, 6, deg) + "," +
         formatFixed(r.truth * deg, 6) + "," + optionalFixed(r.error, 6, deg) + "," +
         optionalFixed(r.heading_change, 6, deg) + "," + optionalFixed(r.compass_error, 6, deg) + "," +
         formatFixed(r.method_seconds * 1000.0, 3) + "," + formatFixed(r.match_seconds * 1000.0, 3) + "\n";
  }
  return s;
}

std::vector<FieldRow> parseFieldRowsCsv(const std::string& text, const std::string& file) {
  const CsvTable t = parseCsv(text, file);
  std::map<std::string, int> col;
  for (const char* c : kColumns) {
    col[c] = t.column(c);
    if (col[c] < 0) throw DatasetError(file, 1, c, "missing column (is this a field CSV?)");
  }
  const double rad = deg2rad(1.0);
  std::vector<FieldRow> rows;
  for (const CsvRow& row : t.rows) {
    auto required = [&](const char* c) {
      const auto v = csvOptionalInt(t, row, col[c], c);
      if (!v) throw DatasetError(file, row.line, c, "expected an integer, got an empty field");
      return *v;
    };
    auto text_of = [&](const char* c) {
      std::string s = csvText(row, col[c]);
      if (s.empty()) throw DatasetError(file, row.line, c, "expected text, got an empty field");
      return s;
    };
    FieldRow r;
    const auto pair = parseInteger(csvText(row, col["pair"]));
    if (!pair || *pair < 0)
      throw DatasetError(file, row.line, "pair", "expected a pair index >= 0, got '" + csvText(row, col["pair"]) + "'");
    r.pair = *pair;
    r.home = text_of("home");
    r.current = text_of("current");
    r.cell = {required("i"), required("j")};
    r.position = {csvNumber(t, row, col["x_m"], "x_m"), csvNumber(t, row, col["y_m"], "y_m")};
    r.method = text_of("method");
    const std::string status = csvText(row, col["status"]);
    const auto st = statusFromString(status);
    if (!st)
      throw DatasetError(file, row.line, "status", "expected ok, too-few-matches or degenerate, got '" + status + "'");
    r.status = *st;
    r.kept = required("kept");
    r.used = required("used");
    if (const auto d = csvOptionalNumber(t, row, col["direction_deg"], "direction_deg")) r.direction = *d * rad;
    r.truth = csvNumber(t, row, col["truth_deg"], "truth_deg") * rad;
    if (const auto e = csvOptionalNumber(t, row, col["error_deg"], "error_deg")) r.error = *e * rad;
    // A heading-only method (ridf) succeeds without a direction.
    bool heading_only = false;
    for (const auto& m : methodTable()) heading_only |= m.name == r.method && m.motion == MotionKind::HeadingOnly;
    const bool needs_direction = r.status == HomingStatus::Ok && !heading_only;
    if (r.direction.has_value() != needs_direction)
      throw DatasetError(file, row.line, "direction_deg",
                         "must be given exactly when the status is ok (and the method gives directions)");
    if (r.error.has_value() != r.direction.has_value())
      throw DatasetError(file, row.line, "error_deg", "must be given exactly when direction_deg is");
    if (const auto h = csvOptionalNumber(t, row, col["heading_change_deg"], "heading_change_deg"))
      r.heading_change = *h * rad;
    if (const auto e = csvOptionalNumber(t, row, col["compass_error_deg"], "compass_error_deg"))
      r.compass_error = *e * rad;
    if (r.compass_error.has_value() != r.heading_change.has_value())
      throw DatasetError(file, row.line, "compass_error_deg", "must be given exactly when heading_change_deg is");
    if (r.heading_change && r.status != HomingStatus::Ok)
      throw DatasetError(file, row.line, "heading_change_deg", "must be empty when the status is not ok");
    r.method_seconds = csvNumber(t, row, col["method_ms"], "method_ms") / 1000.0;
    r.match_seconds = csvNumber(t, row, col["match_ms"], "match_ms") / 1000.0;
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string fieldJson(const std::vector<FieldSummary>& sums, const Dataset& ds, const std::string& options_json) {
  nlohmann::json options;
  try {
    options = nlohmann::json::parse(options_json);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("fieldJson: options are not valid JSON: ") + e.what());
  }
  const double deg = rad2deg(1.0);
  nlohmann::json list = nlohmann::json::array();
  for (const FieldSummary& s : sums)
    list.push_back({{"home", s.home},
                    {"method", s.method},
                    {"cells", s.cells},
                    {"failed", s.failed},
                    {"aae_mean_deg", scaledOrNull(s.aae_mean, deg)},
                    {"aae_median_deg", scaledOrNull(s.aae_median, deg)},
                    {"aae_p90_deg", scaledOrNull(s.aae_p90, deg)},
                    {"compass_error_mean_deg", scaledOrNull(s.compass_mean, deg)},
                    {"compass_error_median_deg", scaledOrNull(s.compass_median, deg)},
                    {"return_ratio", scaledOrNull(s.return_ratio)},
                    {"catchment_cells", s.catchment_cells},
                    {"catchment_m2", s.catchment_m2},
                    {"mean_method_ms", s.mean_method_seconds * 1000.0}});
  const nlohmann::json j{{"program", std::string("hominglab-cli ") + kVersion},
                         {"dataset", ds.root.string()},
                         {"options", options},
                         {"summaries", list}};
  return j.dump(2) + "\n";
}

std::string fieldTable(const std::vector<FieldSummary>& sums, bool catchment, bool compass) {
  size_t home_w = 6, method_w = 8;
  for (const auto& s : sums) {
    home_w = std::max(home_w, s.home.size() + 2);
    method_w = std::max(method_w, s.method.size() + 2);
  }
  std::ostringstream o;
  o << std::left << std::setw(static_cast<int>(home_w)) << "home" << std::setw(static_cast<int>(method_w)) << "method"
    << std::right << std::setw(7) << "cells" << std::setw(8) << "failed" << std::setw(10) << "aae_deg" << std::setw(12)
    << "median_deg" << std::setw(9) << "p90_deg" << std::setw(14) << "return_ratio" << std::setw(11) << "method_ms";
  if (catchment) o << std::setw(17) << "catchment_cells" << std::setw(14) << "catchment_m2";
  if (compass) o << std::setw(13) << "compass_deg" << std::setw(20) << "compass_median_deg";
  o << "\n";
  const double deg = rad2deg(1.0);
  for (const auto& s : sums) {
    o << std::left << std::setw(static_cast<int>(home_w)) << s.home << std::setw(static_cast<int>(method_w)) << s.method
      << std::right << std::setw(7) << s.cells << std::setw(8) << s.failed << std::setw(10)
      << cellText(s.aae_mean, 1, deg) << std::setw(12) << cellText(s.aae_median, 1, deg) << std::setw(9)
      << cellText(s.aae_p90, 1, deg) << std::setw(14) << cellText(s.return_ratio, 3, 1.0) << std::setw(11)
      << formatFixed(s.mean_method_seconds * 1000.0, 2);
    if (catchment) o << std::setw(17) << s.catchment_cells << std::setw(14) << formatFixed(s.catchment_m2, 2);
    if (compass)
      o << std::setw(13) << cellText(s.compass_mean, 1, deg) << std::setw(20) << cellText(s.compass_median, 1, deg);
    o << "\n";
  }
  return o.str();
}

std::array<std::uint8_t, 3> errorColour(double error) {
  // Three anchors (ColorBrewer RdYlGn ends, a darker yellow that shows on white).
  static const double kAnchors[3][3] = {{26, 152, 80}, {230, 184, 0}, {215, 48, 39}};
  const double t = std::clamp(std::isfinite(error) ? error / kPi : 1.0, 0.0, 1.0) * 2.0;
  const int k = std::min(1, static_cast<int>(t));
  const double f = t - k;
  std::array<std::uint8_t, 3> c{};
  for (size_t ch = 0; ch < 3; ++ch)
    c[ch] = static_cast<std::uint8_t>(std::lround(kAnchors[k][ch] + f * (kAnchors[k + 1][ch] - kAnchors[k][ch])));
  return c;
}

std::string errorColourHex(double error) {
  static const char* kHex = "0123456789abcdef";
  std::string s = "#";
  for (std::uint8_t v : errorColour(error)) {
    s += kHex[v >> 4];
    s += kHex[v & 0xf];
  }
  return s;
}

FieldPlotLayout fieldPlotLayout(const std::vector<FieldRow>& rows, const Dataset& ds, const std::string& home,
                                const std::string& method, double cell_px, const ReturnRatioOptions& rr) {
  if (!(cell_px >= 4)) throw std::invalid_argument("field plot: cell_px must be >= 4");
  const GridLayout& g = requireGrid(ds);
  const std::vector<const FieldRow*> mine = rowsOf(rows, home, method);
  if (mine.empty())
    throw std::invalid_argument("field plot: no rows for home '" + home + "' and method '" + method + "'");
  std::vector<FieldRow> own;
  for (const FieldRow* r : mine) own.push_back(*r);
  FieldPlotLayout L;
  L.summary = summarizeField(own, ds, rr).front();
  const double deg = rad2deg(1.0);
  L.title = method + ", home " + home + ": AAE " + cellText(L.summary.aae_mean, 1, deg) + " deg (median " +
            cellText(L.summary.aae_median, 1, deg) + "), RR " + cellText(L.summary.return_ratio, 2, 1.0) +
            ", catchment " + formatShort(L.summary.catchment_m2, 3) + " m2";
  L.home = homePosition(ds, home);
  // The cells that have rows, not the declared grid: a plot costs what the rows span.
  L.first = L.last = mine.front()->cell;
  for (const FieldRow* r : mine) {
    L.first = {std::min(L.first.i, r->cell.i), std::min(L.first.j, r->cell.j)};
    L.last = {std::max(L.last.i, r->cell.i), std::max(L.last.j, r->cell.j)};
  }
  const Eigen::Vector2d half = 0.5 * g.spacing;
  L.area.extend(g.position(L.first) - half);
  L.area.extend(g.position(L.last) + half);
  L.area.extend(L.home - half);
  L.area.extend(L.home + half);
  const double spacing = std::min(g.spacing.x(), g.spacing.y());
  cell_px = std::min(cell_px, kMaxFieldPlotPx * spacing / L.area.sizes().maxCoeff());  // sparse cells far apart
  L.scale = cell_px / spacing;
  L.left = 48;
  L.top = 34;
  const double legend_w = 86, bottom = 40;
  L.legend_x = L.left + L.scale * L.area.sizes().x() + 16;
  L.width = L.legend_x + legend_w;
  L.height = L.top + L.scale * L.area.sizes().y() + bottom;
  L.arrow_px = 0.8 * cell_px;
  for (const GridCell& c : catchmentOf(g, mine, L.home, rr, ds).returned) {
    Eigen::AlignedBox2d box(L.px(g.position(c) - half));
    box.extend(L.px(g.position(c) + half));
    L.catchment.push_back(box);
  }
  for (const FieldRow* r : mine) {
    FieldArrow a;
    a.current = r->current;
    a.centre = L.px(g.position(r->cell));
    a.tail = a.tip = a.centre;
    a.direction = r->direction;
    a.error = r->error;
    if (r->direction) {
      const Eigen::Vector2d u(std::cos(*r->direction), -std::sin(*r->direction));  // y down
      a.tail = a.centre - 0.5 * L.arrow_px * u;
      a.tip = a.centre + 0.5 * L.arrow_px * u;
    }
    L.arrows.push_back(std::move(a));
  }
  return L;
}

std::string fieldQuiverSvg(const std::vector<FieldRow>& rows, const Dataset& ds, const std::string& home,
                           const std::string& method, const ReturnRatioOptions& rr) {
  const FieldPlotLayout L = fieldPlotLayout(rows, ds, home, method, 36.0, rr);
  SvgWriter svg(L.width, L.height);
  svg.rect(0, 0, L.width, L.height, fillStyle("#ffffff"));
  svg.text(L.legend_x / 2, 20, L.title, textStyle(13, SvgAnchor::Middle, true));
  // The grid's area and a tick per cell, the outer ones labelled in metres.
  const Eigen::Vector2d lo = L.px(L.area.min()), hi = L.px(L.area.max());
  svg.rect(lo.x(), hi.y(), hi.x() - lo.x(), lo.y() - hi.y(), strokeStyle("#000000", 1));
  const GridLayout& g = *ds.grid;
  for (int i = L.first.i; i <= L.last.i; ++i) {
    const double x = g.position({i, 0}).x();
    const Eigen::Vector2d p = L.px({x, L.area.min().y()});
    svg.line(p.x(), p.y(), p.x(), p.y() + 4, strokeStyle("#000000"));
    if (i == L.first.i || i == L.last.i)
      svg.text(p.x(), p.y() + 16, formatShort(x, 2), textStyle(10, SvgAnchor::Middle));
  }
  for (int j = L.first.j; j <= L.last.j; ++j) {
    const double y = g.position({0, j}).y();
    const Eigen::Vector2d p = L.px({L.area.min().x(), y});
    svg.line(p.x() - 4, p.y(), p.x(), p.y(), strokeStyle("#000000"));
    if (j == L.first.j || j == L.last.j)
      svg.text(p.x() - 6, p.y() + 4, formatShort(y, 2), textStyle(10, SvgAnchor::End));
  }
  svg.text((lo.x() + hi.x()) / 2, L.height - 8, "x, y in m; arrow: homing direction, colour: its error",
           textStyle(10, SvgAnchor::Middle));

  for (const Eigen::AlignedBox2d& b : L.catchment)  // the catchment area, under the arrows
    svg.rect(b.min().x(), b.min().y(), b.sizes().x(), b.sizes().y(), fillStyle("#e3f4dc"));
  for (const FieldArrow& a : L.arrows) {
    if (!a.direction) {
      svg.circle(a.centre.x(), a.centre.y(), 2.0, fillStyle("#999999"));
      continue;
    }
    const std::string colour = errorColourHex(a.error.value_or(kPi));
    const Eigen::Vector2d u = (a.tip - a.tail).normalized(), n(-u.y(), u.x());
    const double head = 0.3 * L.arrow_px;
    const Eigen::Vector2d base = a.tip - head * u;
    svg.line(a.tail.x(), a.tail.y(), base.x(), base.y(), strokeStyle(colour, 1.6));
    svg.polygon({a.tip, base + 0.45 * head * n, base - 0.45 * head * n}, fillStyle(colour));
  }
  // Home last, so that it stays visible: a ring with a dot.
  const Eigen::Vector2d h = L.px(L.home);
  svg.circle(h.x(), h.y(), 7, strokeStyle("#000000", 2));
  svg.circle(h.x(), h.y(), 2, fillStyle("#000000"));

  // Colour legend, 0 degrees at the top.
  const double bx = L.legend_x + 4, by = L.top + 16, bw = 14, bh = std::max(60.0, L.height - L.top - 80);
  const int steps = 36;
  for (int k = 0; k < steps; ++k)
    svg.rect(bx, by + k * bh / steps, bw, bh / steps + 0.5, fillStyle(errorColourHex((k + 0.5) / steps * kPi)));
  svg.rect(bx, by, bw, bh, strokeStyle("#000000", 0.8));
  for (int d : {0, 90, 180}) svg.text(bx + bw + 4, by + bh * d / 180.0 + 4, std::to_string(d), textStyle(10));
  svg.text(bx - 4, by - 6, "error, deg", textStyle(10));
  return svg.str();
}

}  // namespace hl
