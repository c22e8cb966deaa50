#include "widgets/map_painter.h"

#include <algorithm>
#include <cmath>

#include <QPaintEngine>
#include <QPainterPath>
#include <QPolygonF>

#include "geometry/angles.h"
#include "nav/sonar_histogram.h"
#include "widgets/map_legend.h"
#include "widgets/map_symbols.h"

namespace hl {

namespace {

const QColor kGridFrameColour{225, 225, 225};

constexpr double kHistogramInner = 22.0;  // px, radius of the histogram's zero ring
constexpr double kHistogramDepth = 50.0;  // px, bar length of h = D0

QPointF screenAt(const MapTransform& t, double x, double y) { return t.toScreen(Eigen::Vector2d(x, y)); }

QPointF screenDirection(double angle) { return mapScreenDirection(angle); }

// The map's natural length unit: the smaller grid spacing, else a twelfth of the extent.
double unitLength(const MapScene& scene) {
  if (scene.dataset && scene.dataset->grid) {
    const Eigen::Vector2d s = scene.dataset->grid->spacing;
    return std::min(std::abs(s.x()), std::abs(s.y()));
  }
  const Eigen::Vector2d size = mapExtent(scene).sizes();
  return std::max(size.x(), size.y()) / 12.0;
}

void drawField(QPainter& p, const MapScene& scene, const MapTransform& t) {
  // The CLI's proportions (fieldPlotLayout): arrow 0.8 spacing, head 0.3 of the arrow.
  const double arrow_px = 0.8 * unitLength(scene) * t.scale;
  for (const FieldRow& r : scene.field) {
    const QPointF c = screenAt(t, r.position.x(), r.position.y());
    if (!r.direction) {
      drawMapCross(p, c, 3.0, kMapFailedColour, 1.5);
      continue;
    }
    const QPointF u = screenDirection(*r.direction);
    drawMapArrow(p, c - 0.5 * arrow_px * u, c + 0.5 * arrow_px * u, mapErrorColour(r.error.value_or(kPi)),
                 std::clamp(arrow_px / 20.0, 1.0, 2.5), 0.3 * arrow_px);
  }
}

void drawSnapshots(QPainter& p, const MapScene& scene, const MapTransform& t) {
  if (!scene.dataset || !scene.show_dataset) return;
  for (int k = 0; k < static_cast<int>(scene.dataset->snapshots.size()); ++k) {
    if (!snapshotDrawn(scene, k)) continue;
    const Pose& g = *scene.dataset->snapshots[static_cast<size_t>(k)].ground_truth;
    drawMapSnapshot(p, screenAt(t, g.x, g.y));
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
    drawMapCross(p, screenAt(t, at.x, at.y), 5.0, kMapCollisionColour, 2.0);
  }
  drawMapRunStart(p, screenAt(t, run.start.x, run.start.y));
  drawMapRunHome(p, screenAt(t, run.home.x, run.home.y));
}

// Qt arc angles: 1/16 degree, counter-clockwise on the screen, which is CCW in the world too.
int arcAngle(double rad) { return static_cast<int>(std::lround(rad2deg(rad) * 16.0)); }

// The sonar around the robot at `c`: echoes as arcs at their range (world scale), the polar
// histogram as bars outside a ring, free valleys green on the ring, the travel heading.
void drawSonar(QPainter& p, const MapScene& scene, const PlaybackStep& step, const QPointF& c, const MapTransform& t) {
  const double heading = step.pose.heading;
  const SonarConfig& cfg = scene.sonar;
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(kMapSonarEchoColour, 1.5));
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
  p.setBrush(kMapHistogramColour);
  p.drawPath(bars);
  const QRectF ring(c - QPointF(kHistogramInner, kHistogramInner), QSizeF(2 * kHistogramInner, 2 * kHistogramInner));
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(QColor(120, 120, 120), 1.0));
  p.drawEllipse(ring);
  p.setPen(QPen(kMapValleyColour, 3.0, Qt::SolidLine, Qt::FlatCap));
  for (const SonarValley& v : h.valleys()) {
    const double width = std::min(kTwoPi, v.width_bins * kTwoPi / SonarHistogram::kBins);
    p.drawArc(ring, arcAngle(heading + v.start() - 0.5 * kTwoPi / SonarHistogram::kBins), arcAngle(width));
  }
  if (step.travel) {
    const QPointF u = screenDirection(heading + *step.travel);
    drawMapArrow(p, c, c + (kHistogramInner + kHistogramDepth + 10) * u, kMapTravelColour, 2.5, 10);
  }
}

