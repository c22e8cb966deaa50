#pragma once
// Plain QPainter drawing of a map scene (snapshot positions, home and current, homing
// vectors, a field quiver, a playback trajectory with the robot, its sonar histogram and
// travel heading) beside its legend (map_legend.h), shared by MapView and the exports: what the
// widget shows is what a PNG/SVG/PDF export contains. World frame: metres, y up, angles CCW from +x.
//
//   hl::MapScene scene;
//   scene.dataset = dataset;  scene.home = 4;  scene.field = rows;  scene.field_title = "alv";
//   hl::paintMap(painter, scene, QRectF(0, 0, 800, 600));
//   hl::MapTransform t = hl::mapTransform(scene, rect);
//   QPointF at = t.toScreen({pose.x, pose.y});
//
// The field quiver uses the CLI's colours (eval/field_report.h errorColour) and its arrow
// length (0.8 of the smaller grid spacing), so the GUI and `hominglab-cli field` agree.

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <QColor>
#include <QPainter>
#include <QPointF>
#include <QRectF>
#include <QString>

#include "dataset/dataset.h"
#include "eval/grid_field.h"
#include "playback/environment.h"
#include "playback/playback.h"
#include "widgets/map_legend.h"
#include "widgets/map_symbols.h"

namespace hl {

struct MapVector {
  QString label;         // method name, or "truth"
  double direction = 0;  // rad, world frame, CCW from +x
  QColor colour;
  bool truth = false;  // drawn dashed
};

struct MapScene {
  std::shared_ptr<const Dataset> dataset;  // snapshot positions (ground truth; snapshots without are not drawn)
  bool show_dataset = true;                // false: the dataset's layer (grid, snapshots, home, current, vectors)
                                           // is not drawn, e.g. under a world run, whose frame is not the dataset's
  std::vector<bool> visible;               // per snapshot (a set filter); empty = all; missing entries visible
  int home = -1, current = -1;             // snapshot indices, marked distinctly (home: ring, current: robot)
  std::vector<MapVector> vectors;          // unit-length arrows from the current snapshot's position, with a legend
  std::vector<FieldRow> field;             // quiver: an arrow per row with a direction, coloured by error
  QString field_title;
  std::shared_ptr<const PlaybackRun> run;  // trajectory: path polyline, step dots, collisions, home and start
  std::vector<MapSegment> run_map;         // obstacles/walls under the trajectory (grey)
  SonarConfig sonar;                       // beam directions for the histogram
  int cursor = -1;                         // playback step shown (robot, homing vector, sonar histogram); -1 none
  // Layers the legend's check boxes show or hide (map_legend.h).
  bool show_vectors = true, show_field = true, show_run = true;
};

// World <-> screen: screen = anchor + scale * (x - origin.x, origin.y - y), equal aspect, y up.
struct MapTransform {
  Eigen::Vector2d origin{0, 0};  // m, world point drawn at `anchor`
  QPointF anchor;                // px
  double scale = 1.0;            // px per m

  QPointF toScreen(const Eigen::Vector2d& world) const;
  Eigen::Vector2d toWorld(const QPointF& screen) const;
  // The same view scaled by `factor`, keeping the world point under `screen` in place.
  MapTransform zoomedAround(const QPointF& screen, double factor) const;
  MapTransform panned(const QPointF& delta) const;
  // The same view on a target rectangle of another size (exports of a zoomed widget).
  MapTransform refitted(const QRectF& from, const QRectF& to) const;
};

// World area of everything in the scene (hidden layers included, so a toggle does not move the view): snapshot
// positions (all with ground truth, so that a set filter does not move the view), the grid cells +- half a spacing,
// field positions, the run's path, home, start and map. A 2 m square around the origin when empty.
Eigen::AlignedBox2d mapExtent(const MapScene& scene);
// Fits mapExtent() centred in mapLayout(scene, target).data with a margin.
MapTransform mapTransform(const MapScene& scene, const QRectF& target);

// Draws the scene into `target` (background included) with mapTransform, or with `t`.
void paintMap(QPainter& painter, const MapScene& scene, const QRectF& target);
void paintMap(QPainter& painter, const MapScene& scene, const QRectF& target, const MapTransform& t);

// What an empty map says ("" when it draws something): no dataset, or no position to place.
QString mapEmptyText(const MapScene& scene);

int fieldArrowCount(const MapScene& scene);  // arrows paintMap draws for the field (rows with a direction; 0 hidden)
bool snapshotDrawn(const MapScene& scene, int index);  // has ground truth, is visible and the dataset is shown
int drawnSnapshotCount(const MapScene& scene);
// The drawn snapshot nearest to `screen` within `radius` px, or -1.
int snapshotAt(const MapScene& scene, const MapTransform& t, const QPointF& screen, double radius = 8.0);

}  // namespace hl
