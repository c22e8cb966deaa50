#include "eval/plots.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "util/number_format.h"

namespace hl {

namespace {

constexpr double kMarginLeft = 62, kMarginRight = 128, kMarginTop = 30, kMarginBottom = 46;

// About `target` round tick values (1, 2 or 5 times a power of ten) covering [lo, hi].
std::vector<double> niceTicks(double lo, double hi, int target) {
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double step = (norm < 1.5 ? 1.0 : norm < 3.0 ? 2.0 : norm < 7.0 ? 5.0 : 10.0) * mag;
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    t.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return t;
}

std::string tickLabel(double v, const std::vector<double>& ticks) {
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 6);
  return formatFixed(v, decimals);
}

void checkSeries(const PlotSeries& s) {
  if (s.x.size() != s.y.size() || (!s.error.empty() && s.error.size() != s.y.size()))
    throw std::invalid_argument("LinePlot: series '" + s.name + "' has x, y and error of different sizes");
  for (const auto* v : {&s.x, &s.y, &s.error})
    for (double d : *v)
      if (!std::isfinite(d)) throw std::invalid_argument("LinePlot: series '" + s.name + "' has a non-finite value");
}

}  // namespace

std::string seriesColour(size_t k) {
  static const std::array<const char*, 8> kPalette = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                                      "#9467bd", "#8c564b", "#e377c2", "#17becf"};
  return kPalette[k % kPalette.size()];
}

void drawLinePlot(SvgWriter& svg, const LinePlot& p, double x, double y, double w, double h) {
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
  bool any = false;
  for (const auto& s : p.series) {
    checkSeries(s);
    for (size_t k = 0; k < s.x.size(); ++k) {
      const double e = s.error.empty() ? 0.0 : std::abs(s.error[k]);
      if (!any) {
        x_lo = x_hi = s.x[k];
        y_lo = s.y[k] - e;
        y_hi = s.y[k] + e;
        any = true;
      }
      x_lo = std::min(x_lo, s.x[k]);
      x_hi = std::max(x_hi, s.x[k]);
      y_lo = std::min(y_lo, s.y[k] - e);
      y_hi = std::max(y_hi, s.y[k] + e);
    }
  }
  if (!any) {
    x_hi = 1;
    y_hi = 1;
  }
  bool all_positive = true;
  for (const auto& s : p.series)
    for (double v : s.y) all_positive = all_positive && v >= 0;
  if (all_positive) y_lo = 0;  // error bars below zero are clipped at the axis
  y_hi += 0.05 * (y_hi - y_lo);
  if (p.y_min) y_lo = *p.y_min;
  if (p.y_max) y_hi = *p.y_max;
  if (!(x_hi > x_lo)) {
    x_lo -= 1;
    x_hi += 1;
  }
  if (!(y_hi > y_lo)) y_hi = y_lo + 1;

  const double px0 = x + kMarginLeft, px1 = x + w - kMarginRight, py0 = y + kMarginTop, py1 = y + h - kMarginBottom;
  auto sx = [&](double v) { return px0 + (v - x_lo) / (x_hi - x_lo) * (px1 - px0); };
  auto sy = [&](double v) { return py1 - (std::clamp(v, y_lo, y_hi) - y_lo) / (y_hi - y_lo) * (py1 - py0); };

  svg.rect(x, y, w, h, fillStyle("#ffffff"));
  svg.text(x + w / 2, y + 18, p.title, textStyle(14, SvgAnchor::Middle, true));
  const auto yt = niceTicks(y_lo, y_hi, 5), xt = niceTicks(x_lo, x_hi, 6);
  for (double t : yt) {
    svg.line(px0, sy(t), px1, sy(t), strokeStyle("#dddddd", 1));
    svg.text(px0 - 6, sy(t) + 4, tickLabel(t, yt), textStyle(11, SvgAnchor::End));
  }
  for (double t : xt) {
    svg.line(sx(t), py1, sx(t), py1 + 5, strokeStyle("#000000", 1));
    svg.text(sx(t), py1 + 18, tickLabel(t, xt), textStyle(11, SvgAnchor::Middle));
  }
  svg.rect(px0, py0, px1 - px0, py1 - py0, strokeStyle("#000000", 1));
  svg.text((px0 + px1) / 2, y + h - 8, p.x_label, textStyle(12, SvgAnchor::Middle));
  svg.text(x + 16, (py0 + py1) / 2, p.y_label, textStyle(12, SvgAnchor::Middle, false, -90));

  for (size_t k = 0; k < p.series.size(); ++k) {
    const auto& s = p.series[k];
    const std::string c = seriesColour(k);
    std::vector<Eigen::Vector2d> pts;
    for (size_t i = 0; i < s.x.size(); ++i) pts.emplace_back(sx(s.x[i]), sy(s.y[i]));
    svg.polyline(pts, strokeStyle(c, 1.8));
    for (size_t i = 0; i < pts.size(); ++i) {
      if (!s.error.empty() && s.error[i] != 0.0) {
        // Offset each series a little so that the bars of equal points stay visible.
        const double off = (static_cast<double>(k) - 0.5 * static_cast<double>(p.series.size() - 1)) * 2.0;
        const double bx = pts[i].x() + off, lo = sy(s.y[i] - std::abs(s.error[i])),
                     hi = sy(s.y[i] + std::abs(s.error[i]));
        svg.line(bx, lo, bx, hi, strokeStyle(c, 1, 0.7));
        svg.line(bx - 3, lo, bx + 3, lo, strokeStyle(c, 1, 0.7));
        svg.line(bx - 3, hi, bx + 3, hi, strokeStyle(c, 1, 0.7));
      }
      svg.circle(pts[i].x(), pts[i].y(), 2.8, fillStyle(c));
    }
    const double ly = py0 + 14 + 18 * static_cast<double>(k);
    svg.line(px1 + 10, ly - 4, px1 + 30, ly - 4, strokeStyle(c, 2));
    svg.text(px1 + 35, ly, s.name, textStyle(11));
  }
}