void drawCursor(QPainter& p, const MapScene& scene, const MapTransform& t, double vector_px) {
  if (!scene.run || scene.cursor < 0 || scene.cursor >= static_cast<int>(scene.run->steps.size())) return;
  const PlaybackStep& step = scene.run->steps[static_cast<size_t>(scene.cursor)];
  const QPointF c = screenAt(t, step.pose.x, step.pose.y);
  if (step.sonar) drawSonar(p, scene, step, c, t);
  if (step.vector.ok())
    drawMapArrow(p, c, c + vector_px * screenDirection(step.pose.heading + step.vector.direction),
                 kMapTrackColour.darker(140), 2.2, 10);
  drawMapRobot(p, c, step.pose.heading, kMapCursorColour);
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

MapTransform mapTransform(const MapScene& scene, const QRectF& whole) {
  const QRectF target = mapLayout(scene, whole).data;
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
  const MapLayout layout = mapLayout(scene, target);
  p.save();
  p.setClipRect(layout.data);  // nothing runs over the legend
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
  if (scene.show_run) {
    p.setPen(QPen(kMapWallColour, 1.5));
    for (const MapSegment& s : scene.run_map) p.drawLine(t.toScreen(s.a), t.toScreen(s.b));
  }

  drawSnapshots(p, scene, t);
  if (scene.show_field) drawField(p, scene, t);
  if (scene.run && scene.show_run) drawTrack(p, *scene.run, t);

  auto pose = [&](int k) -> const Pose* {
    if (!ds || k < 0 || k >= static_cast<int>(ds->snapshots.size())) return nullptr;
    const auto& g = ds->snapshots[static_cast<size_t>(k)].ground_truth;
    return g ? &*g : nullptr;
  };
  if (const Pose* h = pose(scene.home)) drawMapHome(p, screenAt(t, h->x, h->y));
  if (const Pose* c = pose(scene.current)) {
    const QPointF at = screenAt(t, c->x, c->y);
    if (scene.show_vectors)
      for (const MapVector& v : scene.vectors)
        drawMapArrow(p, at, at + vector_px * screenDirection(v.direction), v.colour, 2.2, 10, v.truth);
    drawMapRobot(p, at, c->heading, kMapCurrentRobotColour);
  }
  if (scene.show_run) drawCursor(p, scene, t, vector_px);
  if (const QString empty = mapEmptyText(scene); !empty.isEmpty()) {
    p.setPen(QColor(110, 110, 110));
    p.drawText(layout.data.adjusted(24, 24, -24, -24), Qt::AlignCenter | Qt::TextWordWrap, empty);
  }
  p.restore();
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  drawMapLegend(p, scene, layout.legend, t.scale);
  p.restore();
}

QString mapEmptyText(const MapScene& scene) {
  if (scene.run || !scene.field.empty() || drawnSnapshotCount(scene) > 0) return {};
  if (!scene.dataset) return QObject::tr("No dataset: File > Open Dataset… shows its snapshots here.");
  if (!scene.show_dataset) return {};
  if (std::none_of(scene.dataset->snapshots.begin(), scene.dataset->snapshots.end(),
                   [](const Snapshot& s) { return s.ground_truth.has_value(); }))
    return QObject::tr("No snapshot of this dataset has a ground-truth position, so the map has nothing to place.");
  return QObject::tr("The set shown has no snapshot with a ground-truth position.");
}

int fieldArrowCount(const MapScene& scene) {
  if (!scene.show_field) return 0;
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

}  // namespace hl
