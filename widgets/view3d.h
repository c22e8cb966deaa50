#pragma once
// The 3D view: the home and current views' depth as coloured point clouds placed in the
// world, the match lines between them, the trajectory and the robot cursor. VTK renders
// into a Qt6 QOpenGLWidget hosted here directly (docs/architecture.md "VTK inside Qt6": Debian's
// VTK Qt module is Qt5-only). Mouse: left orbits, middle (or shift+left) pans, right and the
// wheel zoom. Where OpenGL is unavailable (QT_QPA_PLATFORM=offscreen) it shows a message
// instead and keeps accepting data. A legend row under the render area names the clouds and
// lines; with nothing to draw (no pair yet, or a pair without depth) the area says so.
//
//   int main(int argc, char** argv) {
//     hl::View3D::setDefaultSurfaceFormat();   // before the QApplication
//     QApplication app(argc, argv);
//     hl::View3D view;
//     view.setPair(home_view, home_snapshot, current_view, current_snapshot);
//
// Placement: when both snapshots have ground truth, each cloud is placed by its snapshot's
// planar pose (x, y, heading, z; the true tilt is not applied, so the raw clouds show what the
// tilted sensor saw). Levelled mode rotates each cloud by its snapshot's IMU roll and pitch
// first (no IMU: left as is). Without ground truth on either, both views sit at the origin
// and the current one is shifted along world +Y by the home cloud's Y extent plus 1 m, so
// the two clouds stand side by side.

#include <QImage>
#include <QString>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "dataset/snapshot.h"
#include "dataset/view.h"
#include "homing/correspondence.h"

class QCheckBox;
class QLabel;
class QSpinBox;
class QStackedWidget;

namespace hl {

class VtkScene;
class VtkGlArea;

// Whether a platform and the probed OpenGL context (its major, minor version; nullopt when
// none could be made current) can host the 3D view: never on "offscreen" or "minimal", and
// only with OpenGL 3.2 or newer.
bool openGLUsable(const QString& platform_name, std::optional<std::pair<int, int>> context_version);
// Probes the running QGuiApplication (creates and drops a context on an offscreen surface).
bool probeOpenGL();

class View3D : public QWidget {
  Q_OBJECT

 public:
  explicit View3D(QWidget* parent = nullptr);
  ~View3D() override;

  // Call before constructing the QApplication (main() and the test do): OpenGL 3.2 core profile default format.
  static void setDefaultSurfaceFormat();
  bool hasOpenGL() const { return gl_ != nullptr; }  // false when it shows the "no OpenGL" message instead

  // Placement as in the header comment. Throws std::invalid_argument (from viewCloud) for a view
  // whose image does not match its depth.
  void setPair(const View& home, const Snapshot& home_snapshot, const View& current, const Snapshot& current_snapshot);
  // Lines joining home.point and current.point (world frame, through each view's placement),
  // only where both have a point.
  void setMatches(std::vector<Correspondence> matches);
  void selectMatch(int index);  // index into the matches: highlighted line; -1 none
  void setTrajectory(std::vector<Pose> poses);
  void setRobotPose(std::optional<Pose> pose);
  // Raw (sensor frame) vs IMU-levelled clouds; the toolbar's "Levelled" checkbox.
  void setLevelled(bool levelled);
  bool levelled() const { return levelled_; }
  void setPointSize(int pixels);  // the toolbar's point size, 1..10
  int pointSize() const;
  void clear();
  void resetCamera();
  QImage grabImage();    // the rendered frame (null image without OpenGL)
  QImage exportImage();  // the frame with the legend under it, as File > Export writes it
  // Why the render area is empty ("" while it shows something, or without OpenGL).
  QString emptyText() const;
  QString legendText() const;  // the legend's words (no markup)

  int pointCount() const;  // points currently in the scene (tests)
  int lineCount() const;   // match lines in the scene
  bool hasTrajectory() const { return has_path_; }
  QString messageText() const;  // the message shown instead of the render area ("" with OpenGL)

 private:
  // Where one view's robot-frame points go in the world.
  struct Placement {
    Pose planar;                                       // x, y, heading, z only
    std::optional<Tilt> imu;                           // applied in levelled mode
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // m, world
    Eigen::Vector3d toWorld(const Eigen::Vector3d& p, bool levelled) const;
  };
  void rebuildClouds();
  void rebuildLines();
  void render();
  void updateEmptyState();

  std::unique_ptr<VtkScene> scene_;
  QStackedWidget* stack_;
  QLabel* message_;
  QLabel* empty_;     // over the render area when it has nothing to draw
  QLabel* legend_;    // under it
  QString pair_ids_;  // "home and g_0_0": which pair has no depth
  bool has_path_ = false, has_robot_ = false;
  VtkGlArea* gl_ = nullptr;
  QCheckBox* levelled_box_;
  QSpinBox* point_size_;
  bool levelled_ = false;
  std::optional<View> home_, current_;
  Placement home_place_, current_place_;
  std::vector<Correspondence> matches_;
  std::vector<int> line_of_match_;  // line index per match, -1 where it has no line
  int selected_ = -1;
};

}  // namespace hl
