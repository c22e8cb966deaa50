#include "widgets/depth_legend.h"

#include <algorithm>

#include <QLinearGradient>
#include <QPainter>

namespace hl {

namespace {
constexpr int kBarWidth = 14;
constexpr int kSwatch = 12;
}  // namespace

DepthLegend::DepthLegend(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Expanding);
  setToolTip(tr("Depth in metres; grey: no reading"));
}

void DepthLegend::setRange(std::optional<DepthRange> range) {
  range_ = range;
  update();
}

QSize DepthLegend::sizeHint() const { return {kBarWidth + fontMetrics().horizontalAdvance("00.00 m") + 12, 160}; }

QSize DepthLegend::minimumSizeHint() const { return {sizeHint().width(), 4 * fontMetrics().height() + kSwatch}; }

void DepthLegend::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const QFontMetrics fm = fontMetrics();
  const int text_h = fm.height();
  // The bar leaves half a text line above and below so that end tick labels fit.
  const QRect bar(4, text_h / 2, kBarWidth, height() - text_h - kSwatch - text_h);
  const QRect swatch(4, bar.bottom() + text_h / 2 + 2, kBarWidth, kSwatch);

  p.setPen(palette().color(QPalette::WindowText));
  if (range_ && range_->valid() && bar.height() > 4) {
    QLinearGradient g(bar.topLeft(), bar.bottomLeft());
    for (int k = 0; k <= 16; ++k) g.setColorAt(k / 16.0, QColor::fromRgb(falseColour(k / 16.0)));
    p.fillRect(bar, g);
    p.drawRect(bar.adjusted(0, 0, -1, -1));
    const int max_ticks = std::max(2, bar.height() / (2 * text_h));
    const int decimals = range_->far - range_->near < 0.5 ? 2 : 1;
    for (const double t : niceTicks(range_->near, range_->far, max_ticks)) {
      const double f = (t - range_->near) / (range_->far - range_->near);
      const int y = bar.top() + static_cast<int>(f * (bar.height() - 1));
      p.drawLine(bar.right() + 1, y, bar.right() + 4, y);
      p.drawText(QPoint(bar.right() + 6, y + fm.ascent() / 2 - 1), QString("%1 m").arg(t, 0, 'f', decimals));
    }
  }
  p.fillRect(swatch, QColor::fromRgb(kNoReadingColour));
  p.drawRect(swatch.adjusted(0, 0, -1, -1));
  p.drawText(QPoint(swatch.right() + 6, swatch.center().y() + fm.ascent() / 2 - 1), tr("none"));
}

}  // namespace hl
