#include "widgets/map_painter.h"

#include <algorithm>
#include <cmath>

#include <QLinearGradient>
#include <QPaintEngine>
#include <QPainterPath>
#include <QPolygonF>

#include "eval/field_report.h"
#include "geometry/angles.h"
#include "nav/sonar_histogram.h"

namespace hl {

namespace {

const QColor kHomeColour{0, 0, 0};
const QColor kCurrentRobotColour{255, 127, 14};
const QColor kRunHomeColour{44, 160, 44};
const QColor kMapWallColour{150, 150, 150};
const QColor kGridFrameColour{225, 225, 225};
const QColor kSonarEchoColour{230, 130, 40};
const QColor kHistogramColour{214, 39, 40, 90};
const QColor kValleyColour{44, 160, 44, 160};

constexpr double kSnapshotRadius = 3.0;   // px
constexpr double kRobotRadius = 7.0;      // px
constexpr double kHistogramInner = 22.0;  // px, radius of the histogram's zero ring
constexpr double kHistogramDepth = 50.0;  // px, bar length of h = D0

QPointF screenAt(const MapTransform& t, double x, double y) { return t.toScreen(Eigen::Vector2d(x, y)); }

// Screen direction of a world angle (y up in the world, down on the screen).
QPointF screenDirection(double angle) { return {std::cos(angle), -std::sin(angle)}; }

// The map's natural length unit: the smaller grid spacing, else a twelfth of the extent.
double unitLength(const MapScene& scene) {
  if (scene.dataset && scene.dataset->grid) {
    const Eigen::Vector2d s = scene.dataset->grid->spacing;
    return std::min(std::abs(s.x()), std::abs(s.y()));
  }
  const Eigen::Vector2d size = mapExtent(scene).sizes();
  return std::max(size.x(), size.y()) / 12.0;
}

// A line with a filled triangular head at `tip`, `head` px long.
void drawArrow(QPainter& p, const QPointF& tail, const QPointF& tip, const QColor& colour, double width, double head,
               bool dashed = false) {
  const QPointF d = tip - tail;
  const double len = std::hypot(d.x(), d.y());
  if (len < 1e-9) return;
  const QPointF u = d / len, n(-u.y(), u.x());
  head = std::min(head, len);
  const QPointF base = tip - head * u;
  QPen pen(colour, width, dashed ? Qt::DashLine : Qt::SolidLine, Qt::FlatCap);
  p.setPen(pen);
  p.drawLine(tail, base);
  p.setPen(Qt::NoPen);
  p.setBrush(colour);
  const QPointF head_pts[3] = {tip, base + 0.45 * head * n, base - 0.45 * head * n};
  p.drawPolygon(head_pts, 3);
}

void drawCross(QPainter& p, const QPointF& c, double r, const QColor& colour, double width) {
  p.setPen(QPen(colour, width));
  p.drawLine(c + QPointF(-r, -r), c + QPointF(r, r));
  p.drawLine(c + QPointF(-r, r), c + QPointF(r, -r));
}

// A disc with a heading tick: the robot.
void drawRobot(QPainter& p, const QPointF& c, double heading, const QColor& fill) {
  p.setPen(QPen(Qt::black, 1.5));
  p.setBrush(fill);
  p.drawEllipse(c, kRobotRadius, kRobotRadius);
  p.drawLine(c, c + (kRobotRadius + 5) * screenDirection(heading));
}

void drawHome(QPainter& p, const QPointF& c) {
  p.setPen(QPen(kHomeColour, 2));
  p.setBrush(Qt::NoBrush);
  p.drawEllipse(c, 8.0, 8.0);
  p.setPen(Qt::NoPen);
  p.setBrush(kHomeColour);
  p.drawEllipse(c, 2.0, 2.0);
}

void drawField(QPainter& p, const MapScene& scene, const MapTransform& t) {
  // The CLI's proportions (fieldPlotLayout): arrow 0.8 spacing, head 0.3 of the arrow.
  const double arrow_px = 0.8 * unitLength(scene) * t.scale;
  for (const FieldRow& r : scene.field) {
    const QPointF c = screenAt(t, r.position.x(), r.position.y());
    if (!r.direction) {
      drawCross(p, c, 3.0, kMapFailedColour, 1.5);
      continue;
    }
    const QPointF u = screenDirection(*r.direction);
    drawArrow(p, c - 0.5 * arrow_px * u, c + 0.5 * arrow_px * u, mapErrorColour(r.error.value_or(kPi)),
              std::clamp(arrow_px / 20.0, 1.0, 2.5), 0.3 * arrow_px);
  }
}

void drawSnapshots(QPainter& p, const MapScene& scene, const MapTransform& t) {
  if (!scene.dataset || !scene.show_dataset) return;
  p.setPen(Qt::NoPen);
  p.setBrush(kMapSnapshotColour);
  for (int k = 0; k < static_cast<int>(scene.dataset->snapshots.size()); ++k) {
    if (!snapshotDrawn(scene, k)) continue;
    const Pose& g = *scene.dataset->snapshots[static_cast<size_t>(k)].ground_truth;
    p.drawEllipse(screenAt(t, g.x, g.y), kSnapshotRadius, kSnapshotRadius);
  }
}

void drawTrack(QPainter& p, const PlaybackRun& run, const MapTransform& t) {
  // Points closer than two pixels (Manhattan) to the last one kept change nothing visible but cost the
  // antialiased stroker a lot on long runs, so they are left out (the last point is kept).
  QPolygonF line;
  line.reserve(static_cast<qsizetype>(run.path.size()));
  for (size_t k = 0; k < run.path.size(); ++k) {
    const QPointF q = screenAt(t, run.path[k].x, run.path[k].y);
    if (!line.isEmpty() && k + 1 < run.path.size() && (q - line.back()).manhattanLength() < 2.0) continue;
    line << q;
  }
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(kMapTrackColour, 1.6, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  // On raster devices, separate segments: the antialiased stroker's cost for one long
  // self-crossing polyline grows much faster than for its segments (round caps make the
  // joins); 10000 points of a dense spiral paint in about 10 ms instead of 70. Vector exports
  // keep one polyline element.
  if (p.paintEngine() && p.paintEngine()->type() == QPaintEngine::Raster) {
    QVector<QLineF> segments;
    segments.reserve(line.size());
    for (qsizetype k = 1; k < line.size(); ++k) segments.push_back(QLineF(line[k - 1], line[k]));
    p.drawLines(segments);
  } else if (line.size() >= 2) {
    p.drawPolyline(line);
  }
  p.setPen(Qt::NoPen);
  p.setBrush(kMapTrackColour);
  for (const PlaybackStep& s : run.steps) p.drawEllipse(screenAt(t, s.pose.x, s.pose.y), 2.5, 2.5);
  // The move after step i ended where it hit: the next view, or the run's end (as trackSvg).
  for (size_t i = 0; i < run.steps.size(); ++i) {
    if (!run.steps[i].collided) continue;
    const Pose& at = i + 1 < run.steps.size() ? run.steps[i + 1].pose : run.final_pose;
    drawCross(p, screenAt(t, at.x, at.y), 5.0, kMapCollisionColour, 2.0);
  }
  const QPointF s = screenAt(t, run.start.x, run.start.y);
  p.setPen(QPen(kMapTrackColour, 1.8));
  p.setBrush(Qt::NoBrush);
  p.drawRect(QRectF(s - QPointF(4.5, 4.5), QSizeF(9, 9)));
  p.setPen(QPen(kRunHomeColour, 2.2));
  p.drawEllipse(screenAt(t, run.home.x, run.home.y), 7.0, 7.0);
}

// Qt arc angles: 1/16 degree, counter-clockwise on the screen, which is CCW in the world too.
int arcAngle(double rad) { return static_cast<int>(std::lround(rad2deg(rad) * 16.0)); }

// The sonar around the robot at `c`: echoes as arcs at their range (world scale), the polar
// histogram as bars outside a ring, free valleys green on the ring, the travel heading.
void drawSonar(QPainter& p, const MapScene& scene, const PlaybackStep& step, const QPointF& c, const MapTransform& t) {
  const double heading = step.pose.heading;
  const SonarConfig& cfg = scene.sonar;
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(kSonarEchoColour, 1.5));
  for (size_t k = 0; k < cfg.angles.size(); ++k) {
    const double r = (*step.sonar)[k];
    if (!std::isfinite(r) || r <= 0 || r >= cfg.max_range) continue;
    const double rp = r * t.scale;
    const double a = heading + cfg.angles[k] - cfg.half_beam;
    p.drawArc(QRectF(c - QPointF(rp, rp), QSizeF(2 * rp, 2 * rp)), arcAngle(a), arcAngle(2 * cfg.half_beam));
  }
  const SonarHistogramOptions options;
  const SonarHistogram h(cfg, *step.sonar, options);
  QPainterPath bars;
  bars.setFillRule(Qt::OddEvenFill);
  QPolygonF outer;
  outer.reserve(SonarHistogram::kBins + 1);
  for (int b = 0; b < SonarHistogram::kBins; ++b) {
    const double r = kHistogramInner + kHistogramDepth * std::clamp(h.at(b) / options.d0, 0.0, 1.0);
    outer << c + r * screenDirection(heading + SonarHistogram::binAngle(b));
  }
  outer << outer.front();
  bars.addPolygon(outer);
  bars.addEllipse(c, kHistogramInner, kHistogramInner);
  p.setPen(Qt::NoPen);
  p.setBrush(kHistogramColour);
  p.drawPath(bars);
  const QRectF ring(c - QPointF(kHistogramInner, kHistogramInner), QSizeF(2 * kHistogramInner, 2 * kHistogramInner));
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(QColor(120, 120, 120), 1.0));
  p.drawEllipse(ring);
  p.setPen(QPen(kValleyColour, 3.0, Qt::SolidLine, Qt::FlatCap));
  for (const SonarValley& v : h.valleys()) {
    const double width = std::min(kTwoPi, v.width_bins * kTwoPi / SonarHistogram::kBins);
    p.drawArc(ring, arcAngle(heading + v.start() - 0.5 * kTwoPi / SonarHistogram::kBins), arcAngle(width));
  }
  if (step.travel) {
    const QPointF u = screenDirection(heading + *step.travel);
    drawArrow(p, c, c + (kHistogramInner + kHistogramDepth + 10) * u, kMapTravelColour, 2.5, 10);
  }
}

void drawCursor(QPainter& p, const MapScene& scene, const MapTransform& t, double vector_px) {
  if (!scene.run || scene.cursor < 0 || scene.cursor >= static_cast<int>(scene.run->steps.size())) return;
  const PlaybackStep& step = scene.run->steps[static_cast<size_t>(scene.cursor)];
  const QPointF c = screenAt(t, step.pose.x, step.pose.y);
  if (step.sonar) drawSonar(p, scene, step, c, t);
  if (step.vector.ok())
    drawArrow(p, c, c + vector_px * screenDirection(step.pose.heading + step.vector.direction),
              kMapTrackColour.darker(140), 2.2, 10);
  drawRobot(p, c, step.pose.heading, kMapCursorColour);
}

void drawVectorLegend(QPainter& p, const std::vector<MapVector>& vectors, const QRectF& target) {
  const QFontMetricsF fm(p.font(), p.device());
  double text_w = 0;
  for (const MapVector& v : vectors) text_w = std::max(text_w, fm.horizontalAdvance(v.label));
  const double line_h = fm.height() + 2, box_w = 34 + text_w, box_h = line_h * static_cast<double>(vectors.size()) + 6;
  const QRectF box(target.left() + 8, target.top() + 8, box_w, box_h);
  p.setPen(QPen(QColor(180, 180, 180), 1));
  p.setBrush(QColor(255, 255, 255, 220));
  p.drawRect(box);
  for (size_t k = 0; k < vectors.size(); ++k) {
    const double y = box.top() + 3 + line_h * (static_cast<double>(k) + 0.5);
    p.setPen(QPen(vectors[k].colour, 2.2, vectors[k].truth ? Qt::DashLine : Qt::SolidLine, Qt::FlatCap));
    p.drawLine(QPointF(box.left() + 6, y), QPointF(box.left() + 26, y));
    p.setPen(Qt::black);
    p.drawText(QPointF(box.left() + 30, y + fm.ascent() / 2 - 1), vectors[k].label);
  }
}

// 1, 2 or 5 times a power of ten, close to `length`.
double niceLength(double length) {
  const double e = std::pow(10.0, std::floor(std::log10(length)));
  for (const double m : {1.0, 2.0, 5.0})
    if (m * e >= 0.7 * length) return m * e;
  return 10.0 * e;
}

void drawScaleBar(QPainter& p, const QRectF& target, double scale) {
  const double metres = niceLength(0.15 * target.width() / scale);
  const double len = metres * scale, x = target.left() + 12, y = target.bottom() - 12;
  p.setPen(QPen(Qt::black, 2, Qt::SolidLine, Qt::FlatCap));
  p.drawLine(QPointF(x, y), QPointF(x + len, y));
  p.drawLine(QPointF(x, y - 4), QPointF(x, y + 1));
  p.drawLine(QPointF(x + len, y - 4), QPointF(x + len, y + 1));
  p.drawText(QPointF(x + len + 6, y + 4), QString::number(metres, 'g', 3) + " m");
}

// errorColour is piecewise linear through three anchors, so three gradient stops are exact.
void drawErrorLegend(QPainter& p, const QRectF& target) {
  const QFontMetricsF fm(p.font(), p.device());
  const double bw = 12, bh = std::clamp(target.height() / 3.0, 40.0, 150.0);
  const double bx = target.right() - 12 - bw - fm.horizontalAdvance("180"), by = target.top() + 16 + fm.height();
  QLinearGradient g(QPointF(0, by), QPointF(0, by + bh));
  for (const double f : {0.0, 0.5, 1.0}) g.setColorAt(f, mapErrorColour(f * kPi));
  p.setPen(QPen(Qt::black, 0.8));
  p.setBrush(g);
  p.drawRect(QRectF(bx, by, bw, bh));
  for (const int d : {0, 90, 180})
    p.drawText(QPointF(bx + bw + 3, by + bh * d / 180.0 + fm.ascent() / 2 - 1), QString::number(d));
  const QString label = QStringLiteral("error, deg");
  // Right-aligned by Qt itself, so that the label stays inside whatever the device's metrics.
  p.drawText(QRectF(target.left(), by - 4 - fm.height(), target.width() - 6, fm.height()),
             Qt::AlignRight | Qt::AlignBottom, label);
}

}  // namespace

