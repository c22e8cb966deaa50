#include "widgets/map_view.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <QWheelEvent>

#include "geometry/angles.h"
#include "widgets/view_export.h"

namespace hl {

namespace {
constexpr double kClickRadius = 8.0;                      // px
constexpr int kDragThreshold = 4;                         // px of movement before a press becomes a pan
constexpr double kMinMapZoom = 0.2, kMaxMapZoom = 200.0;  // relative to the fitted scale
}  // namespace

MapView::MapView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void MapView::setDataset(std::shared_ptr<const Dataset> dataset) {
  scene_ = MapScene{};
  scene_.dataset = std::move(dataset);
  if (scene_.dataset) scene_.sonar = scene_.dataset->sonar;
  hovered_ = -1;
  user_.reset();
  update();
}

void MapView::setVisibleSnapshots(std::vector<bool> visible) {
  scene_.visible = std::move(visible);
  if (hovered_ >= 0 && !snapshotDrawn(scene_, hovered_)) hovered_ = -1;
  update();
}

void MapView::setHome(int snapshot) {
  scene_.home = snapshot;
  update();
}

void MapView::setCurrent(int snapshot) {
  scene_.current = snapshot;
  update();
}

void MapView::setVectors(std::vector<MapVector> vectors) {
  scene_.vectors = std::move(vectors);
  update();
}

void MapView::setField(std::vector<FieldRow> rows, const QString& title) {
  scene_.field = std::move(rows);
  scene_.field_title = title;
  scene_.show_field = true;
  update();
}

void MapView::setLayerShown(MapLayer layer, bool shown) {
  bool& flag = layer == MapLayer::Vectors ? scene_.show_vectors
               : layer == MapLayer::Field ? scene_.show_field
                                          : scene_.show_run;
  if (flag == shown) return;
  flag = shown;
  update();
  emit layerToggled(layer, shown);
}

void MapView::clearField() { setField({}, {}); }

void MapView::setDatasetShown(bool shown) {
  if (scene_.show_dataset == shown) return;
  scene_.show_dataset = shown;
  hovered_ = -1;
  user_.reset();  // another frame: a zoom on the old one means nothing here
  update();
}

void MapView::setRun(std::shared_ptr<const PlaybackRun> run, std::vector<MapSegment> map, SonarConfig sonar) {
  scene_.run = std::move(run);
  scene_.run_map = std::move(map);
  scene_.sonar = sonar;
  scene_.cursor = -1;
  scene_.show_run = true;
  user_.reset();  // fitted to the new run
  update();
}

void MapView::clearRun() {
  scene_.run.reset();
  scene_.run_map.clear();
  scene_.cursor = -1;
  if (scene_.dataset) scene_.sonar = scene_.dataset->sonar;
  update();
}

void MapView::setCursorStep(int step) {
  const int steps = scene_.run ? static_cast<int>(scene_.run->steps.size()) : 0;
  scene_.cursor = step < 0 || steps == 0 ? -1 : std::min(step, steps - 1);
  update();
}

MapTransform MapView::transform() const { return user_ ? *user_ : mapTransform(scene_, QRectF(rect())); }

QPointF MapView::cursorScreenPosition() const {
  if (!scene_.run || scene_.cursor < 0) return {-1, -1};
  const Pose& p = scene_.run->steps[static_cast<size_t>(scene_.cursor)].pose;
  return transform().toScreen(Eigen::Vector2d(p.x, p.y));
}

QImage MapView::renderImage(QSize size) const {
  QImage image(size, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter p(&image);
  paintMap(p, scene_, QRectF(image.rect()));
  return image;
}

bool MapView::exportTo(const QString& path, QString* error) const {
  const QSize size = this->size().expandedTo(QSize(800, 600));
  const QRectF from(rect());
  // A zoomed view exports what is on screen, scaled to the export's size.
  return exportPainting(
      path, size,
      [&](QPainter& p, const QRectF& target) {
        paintMap(p, scene_, target, user_ ? user_->refitted(from, target) : mapTransform(scene_, target));
      },
      error);
}

void MapView::resetZoom() {
  user_.reset();
  update();
}

void MapView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const MapTransform t = transform();
  paintMap(p, scene_, QRectF(rect()), t);
  if (snapshotDrawn(scene_, hovered_)) {
    const Pose& g = *scene_.dataset->snapshots[static_cast<size_t>(hovered_)].ground_truth;
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(30, 30, 30), 1.5));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(t.toScreen(Eigen::Vector2d(g.x, g.y)), 6.0, 6.0);
  }
}

void MapView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
  press_ = event->position();
  drag_from_ = transform();
  dragging_ = false;
}

void MapView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF pos = event->position();
  if (press_ && (event->buttons() & Qt::LeftButton)) {
    if (!dragging_ && (pos - *press_).manhattanLength() >= kDragThreshold) dragging_ = true;
    if (dragging_) {
      user_ = drag_from_.panned(pos - *press_);
      setCursor(Qt::ClosedHandCursor);
      update();
      return;
    }
  }
  // Under the legend nothing of the map is drawn, so nothing there can be hovered.
  setHovered(layout().data.contains(pos) ? snapshotAt(scene_, transform(), pos, kClickRadius) : -1,
             event->globalPosition().toPoint());
}

void MapView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !press_) return QWidget::mouseReleaseEvent(event);
  const QPointF at = *press_;
  const bool dragged = dragging_;
  press_.reset();
  dragging_ = false;
  unsetCursor();
  if (dragged) return;
  if (const auto layer = mapLegendToggleAt(scene_, layout().legend, at, QFontMetricsF(font()))) {
    setLayerShown(*layer, !layerShown(*layer));
    return;
  }
  const int k = layout().data.contains(at) ? snapshotAt(scene_, transform(), at, kClickRadius) : -1;
  if (k >= 0) emit snapshotClicked(k, event->modifiers());
}

void MapView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) resetZoom();
}

void MapView::wheelEvent(QWheelEvent* event) {
  const int delta = event->angleDelta().y();
  if (delta == 0) return;
  const MapTransform t = transform();
  const double fitted = mapTransform(scene_, QRectF(rect())).scale;
  // One notch (120) zooms by sqrt(2); the zoom stays within [kMinMapZoom, kMaxMapZoom] of the fit.
  const double wanted = t.scale * std::pow(2.0, delta / 240.0);
  const double scale = std::clamp(wanted, kMinMapZoom * fitted, kMaxMapZoom * fitted);
  user_ = t.zoomedAround(event->position(), scale / t.scale);
  update();
  event->accept();
}

void MapView::leaveEvent(QEvent* event) {
  setHovered(-1, {});
  QWidget::leaveEvent(event);
}

void MapView::setHovered(int index, const QPoint& global) {
  if (index == hovered_) return;
  hovered_ = index;
  if (index >= 0) {
    const Snapshot& s = scene_.dataset->snapshots[static_cast<size_t>(index)];
    const Pose& g = *s.ground_truth;
    QString text = QString::fromStdString(s.id);
    if (!s.set.empty()) text += QStringLiteral(" (%1)").arg(QString::fromStdString(s.set));
    text += QStringLiteral("\nx %1 m, y %2 m, heading %3°")
                .arg(g.x, 0, 'f', 2)
                .arg(g.y, 0, 'f', 2)
                .arg(rad2deg(g.heading), 0, 'f', 1);
    QToolTip::showText(global, text, this);
  } else {
    QToolTip::hideText();
  }
  update();
  emit snapshotHovered(index);
}

}  // namespace hl