std::string linePlotsSvg(const std::vector<LinePlot>& panels, int columns, double panel_w, double panel_h) {
  if (panels.empty()) throw std::invalid_argument("linePlotsSvg: no panels");
  if (columns < 1) throw std::invalid_argument("linePlotsSvg: columns must be >= 1");
  const int n = static_cast<int>(panels.size()), cols = std::min(columns, n), rows = (n + cols - 1) / cols;
  SvgWriter svg(cols * panel_w, rows * panel_h);
  for (int k = 0; k < n; ++k)
    drawLinePlot(svg, panels[static_cast<size_t>(k)], (k % cols) * panel_w, (k / cols) * panel_h, panel_w, panel_h);
  return svg.str();
}

void drawQuiverPlot(SvgWriter& svg, const QuiverPlot& q, double x, double y, double w, double h) {
  if (q.stride < 1) throw std::invalid_argument("QuiverPlot: stride must be >= 1");
  if (!q.marked.empty() && q.marked.size() != q.points.size())
    throw std::invalid_argument("QuiverPlot: marked must be empty or one flag per point");
  Eigen::AlignedBox2d box;
  if (q.extent) {
    box = *q.extent;
  } else {
    if (q.field) {
      const auto& g = q.field->grid;
      box.extend(g.origin);
      box.extend(g.position({g.nx - 1, g.ny - 1}));
    }
    for (const auto& p : q.points) box.extend(p);
    if (q.home) box.extend(*q.home);
    if (box.isEmpty()) box = Eigen::AlignedBox2d(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
  }
  const double margin = 0.04 * std::max(box.sizes().x(), box.sizes().y()) + 1e-9;
  box.extend(box.min() - Eigen::Vector2d(margin, margin));
  box.extend(box.max() + Eigen::Vector2d(margin, margin));
  const double top = 30, bottom = 34, side = 40;
  const double scale = std::min((w - 2 * side) / box.sizes().x(), (h - top - bottom) / box.sizes().y());
  const double ox = x + w / 2 - scale * box.center().x(),
               oy = y + top + (h - top - bottom) / 2 + scale * box.center().y();
  auto px = [&](const Eigen::Vector2d& p) { return Eigen::Vector2d(ox + scale * p.x(), oy - scale * p.y()); };

  svg.rect(x, y, w, h, fillStyle("#ffffff"));
  svg.text(x + w / 2, y + 18, q.title, textStyle(14, SvgAnchor::Middle, true));
  const Eigen::Vector2d a = px({box.min().x(), box.max().y()}), b = px({box.max().x(), box.min().y()});
  svg.rect(a.x(), a.y(), b.x() - a.x(), b.y() - a.y(), strokeStyle("#000000", 1));
  const auto xt = niceTicks(box.min().x(), box.max().x(), 5), yt = niceTicks(box.min().y(), box.max().y(), 5);
  for (double t : xt) {
    const Eigen::Vector2d p = px({t, box.min().y()});
    svg.line(p.x(), p.y(), p.x(), p.y() + 4, strokeStyle("#000000"));
    svg.text(p.x(), p.y() + 16, tickLabel(t, xt) + (t == xt.back() ? " m" : ""), textStyle(10, SvgAnchor::Middle));
  }
  for (double t : yt) {
    const Eigen::Vector2d p = px({box.min().x(), t});
    svg.line(p.x() - 4, p.y(), p.x(), p.y(), strokeStyle("#000000"));
    svg.text(p.x() - 6, p.y() + 4, tickLabel(t, yt), textStyle(10, SvgAnchor::End));
  }

  if (q.field) {
    const auto& g = q.field->grid;
    const double len = 0.8 * q.stride * std::min(g.spacing.x(), g.spacing.y()) * scale;  // px
    for (int j = 0; j < g.ny; j += q.stride)
      for (int i = 0; i < g.nx; i += q.stride) {
        const Eigen::Vector2d c = px(g.position({i, j}));
        const auto& d = q.field->at(i, j);
        if (!d) {
          svg.circle(c.x(), c.y(), 1.0, fillStyle("#999999"));
          continue;
        }
        const Eigen::Vector2d u(std::cos(*d), -std::sin(*d));  // y down on screen
        const Eigen::Vector2d tail = c - 0.5 * len * u, tip = c + 0.5 * len * u, n(-u.y(), u.x());
        svg.line(tail.x(), tail.y(), tip.x(), tip.y(), strokeStyle("#1f4e9c", 0.8));
        const double head = std::max(1.5, 0.3 * len);
        svg.polygon({tip, tip - head * u + 0.4 * head * n, tip - head * u - 0.4 * head * n}, fillStyle("#1f4e9c"));
      }
  }
  for (size_t k = 0; k < q.points.size(); ++k) {
    const Eigen::Vector2d p = px(q.points[k]);
    if (!q.marked.empty() && q.marked[k]) {
      svg.rect(p.x() - 3.5, p.y() - 3.5, 7, 7, strokeStyle("#d62728", 1.5));
    } else {
      svg.line(p.x() - 3.5, p.y() - 3.5, p.x() + 3.5, p.y() + 3.5, strokeStyle("#000000", 1.5));
      svg.line(p.x() - 3.5, p.y() + 3.5, p.x() + 3.5, p.y() - 3.5, strokeStyle("#000000", 1.5));
    }
  }
  if (q.area) {
    const Eigen::Vector2d lo = px({q.area->min().x(), q.area->max().y()}),
                          hi = px({q.area->max().x(), q.area->min().y()});
    SvgStyle dashed = strokeStyle("#888888");
    dashed.dash = "4 3";
    svg.rect(lo.x(), lo.y(), hi.x() - lo.x(), hi.y() - lo.y(), dashed);
  }
  if (q.home) {
    const Eigen::Vector2d p = px(*q.home);
    svg.circle(p.x(), p.y(), 6, strokeStyle("#2ca02c", 2));
  }
}

std::string quiverPlotsSvg(const std::vector<QuiverPlot>& panels, int columns, double panel_px) {
  if (panels.empty()) throw std::invalid_argument("quiverPlotsSvg: no panels");
  if (columns < 1) throw std::invalid_argument("quiverPlotsSvg: columns must be >= 1");
  const int n = static_cast<int>(panels.size()), cols = std::min(columns, n), rows = (n + cols - 1) / cols;
  SvgWriter svg(cols * panel_px, rows * panel_px);
  for (int k = 0; k < n; ++k)
    drawQuiverPlot(svg, panels[static_cast<size_t>(k)], (k % cols) * panel_px, (k / cols) * panel_px, panel_px,
                   panel_px);
  return svg.str();
}

}  // namespace hl
