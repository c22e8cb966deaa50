// CorrespondenceView's interaction: zoom, hit testing, the hover text and the viewport's mouse events.
#include "widgets/correspondence_view.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <QEvent>
#include <QGraphicsView>
#include <QLabel>
#include <QMouseEvent>
#include <QScrollBar>
#include <QWheelEvent>

namespace hl {

namespace {
constexpr double kMinPairZoom = 1.0 / 64.0;
constexpr double kMaxPairZoom = 64.0;
constexpr double kFeatureHitPx = 6.0;  // screen px around a feature that hover and click accept
constexpr double kLineHitPx = 4.0;     // screen px around a line that a click accepts
constexpr int kClickSlopPx = 3;        // a press and release closer than this is a click, not a drag

double squaredDistance(QPointF a, QPointF b) {
  const QPointF d = a - b;
  return QPointF::dotProduct(d, d);
}

double squaredSegmentDistance(QPointF p, QPointF a, QPointF b) {
  const QPointF ab = b - a;
  const double len2 = QPointF::dotProduct(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return squaredDistance(p, a + t * ab);
}

}  // namespace

double CorrespondenceView::zoom() const { return view_->transform().m11(); }

void CorrespondenceView::fitToWindow() {
  fit_ = true;
  if (!pair_) return;
  view_->fitInView(scene_->sceneRect(), Qt::KeepAspectRatio);
}

void CorrespondenceView::zoomAt(QPoint view_pos, double factor) {
  if (!pair_) return;
  const double target = std::clamp(zoom() * factor, kMinPairZoom, kMaxPairZoom);
  const QPointF anchor = view_->mapToScene(view_pos);
  view_->scale(target / zoom(), target / zoom());
  // Scroll so that the scene point under the mouse stays under it.
  const QPoint moved = view_->mapFromScene(anchor) - view_pos;
  view_->horizontalScrollBar()->setValue(view_->horizontalScrollBar()->value() + moved.x());
  view_->verticalScrollBar()->setValue(view_->verticalScrollBar()->value() + moved.y());
  fit_ = false;
}

int CorrespondenceView::nearestFeature(QPoint view_pos, bool* home) const {
  if (!pair_) return -1;
  const QPointF p = view_->mapToScene(view_pos);
  const double radius = kFeatureHitPx / zoom();
  double best = radius * radius;
  int found = -1;
  for (std::size_t k = 0; k < categories_.size(); ++k) {
    if (!visible_[static_cast<std::size_t>(categories_[k])]) continue;
    for (const bool h : {true, false}) {
      const double d = squaredDistance(p, *featureScenePos(static_cast<int>(k), h));
      if (d <= best) {
        best = d;
        found = static_cast<int>(k);
        if (home) *home = h;
      }
    }
  }
  return found;
}

int CorrespondenceView::nearestLine(QPoint view_pos) const {
  if (!pair_) return -1;
  const QPointF p = view_->mapToScene(view_pos);
  const double radius = kLineHitPx / zoom();
  double best = radius * radius;
  int found = -1;
  for (std::size_t k = 0; k < categories_.size(); ++k) {
    if (!visible_[static_cast<std::size_t>(categories_[k])]) continue;
    const int i = static_cast<int>(k);
    const double d = squaredSegmentDistance(p, *featureScenePos(i, true), *featureScenePos(i, false));
    if (d <= best) {
      best = d;
      found = i;
    }
  }
  return found;
}

QString CorrespondenceView::describeMatch(int index, bool home_side) const {
  const Correspondence& m = pair_->correspondences[static_cast<std::size_t>(index)];
  const auto depth = [](const View& v, cv::Point2d px) -> std::optional<double> {
    if (auto d = v.depthAt(px)) return static_cast<double>(*d);
    return std::nullopt;
  };
  const QString home = describeObservation(m.home, depth(pair_->home_view, m.home.pixel));
  const QString current = describeObservation(m.current, depth(pair_->current_view, m.current.pixel));
  QString text =
      home_side ? tr("home: %1  →  current: %2").arg(home, current) : tr("current: %1  ←  home: %2").arg(current, home);
  text = tr("match %1 (%2) · ").arg(index).arg(categoryName(category(index))) + text;
  if (m.index >= 0 && static_cast<std::size_t>(m.index) < pair_->result.matches.size()) {
    const Match& d = pair_->result.matches[static_cast<std::size_t>(m.index)];
    text += tr(" · descriptor distance %1").arg(static_cast<double>(d.distance), 0, 'f', 1);
    const double second = static_cast<double>(d.second_distance);
    if (std::isfinite(second) && second > 0.0)
      text +=
          tr(", second %1, ratio %2").arg(second, 0, 'f', 1).arg(static_cast<double>(d.distance) / second, 0, 'f', 2);
  }
  return text;
}

void CorrespondenceView::setHoverText(const QString& text) {
  if (text == hover_text_) return;
  hover_text_ = text;
  hover_label_->setText(text);
  emit featureHovered(text);
}

bool CorrespondenceView::eventFilter(QObject* watched, QEvent* event) {
  if (watched != view_->viewport()) return QWidget::eventFilter(watched, event);
  switch (event->type()) {
    case QEvent::MouseMove: {
      const auto* e = static_cast<QMouseEvent*>(event);
      bool home = true;
      const int k = nearestFeature(e->position().toPoint(), &home);
      setHoverText(k >= 0 ? describeMatch(k, home) : QString());
      break;
    }
    case QEvent::MouseButtonPress: {
      const auto* e = static_cast<QMouseEvent*>(event);
      if (e->button() == Qt::LeftButton) {
        press_pos_ = e->position().toPoint();
        pressed_ = true;
      }
      break;
    }
    case QEvent::MouseButtonRelease: {
      const auto* e = static_cast<QMouseEvent*>(event);
      if (e->button() != Qt::LeftButton || !pressed_) break;
      pressed_ = false;
      const QPoint pos = e->position().toPoint();
      if ((pos - press_pos_).manhattanLength() > kClickSlopPx || !pair_) break;  // a drag pans
      int k = nearestFeature(pos, nullptr);
      if (k < 0) k = nearestLine(pos);
      selected_ = k;
      updateSelection();
      emit matchSelected(k);
      break;
    }
    case QEvent::MouseButtonDblClick: fitToWindow(); return true;
    case QEvent::Wheel: {
      const auto* e = static_cast<QWheelEvent*>(event);
      const double steps = e->angleDelta().y() / 120.0;
      if (steps != 0.0) zoomAt(e->position().toPoint(), std::pow(1.25, steps));
      return true;
    }
    case QEvent::Leave: setHoverText({}); break;
    case QEvent::Resize:
      if (fit_) fitToWindow();
      break;
    default: break;
  }
  return false;
}

}  // namespace hl
