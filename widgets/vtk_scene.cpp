#include "widgets/vtk_scene.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

namespace hl {

CloudPoint tinted(CloudPoint p, Rgb tint, double weight) {
  const double w = std::clamp(weight, 0.0, 1.0);
  auto mix = [w](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround((1.0 - w) * a + w * b));
  };
  p.r = mix(p.r, tint.r), p.g = mix(p.g, tint.g), p.b = mix(p.b, tint.b);
  return p;
}

namespace {

constexpr double kTrajectoryFrame = 0.12, kPairFrame = 0.3, kRobotFrame = 0.5;  // m, axis lengths

// One actor drawing one vtkPolyData whose colours come from its scalars, as given.
struct Layer {
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  Layer(vtkRenderer* renderer, bool cell_colours) {
    mapper->SetColorModeToDirectScalars();
    if (cell_colours) {
      mapper->SetScalarModeToUseCellData();
    } else {
      mapper->SetScalarModeToUsePointData();
    }
    mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
    actor->SetMapper(mapper);
    actor->GetProperty()->SetLighting(false);  // colours are data, not shaded surfaces
    renderer->AddActor(actor);
  }
  void set(vtkPolyData* data) {
    mapper->SetInputData(data);
    actor->SetVisibility(data->GetNumberOfCells() > 0);
  }
};

vtkSmartPointer<vtkUnsignedCharArray> colourArray(vtkIdType n) {
  auto c = vtkSmartPointer<vtkUnsignedCharArray>::New();
  c->SetName("colours");
  c->SetNumberOfComponents(3);
  c->SetNumberOfTuples(n);
  return c;
}

void setColour(vtkUnsignedCharArray* c, vtkIdType i, Rgb rgb) {
  c->SetTypedComponent(i, 0, rgb.r);
  c->SetTypedComponent(i, 1, rgb.g);
  c->SetTypedComponent(i, 2, rgb.b);
}

vtkSmartPointer<vtkPolyData> cloudData(const std::vector<CloudPoint>& a, const std::vector<CloudPoint>& b) {
  const auto n = static_cast<vtkIdType>(a.size() + b.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(n, n);
  auto colours = colourArray(n);
  vtkIdType i = 0;
  for (const auto* cloud : {&a, &b})
    for (const CloudPoint& p : *cloud) {
      points->SetPoint(i, p.position.x(), p.position.y(), p.position.z());
      setColour(colours, i, {p.r, p.g, p.b});
      verts->InsertNextCell(1, &i);
      ++i;
    }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetVerts(verts);
  data->GetPointData()->SetScalars(colours);
  return data;
}

// Coloured segments as line cells.
class SegmentBuilder {
 public:
  void add(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Rgb colour) {
    const vtkIdType ids[2] = {points_->InsertNextPoint(a.data()), points_->InsertNextPoint(b.data())};
    lines_->InsertNextCell(2, ids);
    colours_.push_back(colour);
  }
  // The three axes of a robot frame at `pose`, each `length` long.
  void addFrame(const Pose& pose, double length) {
    const Eigen::Matrix3d r = pose.rotation();
    for (int k = 0; k < 3; ++k) add(pose.translation(), pose.translation() + length * r.col(k), kSceneAxisColours[k]);
  }
  vtkSmartPointer<vtkPolyData> build() {
    auto colours = colourArray(static_cast<vtkIdType>(colours_.size()));
    for (size_t i = 0; i < colours_.size(); ++i) setColour(colours, static_cast<vtkIdType>(i), colours_[i]);
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(points_);
    data->SetLines(lines_);
    data->GetCellData()->SetScalars(colours);
    return data;
  }

 private:
  vtkNew<vtkPoints> points_;
  vtkNew<vtkCellArray> lines_;
  std::vector<Rgb> colours_;
};

}  // namespace

// Match lines and the robot cursor sit in an overlay renderer (window layer 1, same camera,
// own depth buffer): the lines join points on the clouds' surfaces and would otherwise vanish
// among the points they join.
struct VtkScene::Layers {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderer> overlay;
  Layer clouds{renderer, false};
  Layer trajectory{renderer, true};
  Layer pair{renderer, true};
  Layer lines{overlay, true};
  Layer selected{overlay, true};
  Layer robot{overlay, true};
};

VtkScene::VtkScene() : layers_(std::make_unique<Layers>()) {
  layers_->renderer->SetBackground(kSceneBackground.r / 255.0, kSceneBackground.g / 255.0, kSceneBackground.b / 255.0);
  layers_->renderer->SetBackgroundAlpha(1.0);  // opaque: Qt composites the widget's framebuffer by its alpha
  layers_->overlay->SetLayer(1);
  layers_->overlay->SetInteractive(false);  // mouse events go to the main renderer's camera...
  layers_->overlay->SetActiveCamera(layers_->renderer->GetActiveCamera());  // ...which both share
  layers_->clouds.actor->GetProperty()->SetPointSize(point_size_);
  layers_->lines.actor->GetProperty()->SetLineWidth(1.5f);
  layers_->selected.actor->GetProperty()->SetLineWidth(4.0f);
  layers_->trajectory.actor->GetProperty()->SetLineWidth(2.0f);
  layers_->pair.actor->GetProperty()->SetLineWidth(3.0f);
  layers_->robot.actor->GetProperty()->SetLineWidth(5.0f);
  resetCamera();
}

VtkScene::~VtkScene() = default;

vtkRenderer* VtkScene::renderer() const { return layers_->renderer; }

void VtkScene::attach(vtkRenderWindow* window) {
  window->SetNumberOfLayers(2);
  window->AddRenderer(layers_->renderer);
  window->AddRenderer(layers_->overlay);
}

void VtkScene::setClouds(const std::vector<CloudPoint>& home, const std::vector<CloudPoint>& current) {
  layers_->clouds.set(cloudData(home, current));
  point_count_ = static_cast<int>(home.size() + current.size());
}

void VtkScene::setMatchLines(const std::vector<Segment3>& lines) {
  lines_ = lines;
  line_count_ = static_cast<int>(lines.size());
  setSelectedLine(-1);
}

void VtkScene::setSelectedLine(int index) {
  // The selected line is left out of the plain layer: drawn twice at the same depth, the
  // highlight would lose the depth test to the plain line.
  SegmentBuilder plain, selected;
  for (size_t i = 0; i < lines_.size(); ++i) {
    if (static_cast<int>(i) == index) {
      selected.add(lines_[i].a, lines_[i].b, kSelectedLineColour);
    } else {
      plain.add(lines_[i].a, lines_[i].b, kMatchLineColour);
    }
  }
  layers_->lines.set(plain.build());
  layers_->selected.set(selected.build());
}

void VtkScene::setTrajectory(const std::vector<Pose>& poses) {
  SegmentBuilder b;
  for (size_t i = 0; i + 1 < poses.size(); ++i)
    b.add(poses[i].translation(), poses[i + 1].translation(), kTrajectoryColour);
  for (const Pose& p : poses) b.addFrame(p, kTrajectoryFrame);
  layers_->trajectory.set(b.build());
}

void VtkScene::setRobotPose(const std::optional<Pose>& pose) {
  SegmentBuilder b;
  if (pose) b.addFrame(*pose, kRobotFrame);
  layers_->robot.set(b.build());
}

void VtkScene::setPairFrames(const std::vector<Pose>& poses) {
  SegmentBuilder b;
  for (const Pose& p : poses) b.addFrame(p, kPairFrame);
  layers_->pair.set(b.build());
}

void VtkScene::setPointSize(float pixels) {
  point_size_ = std::clamp(pixels, 1.0f, 20.0f);
  layers_->clouds.actor->GetProperty()->SetPointSize(point_size_);
}

void VtkScene::resetCamera() {
  vtkCamera* camera = layers_->renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(-1.0, -0.8, 0.9);  // only the direction matters: ResetCamera fits the distance
  camera->SetViewUp(0.0, 0.0, 1.0);
  layers_->renderer->ResetCamera();
}

void VtkScene::clear() {
  setClouds({}, {});
  setMatchLines({});
  setTrajectory({});
  setRobotPose(std::nullopt);
  setPairFrames({});
}

}  // namespace hl
