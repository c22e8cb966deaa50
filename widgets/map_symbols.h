#pragma once
// The map's symbols, drawn by the map itself and by its legend with the same code, so the
// legend shows exactly what the map draws. Screen coordinates (px); angles are world angles
// (CCW from +x, y up), turned into screen directions here.
//
//   hl::drawMapArrow(p, tail, tip, colour, 2.2, 10);
//   hl::drawMapRobot(p, at, heading, hl::kMapCursorColour);

#include <QColor>
#include <QPainter>
#include <QPointF>

namespace hl {

// Colours of the scene's elements (tests look for them in renders).
inline const QColor kMapSnapshotColour{59, 111, 182};
inline const QColor kMapTrackColour{148, 103, 189};
inline const QColor kMapCollisionColour{214, 39, 40};
inline const QColor kMapFailedColour{153, 153, 153};
inline const QColor kMapCursorColour{23, 190, 207};  // the robot at the playback cursor
inline const QColor kMapTravelColour{44, 160, 44};   // the chosen travel heading
inline const QColor kMapHomeColour{0, 0, 0};
inline const QColor kMapCurrentRobotColour{255, 127, 14};
inline const QColor kMapRunHomeColour{44, 160, 44};
inline const QColor kMapWallColour{150, 150, 150};
inline const QColor kMapSonarEchoColour{230, 130, 40};
inline const QColor kMapHistogramColour{214, 39, 40, 90};
inline const QColor kMapValleyColour{44, 160, 44, 160};
QColor mapErrorColour(double error);  // eval/field_report.h errorColour() as a QColor

inline constexpr double kMapSnapshotRadius = 3.0;  // px
inline constexpr double kMapRobotRadius = 7.0;     // px

// Screen direction of a world angle (y up in the world, down on the screen).
QPointF mapScreenDirection(double angle);
// A line with a filled triangular head at `tip`, `head` px long.
void drawMapArrow(QPainter& p, const QPointF& tail, const QPointF& tip, const QColor& colour, double width, double head,
                  bool dashed = false);
void drawMapCross(QPainter& p, const QPointF& c, double r, const QColor& colour, double width);
// A disc with a heading tick: the robot.
void drawMapRobot(QPainter& p, const QPointF& c, double heading, const QColor& fill);
void drawMapHome(QPainter& p, const QPointF& c);      // the dataset's home: a ring with a dot
void drawMapSnapshot(QPainter& p, const QPointF& c);  // a snapshot position: a dot
void drawMapRunStart(QPainter& p, const QPointF& c);  // a run's start: a square
void drawMapRunHome(QPainter& p, const QPointF& c);   // a run's home: a green ring

}  // namespace hl
