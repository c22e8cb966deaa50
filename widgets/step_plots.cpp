#include "widgets/step_plots.h"

#include <algorithm>
#include <cmath>

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include "widgets/display_format.h"

namespace hl {

namespace {

constexpr double kGap = 10.0;       // px between panels
constexpr double kTitle = 16.0;     // px of title above each panel's data
constexpr double kAxisText = 14.0;  // px of step labels below it

// Lowest and highest finite value; [0, 1] when there is none, widened when flat.
std::pair<double, double> range(const std::vector<double>& v) {
  double lo = INFINITY, hi = -INFINITY;
  for (double x : v)
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  if (!std::isfinite(lo)) return {0.0, 1.0};
  if (lo >= 0.0) lo = 0.0;  // distances, errors, counts and times read best from zero
  if (hi - lo < 1e-12) hi = lo + 1.0;
  return {lo, hi};
}

// Counts (no unit) as integers, other values to about three significant digits.
QString valueText(double v, const QString& unit) {
  if (!std::isfinite(v)) return absentText();
  const int decimals = std::abs(v) >= 100 || (unit.isEmpty() && v == std::round(v)) ? 0 : (std::abs(v) >= 10 ? 1 : 2);
  return unit.isEmpty() ? QString::number(v, 'f', decimals) : QString::number(v, 'f', decimals) + " " + unit;
}

}  // namespace

StepPlots::StepPlots(QWidget* parent) : QWidget(parent), empty_text_(tr("No playback run.")) {
  setObjectName("stepPlots");
  setMouseTracking(false);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void StepPlots::setSeries(std::vector<StepSeriesPlot> series) {
  series_ = std::move(series);
  cursor_ = std::min(cursor_, stepCount() - 1);
  update();
}

void StepPlots::clear() {
  series_.clear();
  cursor_ = -1;
  update();
}

void StepPlots::setEmptyText(const QString& text) {
  empty_text_ = text;
  update();
}

int StepPlots::stepCount() const { return series_.empty() ? 0 : static_cast<int>(series_.front().values.size()); }

void StepPlots::setCursor(int step) {
  const int s = stepCount() == 0 || step < 0 ? -1 : std::min(step, stepCount() - 1);
  if (s == cursor_) return;
  cursor_ = s;
  update();
}

QRectF StepPlots::plotRect(int i) const {
  const int n = static_cast<int>(series_.size());
  if (i < 0 || i >= n) return {};
  const double w = (width() - kGap * (n + 1)) / n;
  const double x = kGap + i * (w + kGap);
  return QRectF(x, kTitle + 2.0, std::max(1.0, w), std::max(1.0, height() - kTitle - kAxisText - 4.0));
}

int StepPlots::stepAt(const QPointF& pos) const {
  const int n = stepCount();
  for (int i = 0; i < static_cast<int>(series_.size()); ++i) {
    const QRectF r = plotRect(i);
    if (pos.x() < r.left() - kGap / 2 || pos.x() > r.right() + kGap / 2) continue;
    if (n == 1) return 0;
    const double t = std::clamp((pos.x() - r.left()) / r.width(), 0.0, 1.0);
    return static_cast<int>(std::lround(t * (n - 1)));
  }
  return -1;
}

QString StepPlots::cursorText(int i) const {
  if (i < 0 || i >= static_cast<int>(series_.size()) || cursor_ < 0) return {};
  return valueText(series_[static_cast<size_t>(i)].values[static_cast<size_t>(cursor_)],
                   series_[static_cast<size_t>(i)].unit);
}

void StepPlots::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const int n = stepCount();
  if (n == 0) {
    p.setPen(palette().color(QPalette::PlaceholderText));
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, empty_text_);
    return;
  }
  const QColor line = palette().color(QPalette::Highlight), text = palette().color(QPalette::Text);
  for (int i = 0; i < static_cast<int>(series_.size()); ++i) {
    const StepSeriesPlot& s = series_[static_cast<size_t>(i)];
    const QRectF r = plotRect(i);
    const auto [lo, hi] = range(s.values);
    auto at = [&](int k, double v) {
      const double x = n == 1 ? r.center().x() : r.left() + r.width() * k / (n - 1);
      return QPointF(x, r.bottom() - r.height() * (v - lo) / (hi - lo));
    };
    p.setPen(text);
    p.drawText(QRectF(r.left(), 0, r.width(), kTitle), Qt::AlignLeft | Qt::AlignVCenter,
               s.title + (s.unit.isEmpty() ? QString() : " (" + s.unit + ")"));
    p.setPen(QPen(palette().color(QPalette::Mid), 1));
    p.drawRect(r);
    p.setPen(palette().color(QPalette::PlaceholderText));
    p.drawText(QRectF(r.left(), 0, r.width(), kTitle), Qt::AlignRight | Qt::AlignVCenter,
               valueText(lo, {}) + QStringLiteral(" \u2013 ") + valueText(hi, {}));  // the y range
    p.drawText(QRectF(r.left(), r.bottom(), r.width(), kAxisText), Qt::AlignLeft | Qt::AlignVCenter, "1");
    p.drawText(QRectF(r.left(), r.bottom(), r.width(), kAxisText), Qt::AlignRight | Qt::AlignVCenter,
               tr("step %1").arg(n));
    // The series, broken at gaps, and a dot per value (a lone value between gaps shows).
    p.save();
    p.setClipRect(r.adjusted(-3, -3, 3, 3));
    QPainterPath path;
    bool pen_down = false;
    for (int k = 0; k < n; ++k) {
      const double v = s.values[static_cast<size_t>(k)];
      if (!std::isfinite(v)) {
        pen_down = false;
        continue;
      }
      pen_down ? path.lineTo(at(k, v)) : path.moveTo(at(k, v));
      pen_down = true;
    }
    p.setPen(QPen(line, 1.5));
    p.drawPath(path);
    p.setBrush(line);
    p.setPen(Qt::NoPen);
    for (int k = 0; k < n; ++k)
      if (const double v = s.values[static_cast<size_t>(k)]; std::isfinite(v)) p.drawEllipse(at(k, v), 2.0, 2.0);
    p.restore();
    if (cursor_ >= 0) {
      const double x = at(cursor_, lo).x();
      p.setPen(QPen(QColor(220, 60, 40), 1.5));
      p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
      p.setPen(text);
      const bool right_half = x > r.center().x();
      p.drawText(
          QRectF(right_half ? r.left() + 2 : x + 4, r.top() + 2, right_half ? x - r.left() - 6 : r.right() - x - 6, 16),
          (right_half ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignTop, cursorText(i));
    }
  }
}

void StepPlots::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
  if (const int k = stepAt(event->position()); k >= 0) {
    setCursor(k);
    emit stepClicked(k);
  }
}

void StepPlots::mouseMoveEvent(QMouseEvent* event) {
  if (!(event->buttons() & Qt::LeftButton)) return QWidget::mouseMoveEvent(event);
  if (const int k = stepAt(event->position()); k >= 0 && k != cursor_) {
    setCursor(k);
    emit stepClicked(k);
  }
}

}  // namespace hl