QPointF MapTransform::toScreen(const Eigen::Vector2d& world) const {
  return {anchor.x() + scale * (world.x() - origin.x()), anchor.y() + scale * (origin.y() - world.y())};
}

Eigen::Vector2d MapTransform::toWorld(const QPointF& screen) const {
  return {origin.x() + (screen.x() - anchor.x()) / scale, origin.y() - (screen.y() - anchor.y()) / scale};
}

MapTransform MapTransform::zoomedAround(const QPointF& screen, double factor) const {
  return {toWorld(screen), screen, scale * factor};
}

MapTransform MapTransform::panned(const QPointF& delta) const { return {origin, anchor + delta, scale}; }

MapTransform MapTransform::refitted(const QRectF& from, const QRectF& to) const {
  if (from.isEmpty()) return *this;
  const double f = std::min(to.width() / from.width(), to.height() / from.height());
  return {origin, to.center() + f * (anchor - from.center()), scale * f};
}

Eigen::AlignedBox2d mapExtent(const MapScene& scene) {
  Eigen::AlignedBox2d box;
  if (const Dataset* ds = scene.show_dataset ? scene.dataset.get() : nullptr) {
    for (const Snapshot& s : ds->snapshots)
      if (s.ground_truth) box.extend(Eigen::Vector2d(s.ground_truth->x, s.ground_truth->y));
    if (ds->grid && ds->grid->nx > 0 && ds->grid->ny > 0) {
      const Eigen::Vector2d half = 0.5 * ds->grid->spacing.cwiseAbs();
      box.extend(ds->grid->origin - half);
      box.extend(ds->grid->position({ds->grid->nx - 1, ds->grid->ny - 1}) + half);
    }
  }
  for (const FieldRow& r : scene.field) box.extend(r.position);
  if (scene.run) {
    for (const Pose& p : scene.run->path) box.extend(Eigen::Vector2d(p.x, p.y));
    for (const PlaybackStep& s : scene.run->steps) box.extend(Eigen::Vector2d(s.pose.x, s.pose.y));
    for (const Pose* p : {&scene.run->home, &scene.run->start}) box.extend(Eigen::Vector2d(p->x, p->y));
  }
  for (const MapSegment& s : scene.run_map) {
    box.extend(s.a);
    box.extend(s.b);
  }
  if (box.isEmpty()) return {Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1)};
  // A single point or a line still needs an area to fit.
  const double pad = box.sizes().maxCoeff() < 1e-6 ? 1.0 : 0.0;
  box.extend(box.min() - Eigen::Vector2d(pad, pad));
  box.extend(box.max() + Eigen::Vector2d(pad, pad));
  return box;
}

