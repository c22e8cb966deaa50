#include "widgets/image_difference_panel.h"

#include <algorithm>
#include <cmath>

#include <QPainter>
#include <QPainterPath>

#include "geometry/angles.h"
#include "widgets/false_colour.h"

namespace hl {

namespace {

constexpr double kMargin = 8.0, kTitle = 36.0, kAxis = 16.0, kLegend = 26.0;  // title: two lines

}  // namespace

ImageDifferencePanel::ImageDifferencePanel(QWidget* parent)
    : QWidget(parent), ridf_empty_(tr("No pair.")), map_empty_(tr("No home.")) {
  setObjectName("imageDifferencePanel");
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void ImageDifferencePanel::setRidf(RidfCurve curve) {
  ridf_ = std::move(curve);
  update();
}

void ImageDifferencePanel::clearRidf(const QString& why) {
  ridf_.reset();
  ridf_empty_ = why;
  update();
}

void ImageDifferencePanel::setIdfMap(IdfMap map) {
  map_ = std::move(map);
  update();
}

void ImageDifferencePanel::clearIdfMap(const QString& why) {
  map_.reset();
  map_empty_ = why;
  update();
}

void ImageDifferencePanel::setCurrentCell(std::optional<GridCell> cell) {
  current_ = cell;
  update();
}

QString ImageDifferencePanel::ridfText() const {
  if (!ridf_) return ridf_empty_;
  return tr("Rotational IDF: minimum at %1°, rotational catchment %2°")
      .arg(rad2deg(ridf_->minimum.heading_change), 0, 'f', 1)
      .arg(rad2deg(ridf_->minimum.catchment), 0, 'f', 0);
}

QString ImageDifferencePanel::mapText() const {
  if (!map_) return map_empty_;
  QString t = tr("IDF to home %1: %2 to %3")
                  .arg(QString::fromStdString(map_->home))
                  .arg(map_->min, 0, 'f', 3)
                  .arg(map_->max, 0, 'f', 3);
  if (current_)
    if (const auto d = map_->at(*current_)) t += tr(", current %1").arg(*d, 0, 'f', 3);
  return t;
}

void ImageDifferencePanel::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const double w = width(), h = height();
  paintRidf(p, QRectF(kMargin, kMargin, 0.55 * w - 1.5 * kMargin, h - 2 * kMargin));
  paintMap(p, QRectF(0.55 * w + 0.5 * kMargin, kMargin, 0.45 * w - 1.5 * kMargin, h - 2 * kMargin));
}

void ImageDifferencePanel::paintRidf(QPainter& p, const QRectF& r) const {
  p.setPen(palette().color(QPalette::Text));
  p.drawText(QRectF(r.left(), r.top(), r.width(), kTitle), Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap,
             ridfText());
  if (!ridf_ || ridf_->values.size() < 2) return;
  const QRectF plot(r.left() + 4, r.top() + kTitle + 4, r.width() - 8, r.height() - kTitle - kAxis - 8);
  const auto [lo_it, hi_it] = std::minmax_element(ridf_->values.begin(), ridf_->values.end());
  const double lo = *lo_it, hi = std::max(*hi_it, lo + 1e-12);
  // Turns from -180 to 180 degrees: sample k at wrap(k * step), so home's own heading is centred.
  const int n = static_cast<int>(ridf_->values.size());
  auto x = [&](double turn) { return plot.left() + (turn + kPi) / kTwoPi * plot.width(); };
  auto y = [&](double d) { return plot.bottom() - (d - lo) / (hi - lo) * plot.height(); };
  p.setPen(QPen(palette().color(QPalette::Mid), 1));
  p.drawRect(plot);
  for (double t : {-kPi / 2, 0.0, kPi / 2}) p.drawLine(QPointF(x(t), plot.top()), QPointF(x(t), plot.bottom()));
  p.setPen(palette().color(QPalette::Text));
  for (int deg : {-180, -90, 0, 90, 180})
    p.drawText(QRectF(x(deg2rad(deg)) - 20, plot.bottom() + 2, 40, kAxis), Qt::AlignCenter, QString::number(deg) + "°");
  // The value range, inside the plot's left edge (the curve's shape is what matters).
  p.drawText(QRectF(plot.left() + 4, plot.top() + 2, plot.width() / 2, kAxis), Qt::AlignLeft | Qt::AlignTop,
             QString::number(hi, 'f', 3));
  p.drawText(QRectF(plot.left() + 4, plot.bottom() - kAxis - 2, plot.width() / 2, kAxis),
             Qt::AlignLeft | Qt::AlignBottom, QString::number(lo, 'f', 3));
  QPainterPath path;
  bool first = true;
  for (int k = n / 2 + 1 - n; k <= n / 2; ++k) {  // turns in increasing order
    const double d = ridf_->values[static_cast<size_t>((k % n + n) % n)];
    const QPointF pt(x(k * ridf_->step), y(d));
    if (first)
      path.moveTo(pt);
    else
      path.lineTo(pt);
    first = false;
  }
  p.setPen(QPen(QColor("#1f77b4"), 1.6));
  p.drawPath(path);
  // The minimum and its valley (the rotational catchment).
  const double m = ridf_->minimum.heading_change, half = 0.5 * ridf_->minimum.catchment;
  p.fillRect(
      QRectF(QPointF(x(std::max(-kPi, m - half)), plot.top()), QPointF(x(std::min(kPi, m + half)), plot.bottom())),
      QColor(44, 160, 44, 40));
  p.setPen(QPen(QColor("#d62728"), 1.4));
  p.drawLine(QPointF(x(m), plot.top()), QPointF(x(m), plot.bottom()));
}

void ImageDifferencePanel::paintMap(QPainter& p, const QRectF& r) const {
  p.setPen(palette().color(QPalette::Text));
  p.drawText(QRectF(r.left(), r.top(), r.width(), kTitle), Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap,
             mapText());
  if (!map_ || map_->grid.nx <= 0 || map_->grid.ny <= 0) return;
  const GridLayout& g = map_->grid;
  const QRectF area(r.left(), r.top() + kTitle + 4, r.width(), r.height() - kTitle - kLegend - 8);
  const double cell = std::min(area.width() / g.nx, area.height() / g.ny);
  const double left = area.left() + 0.5 * (area.width() - cell * g.nx), top = area.top();
  auto cellRect = [&](int i, int j) { return QRectF(left + i * cell, top + (g.ny - 1 - j) * cell, cell, cell); };
  const double span = std::max(map_->max - map_->min, 1e-12);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const auto d = map_->at({i, j});
      p.fillRect(cellRect(i, j), d ? QColor(falseColour((*d - map_->min) / span)) : QColor(kNoReadingColour));
    }
  // Home (a ring at its position) and the current cell (outlined).
  const double hx = left + ((map_->home_position.x() - g.origin.x()) / g.spacing.x() + 0.5) * cell;
  const double hy = top + (g.ny - 0.5 - (map_->home_position.y() - g.origin.y()) / g.spacing.y()) * cell;
  p.setPen(QPen(Qt::white, 2.5));
  p.drawEllipse(QPointF(hx, hy), 0.4 * cell + 2, 0.4 * cell + 2);
  p.setPen(QPen(Qt::black, 1.2));
  p.drawEllipse(QPointF(hx, hy), 0.4 * cell + 2, 0.4 * cell + 2);
  if (current_ && map_->at(*current_)) {
    p.setPen(QPen(Qt::white, 2.0));
    p.setBrush(Qt::NoBrush);
    p.drawRect(cellRect(current_->i, current_->j).adjusted(1, 1, -1, -1));
  }
  // The colour legend: the map's range, low to high.
  const QRectF bar(left, top + g.ny * cell + 6, std::min(cell * g.nx, r.width()), 8);
  for (int k = 0; k < 64; ++k)
    p.fillRect(QRectF(bar.left() + bar.width() * k / 64.0, bar.top(), bar.width() / 64.0 + 0.5, bar.height()),
               QColor(falseColour(k / 63.0)));
  p.setPen(palette().color(QPalette::Text));
  p.drawText(QRectF(bar.left(), bar.bottom() + 1, bar.width(), kLegend - bar.height()), Qt::AlignLeft | Qt::AlignTop,
             QString::number(map_->min, 'f', 3));
  p.drawText(QRectF(bar.left(), bar.bottom() + 1, bar.width(), kLegend - bar.height()), Qt::AlignRight | Qt::AlignTop,
             QString::number(map_->max, 'f', 3));
}

}  // namespace hl
