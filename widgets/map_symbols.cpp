#include "widgets/map_symbols.h"

#include <algorithm>
#include <cmath>

#include "eval/field_report.h"

namespace hl {

QColor mapErrorColour(double error) {
  const auto c = errorColour(error);
  return QColor(c[0], c[1], c[2]);
}

QPointF mapScreenDirection(double angle) { return {std::cos(angle), -std::sin(angle)}; }

void drawMapArrow(QPainter& p, const QPointF& tail, const QPointF& tip, const QColor& colour, double width, double head,
                  bool dashed) {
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

void drawMapCross(QPainter& p, const QPointF& c, double r, const QColor& colour, double width) {
  p.setPen(QPen(colour, width));
  p.drawLine(c + QPointF(-r, -r), c + QPointF(r, r));
  p.drawLine(c + QPointF(-r, r), c + QPointF(r, -r));
}

void drawMapRobot(QPainter& p, const QPointF& c, double heading, const QColor& fill) {
  p.setPen(QPen(Qt::black, 1.5));
  p.setBrush(fill);
  p.drawEllipse(c, kMapRobotRadius, kMapRobotRadius);
  p.drawLine(c, c + (kMapRobotRadius + 5) * mapScreenDirection(heading));
}

void drawMapHome(QPainter& p, const QPointF& c) {
  p.setPen(QPen(kMapHomeColour, 2));
  p.setBrush(Qt::NoBrush);
  p.drawEllipse(c, 8.0, 8.0);
  p.setPen(Qt::NoPen);
  p.setBrush(kMapHomeColour);
  p.drawEllipse(c, 2.0, 2.0);
}

void drawMapSnapshot(QPainter& p, const QPointF& c) {
  p.setPen(Qt::NoPen);
  p.setBrush(kMapSnapshotColour);
  p.drawEllipse(c, kMapSnapshotRadius, kMapSnapshotRadius);
}

void drawMapRunStart(QPainter& p, const QPointF& c) {
  p.setPen(QPen(kMapTrackColour, 1.8));
  p.setBrush(Qt::NoBrush);
  p.drawRect(QRectF(c - QPointF(4.5, 4.5), QSizeF(9, 9)));
}

void drawMapRunHome(QPainter& p, const QPointF& c) {
  p.setPen(QPen(kMapRunHomeColour, 2.2));
  p.setBrush(Qt::NoBrush);
  p.drawEllipse(c, 7.0, 7.0);
}

}  // namespace hl