MapTransform mapTransform(const MapScene& scene, const QRectF& target) {
  const Eigen::AlignedBox2d box = mapExtent(scene);
  const double margin = 24.0 + 0.04 * std::min(target.width(), target.height());
  const double w = std::max(1.0, target.width() - 2 * margin), h = std::max(1.0, target.height() - 2 * margin);
  const Eigen::Vector2d size = box.sizes().cwiseMax(1e-9);
  MapTransform t;
  t.origin = box.center();
  t.anchor = target.center();
  t.scale = std::min(w / size.x(), h / size.y());
  return t;
}

void paintMap(QPainter& painter, const MapScene& scene, const QRectF& target) {
  paintMap(painter, scene, target, mapTransform(scene, target));
}

void paintMap(QPainter& p, const MapScene& scene, const QRectF& target, const MapTransform& t) {
  p.save();
  p.setClipRect(target);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(target, Qt::white);
  const double unit = unitLength(scene);
  // Vectors are "unit length": 1.6 grid spacings, but never shorter than 36 px.
  const double vector_px = std::max(1.6 * unit * t.scale, 36.0);

  const Dataset* ds = scene.show_dataset ? scene.dataset.get() : nullptr;
  if (ds && ds->grid) {
    const GridLayout& g = *ds->grid;
    const Eigen::Vector2d half = 0.5 * g.spacing.cwiseAbs();
    p.setPen(QPen(kGridFrameColour, 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(QRectF(t.toScreen(g.origin - half), t.toScreen(g.position({g.nx - 1, g.ny - 1}) + half)).normalized());
  }
  p.setPen(QPen(kMapWallColour, 1.5));
  for (const MapSegment& s : scene.run_map) p.drawLine(t.toScreen(s.a), t.toScreen(s.b));

  drawSnapshots(p, scene, t);
  drawField(p, scene, t);
  if (scene.run) drawTrack(p, *scene.run, t);

  auto pose = [&](int k) -> const Pose* {
    if (!ds || k < 0 || k >= static_cast<int>(ds->snapshots.size())) return nullptr;
    const auto& g = ds->snapshots[static_cast<size_t>(k)].ground_truth;
    return g ? &*g : nullptr;
  };
  if (const Pose* h = pose(scene.home)) drawHome(p, screenAt(t, h->x, h->y));
  if (const Pose* c = pose(scene.current)) {
    const QPointF at = screenAt(t, c->x, c->y);
    for (const MapVector& v : scene.vectors)
      drawArrow(p, at, at + vector_px * screenDirection(v.direction), v.colour, 2.2, 10, v.truth);
    drawRobot(p, at, c->heading, kCurrentRobotColour);
  }
  drawCursor(p, scene, t, vector_px);

  // Overlays in screen space.
  p.setPen(Qt::black);
  if (!scene.vectors.empty() && pose(scene.current)) drawVectorLegend(p, scene.vectors, target);
  if (!scene.field.empty()) {
    drawErrorLegend(p, target);
    if (!scene.field_title.isEmpty()) {
      const QFont plain = p.font();
      QFont bold = plain;
      bold.setBold(true);
      p.setFont(bold);
      p.setPen(Qt::black);
      p.drawText(QRectF(target.left(), target.top() + 4, target.width(), QFontMetricsF(bold, p.device()).height()),
                 Qt::AlignHCenter | Qt::AlignTop, scene.field_title);
      p.setFont(plain);
    }
  }
  drawScaleBar(p, target, t.scale);
  p.restore();
}

int fieldArrowCount(const MapScene& scene) {
  return static_cast<int>(
      std::count_if(scene.field.begin(), scene.field.end(), [](const FieldRow& r) { return r.direction.has_value(); }));
}

bool snapshotDrawn(const MapScene& scene, int index) {
  if (!scene.dataset || !scene.show_dataset || index < 0 || index >= static_cast<int>(scene.dataset->snapshots.size()))
    return false;
  if (!scene.dataset->snapshots[static_cast<size_t>(index)].ground_truth) return false;
  const auto k = static_cast<size_t>(index);
  return scene.visible.empty() || k >= scene.visible.size() || scene.visible[k];
}

int drawnSnapshotCount(const MapScene& scene) {
  if (!scene.dataset) return 0;
  int n = 0;
  for (int k = 0; k < static_cast<int>(scene.dataset->snapshots.size()); ++k) n += snapshotDrawn(scene, k) ? 1 : 0;
  return n;
}

int snapshotAt(const MapScene& scene, const MapTransform& t, const QPointF& screen, double radius) {
  int best = -1;
  double best_d = radius + 1e-9;  // ties: the first in the table
  if (!scene.dataset) return best;
  for (int k = 0; k < static_cast<int>(scene.dataset->snapshots.size()); ++k) {
    if (!snapshotDrawn(scene, k)) continue;
    const Pose& g = *scene.dataset->snapshots[static_cast<size_t>(k)].ground_truth;
    const QPointF d = screenAt(t, g.x, g.y) - screen;
    const double dist = std::hypot(d.x(), d.y());
    if (dist < best_d) {
      best_d = dist;
      best = k;
    }
  }
  return best;
}

QColor mapErrorColour(double error) {
  const auto c = errorColour(error);
  return QColor(c[0], c[1], c[2]);
}

}  // namespace hl
