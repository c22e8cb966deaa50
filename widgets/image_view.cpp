#include "widgets/image_view.h"

#include <algorithm>
#include <cmath>

#include <QGraphicsPixmapItem>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QMouseEvent>
#include <QPixmap>
#include <QWheelEvent>

namespace hl {

namespace {
constexpr double kMinZoom = 1.0 / 64.0;
constexpr double kMaxZoom = 64.0;
}  // namespace

ImageView::ImageView(QWidget* parent) : QGraphicsView(parent) {
  setScene(new QGraphicsScene(this));
  pixmap_ = scene()->addPixmap({});
  // Scene pixel (0, 0) spans [-0.5, 0.5]: item offset makes scene coordinates equal OpenCV's.
  pixmap_->setOffset(-0.5, -0.5);
  placeholder_ = scene()->addSimpleText({});
  placeholder_->setBrush(QColor(200, 200, 200));
  setDragMode(QGraphicsView::ScrollHandDrag);
  setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
  setResizeAnchor(QGraphicsView::AnchorViewCenter);
  // Darker than any image grey, and unlike kNoReadingColour, so empty depth never looks like background.
  setBackgroundBrush(QColor(48, 48, 52));
  setMouseTracking(true);
  viewport()->setMouseTracking(true);
  setMinimumSize(64, 48);
}

void ImageView::setImage(const QImage& image) {
  const bool same_size = !image_.isNull() && image.size() == image_.size();
  image_ = image;
  pixmap_->setPixmap(QPixmap::fromImage(image));
  pixmap_->setVisible(!image.isNull());
  placeholder_->setVisible(image.isNull());
  if (image.isNull()) {
    centrePlaceholder();
    return;
  }
  scene()->setSceneRect(pixmap_->sceneBoundingRect());
  // Stepping through snapshots keeps the user's zoom; a new image size starts fitted.
  if (!same_size || fit_) fitToWindow();
}

void ImageView::setPlaceholderText(const QString& text) {
  placeholder_->setText(text);
  centrePlaceholder();
}

void ImageView::centrePlaceholder() {
  if (!image_.isNull()) return;
  resetTransform();
  const QRectF r = placeholder_->boundingRect();
  placeholder_->setPos(-r.width() / 2, -r.height() / 2);
  scene()->setSceneRect(placeholder_->sceneBoundingRect());
}

double ImageView::zoom() const { return transform().m11(); }

void ImageView::fitToWindow() {
  fit_ = true;
  if (image_.isNull()) return;
  fitInView(pixmap_->sceneBoundingRect(), Qt::KeepAspectRatio);
  updateSmoothing();
}

void ImageView::zoomBy(double factor) {
  if (image_.isNull()) return;
  const double target = std::clamp(zoom() * factor, kMinZoom, kMaxZoom);
  scale(target / zoom(), target / zoom());
  fit_ = false;
  updateSmoothing();
}

void ImageView::updateSmoothing() {
  // Smooth when shrinking (no aliasing), nearest when magnifying (pixels stay visible).
  pixmap_->setTransformationMode(zoom() < 1.0 ? Qt::SmoothTransformation : Qt::FastTransformation);
}

void ImageView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  if (steps != 0.0) zoomBy(std::pow(1.25, steps));
  event->accept();
}

void ImageView::resizeEvent(QResizeEvent* event) {
  QGraphicsView::resizeEvent(event);
  if (fit_) fitToWindow();
}

void ImageView::showEvent(QShowEvent* event) {
  QGraphicsView::showEvent(event);
  if (fit_) fitToWindow();
}

void ImageView::mouseMoveEvent(QMouseEvent* event) {
  QGraphicsView::mouseMoveEvent(event);
  if (image_.isNull()) return;
  const QPointF p = mapToScene(event->position().toPoint());
  if (p.x() >= -0.5 && p.y() >= -0.5 && p.x() < image_.width() - 0.5 && p.y() < image_.height() - 0.5) {
    emit pixelHovered(p);
  } else {
    emit hoverLeft();
  }
}

void ImageView::mouseDoubleClickEvent(QMouseEvent* event) {
  fitToWindow();
  event->accept();
}

void ImageView::leaveEvent(QEvent* event) {
  QGraphicsView::leaveEvent(event);
  emit hoverLeft();
}

}  // namespace hl
