#pragma once
// The VTK actors of the 3D view, independent of any window or OpenGL context: the home and
// current clouds, the match lines (one of them highlighted), the trajectory with small robot
// frames, the robot cursor and the frames of the pair. Everything is given in world
// coordinates; the scene only turns it into vtkPolyData. View3D hosts its renderer.
//
//   hl::VtkScene scene;
//   scene.setClouds(home_world_points, current_world_points);
//   scene.setMatchLines({{a, b}});
//   scene.attach(render_window);

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "dataset/view_cloud.h"
#include "geometry/pose.h"

class vtkRenderer;
class vtkRenderWindow;

namespace hl {

struct Segment3 {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  // m, world
  Eigen::Vector3d b = Eigen::Vector3d::Zero();  // m, world
};

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

// Background of the render area (dark grey), 0..255 per channel; tests count pixels that differ from it.
inline constexpr Rgb kSceneBackground{41, 41, 46};
// The current view's cloud is mixed with this colour so the two clouds can be told apart.
inline constexpr Rgb kCurrentTint{255, 140, 0};
// Colours of the lines (the 3D view's legend shows the same ones).
inline constexpr Rgb kSceneAxisColours[3] = {{230, 60, 60}, {60, 200, 60}, {70, 120, 255}};  // x, y, z
inline constexpr Rgb kMatchLineColour{90, 220, 120};
inline constexpr Rgb kSelectedLineColour{255, 235, 40};
inline constexpr Rgb kTrajectoryColour{200, 200, 210};

// `p` with its colour mixed towards `tint`: weight 0 keeps the image colour, 1 gives the tint.
CloudPoint tinted(CloudPoint p, Rgb tint, double weight);

class VtkScene {
 public:
  VtkScene();
  ~VtkScene();
  VtkScene(const VtkScene&) = delete;
  VtkScene& operator=(const VtkScene&) = delete;

  // The main renderer (clouds, trajectory, pair frames; its camera is the view's camera).
  vtkRenderer* renderer() const;
  // Adds the main renderer and the overlay (match lines, robot cursor; drawn on top) to `window`.
  void attach(vtkRenderWindow* window);

  // Both clouds in world coordinates, with their final colours.
  void setClouds(const std::vector<CloudPoint>& home, const std::vector<CloudPoint>& current);
  void setMatchLines(const std::vector<Segment3>& lines);
  // Index into the lines of setMatchLines drawn highlighted; -1 (or out of range) for none.
  void setSelectedLine(int index);
  // A polyline through the poses plus a small axes frame (x red, y green, z blue) at each.
  void setTrajectory(const std::vector<Pose>& poses);
  // The playback cursor: a larger frame; nullopt hides it.
  void setRobotPose(const std::optional<Pose>& pose);
  // Medium frames where the home and current views were taken.
  void setPairFrames(const std::vector<Pose>& poses);
  void setPointSize(float pixels);
  float pointSize() const { return point_size_; }
  // Looks at everything from behind-left and above, world Z up.
  void resetCamera();
  void clear();

  int pointCount() const { return point_count_; }
  int lineCount() const { return line_count_; }

 private:
  struct Layers;
  std::unique_ptr<Layers> layers_;
  std::vector<Segment3> lines_;
  int point_count_ = 0;
  int line_count_ = 0;
  float point_size_ = 2.0f;
};

}  // namespace hl
