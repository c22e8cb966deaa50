#include "widgets/elided_label.h"

#include <QFontMetrics>
#include <QResizeEvent>

namespace hl {

void ElidedLabel::setFullText(const QString& text) {
  full_ = text;
  setToolTip(text);
  updateGeometry();
  elide();
}

QString ElidedLabel::shownText() const {
  return fontMetrics().elidedText(full_, Qt::ElideRight, contentsRect().width());
}

QSize ElidedLabel::sizeHint() const {
  const QMargins m = contentsMargins();
  return {fontMetrics().horizontalAdvance(full_) + m.left() + m.right() + 2, QLabel::sizeHint().height()};
}

// A few characters and the ellipsis: the rest is read from the tooltip when space is short.
QSize ElidedLabel::minimumSizeHint() const {
  return {fontMetrics().horizontalAdvance(QStringLiteral("lab-stereo…")), QLabel::minimumSizeHint().height()};
}

void ElidedLabel::resizeEvent(QResizeEvent* event) {
  QLabel::resizeEvent(event);
  elide();
}

void ElidedLabel::elide() { QLabel::setText(shownText()); }

}  // namespace hl
