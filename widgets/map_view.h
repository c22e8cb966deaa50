#pragma once
// The workbench's map (issue 7, panel 4): snapshot positions, home and current, the homing
// vectors at the current snapshot, a field quiver coloured by angular error, and a playback
// trajectory with the robot at the cursor step, its sonar histogram and travel heading.
// Drawing is map_painter.h's, so exports match the screen. Mouse: wheel zooms around the
// pointer, drag pans, double-click fits again; hovering a snapshot shows its id and position;
// a click on a layer's check box in the legend shows or hides that layer.
//
//   auto* map = new hl::MapView;
//   map->setDataset(dataset);
//   connect(map, &hl::MapView::snapshotClicked, this, [&](int k, Qt::KeyboardModifiers m) {
//     if (m & Qt::ShiftModifier) setHome(k); else setCurrent(k);
//   });
//   map->setField(rows_of_one_home_and_method, "alv, home g_4_8");
//   map->exportTo("field.svg", &error);

#include <memory>
#include <optional>
#include <vector>

#include <QImage>
#include <QPointF>
#include <QString>
#include <QWidget>

#include "widgets/map_painter.h"

namespace hl {

class MapView : public QWidget {
  Q_OBJECT

 public:
  explicit MapView(QWidget* parent = nullptr);

  void setDataset(std::shared_ptr<const Dataset> dataset);  // clears home, current, vectors, field, run
  void setVisibleSnapshots(std::vector<bool> visible);      // per snapshot; empty = all
  void setDatasetShown(bool shown);                         // MapScene::show_dataset
  // A layer's check box in the legend (also a click on it); a new field or run is shown.
  void setLayerShown(MapLayer layer, bool shown);
  bool layerShown(MapLayer layer) const { return mapLayerShown(scene_, layer); }
  MapLayout layout() const { return mapLayout(scene_, QRectF(rect())); }
  void setHome(int snapshot);     // -1 = none
  void setCurrent(int snapshot);  // -1 = none
  void setVectors(std::vector<MapVector> vectors);
  void setField(std::vector<FieldRow> rows, const QString& title);
  void clearField();
  void setRun(std::shared_ptr<const PlaybackRun> run, std::vector<MapSegment> map, SonarConfig sonar);
  void clearRun();  // and the cursor
  // The playback step shown; -1 hides the cursor; out of range is clamped to the run's steps.
  void setCursorStep(int step);
  int cursorStep() const { return scene_.cursor; }
  // Where the cursor robot is drawn in widget coordinates; (-1, -1) without a cursor.
  QPointF cursorScreenPosition() const;
  int fieldArrowCount() const { return hl::fieldArrowCount(scene_); }
  int drawnSnapshotCount() const { return hl::drawnSnapshotCount(scene_); }
  const MapScene& scene() const { return scene_; }
  // The world <-> widget transform in use (fitted, or the user's zoom and pan).
  MapTransform transform() const;

  QImage renderImage(QSize size) const;                      // the map as a raster (screenshots), fitted
  bool exportTo(const QString& path, QString* error) const;  // png/svg/pdf at the widget's size (min 800x600)
  void resetZoom();
  bool fitsWindow() const { return !user_; }

  QSize sizeHint() const override { return {480, 400}; }
  QSize minimumSizeHint() const override { return {160, 120}; }

 signals:
  // A click near a drawn snapshot position (within 8 px); the app: plain = current, Shift = home.
  void snapshotClicked(int index, Qt::KeyboardModifiers modifiers);
  void snapshotHovered(int index);  // -1 when none
  void layerToggled(hl::MapLayer layer, bool shown);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void setHovered(int index, const QPoint& global);

  MapScene scene_;
  std::optional<MapTransform> user_;  // set once the user zooms or pans
  int hovered_ = -1;
  std::optional<QPointF> press_;  // left-button press position, while held
  MapTransform drag_from_;        // the transform when the press began
  bool dragging_ = false;
};

}  // namespace hl
