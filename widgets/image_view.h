#pragma once
// A zoomable, pannable view of one image. It fits the image to the window until the user
// zooms (mouse wheel) and reports which pixel the mouse is over, in OpenCV pixel
// coordinates (integer values at pixel centres). Double-click fits again.
//
//   auto* v = new hl::ImageView;
//   v->setImage(hl::matToQImage(view.image));
//   connect(v, &hl::ImageView::pixelHovered, this, [](QPointF px) { ... });

#include <QGraphicsView>
#include <QImage>
#include <QPointF>
#include <QString>

class QGraphicsPixmapItem;
class QGraphicsSimpleTextItem;

namespace hl {

class ImageView : public QGraphicsView {
  Q_OBJECT

 public:
  explicit ImageView(QWidget* parent = nullptr);

  // Shows `image` (a null image clears the view and shows the placeholder text).
  void setImage(const QImage& image);
  const QImage& image() const { return image_; }
  void clear() { setImage({}); }
  // Text shown when there is no image, e.g. "no depth".
  void setPlaceholderText(const QString& text);

  // Screen pixels per image pixel.
  double zoom() const;
  bool fitsWindow() const { return fit_; }
  void fitToWindow();
  void zoomBy(double factor);

  // Independent of the image, so that layouts share space evenly between views.
  QSize sizeHint() const override { return {320, 240}; }

 signals:
  // Mouse position in image pixel coordinates, emitted only over the image.
  void pixelHovered(QPointF pixel);
  // The mouse left the image.
  void hoverLeft();

 protected:
  void wheelEvent(QWheelEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void updateSmoothing();
  void centrePlaceholder();

  QImage image_;
  QGraphicsPixmapItem* pixmap_ = nullptr;
  QGraphicsSimpleTextItem* placeholder_ = nullptr;
  bool fit_ = true;  // refit on resize until the user zooms
};

}  // namespace hl
