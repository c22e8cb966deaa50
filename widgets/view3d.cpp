#include "widgets/view3d.h"

#include <QCheckBox>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QSurfaceFormat>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <functional>

#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>

#include "dataset/view_cloud.h"
#include "widgets/vtk_scene.h"

namespace hl {

namespace {

constexpr double kCurrentTintWeight = 0.35;
constexpr double kSideBySideGap = 1.0;  // m, between the clouds when there is no ground truth

CloudOptions displayCloudOptions() {
  CloudOptions o;
  o.stride = 2;
  o.max_depth = 8.0;
  return o;
}

}  // namespace

bool openGLUsable(const QString& platform_name, std::optional<std::pair<int, int>> context_version) {
  // The offscreen and minimal platforms give QOpenGLWidget no context even where a bare
  // QOpenGLContext can be made (offscreen over GLX), so they are refused by name.
  if (platform_name == QLatin1String("offscreen") || platform_name == QLatin1String("minimal")) return false;
  return context_version && *context_version >= std::make_pair(3, 2);
}

bool probeOpenGL() {
  if (!qobject_cast<QGuiApplication*>(QCoreApplication::instance())) return false;
  const QString platform = QGuiApplication::platformName();
  if (!openGLUsable(platform, std::make_pair(99, 0))) return false;  // refused by platform alone
  QOpenGLContext context;
  if (!context.create()) return openGLUsable(platform, std::nullopt);
  QOffscreenSurface surface;
  surface.setFormat(context.format());
  surface.create();
  if (!surface.isValid() || !context.makeCurrent(&surface)) return openGLUsable(platform, std::nullopt);
  const QSurfaceFormat f = context.format();
  context.doneCurrent();
  return openGLUsable(platform, std::make_pair(f.majorVersion(), f.minorVersion()));
}

// A QOpenGLWidget that lets VTK draw into it: VTK gets Qt's context (it owns none), renders
// into its own framebuffer and blits the frame into the widget's, which is bound during paintGL.
class VtkGlArea : public QOpenGLWidget {
 public:
  VtkGlArea(VtkScene& scene, std::function<void(const QString&)> on_failure, QWidget* parent)
      : QOpenGLWidget(parent), on_failure_(std::move(on_failure)) {
    setMinimumSize(160, 120);
    setFocusPolicy(Qt::StrongFocus);
    scene.attach(window_);
    window_->SetOwnContext(false);
    window_->SetFrameBlitModeToBlitToCurrent();
    window_->SetReadyForRendering(false);  // only inside paintGL, where the context is current
    window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &VtkGlArea::onMakeCurrent);
    window_->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &VtkGlArea::onIsCurrent);
    interactor_->SetRenderWindow(window_);
    interactor_->SetInteractorStyle(style_);
    interactor_->EnableRenderOff();  // VTK asks for renders while interacting; Qt schedules them (update())
    // Not Initialize(): it would Start() the window outside paintGL. Enabling is all events need.
    interactor_->Enable();
  }

  ~VtkGlArea() override {
    if (initialized_) {
      makeCurrent();
      window_->Finalize();  // releases VTK's GL resources while Qt's context still exists
      doneCurrent();
    }
    window_->RemoveAllObservers();
  }

 protected:
  void initializeGL() override {
    QOpenGLContext* ctx = context();
    if (!ctx || !ctx->isValid() || ctx->format().version() < qMakePair(3, 2)) {
      if (on_failure_) on_failure_(tr("The 3D view needs OpenGL 3.2; this display offers none."));
      return;
    }
    window_->OpenGLInitContext();
    initialized_ = true;
  }

  void paintGL() override {
    if (!initialized_) return;
    const double dpr = devicePixelRatioF();
    const int w = static_cast<int>(std::lround(width() * dpr)), h = static_cast<int>(std::lround(height() * dpr));
    window_->SetSize(w, h);
    interactor_->SetSize(w, h);
    window_->SetReadyForRendering(true);
    window_->Render();
    window_->SetReadyForRendering(false);
  }

  void mousePressEvent(QMouseEvent* e) override { forwardButton(e, true); }
  void mouseReleaseEvent(QMouseEvent* e) override { forwardButton(e, false); }
  void mouseMoveEvent(QMouseEvent* e) override {
    setEventPosition(e->position(), e->modifiers());
    interactor_->InvokeEvent(vtkCommand::MouseMoveEvent);
    update();
  }
  void wheelEvent(QWheelEvent* e) override {
    setEventPosition(e->position(), e->modifiers());
    const int dy = e->angleDelta().y();
    if (dy != 0)
      interactor_->InvokeEvent(dy > 0 ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent);
    e->accept();
    update();
  }

 private:
  void setEventPosition(QPointF pos, Qt::KeyboardModifiers mods) {
    const double dpr = devicePixelRatioF();
    interactor_->SetSize(static_cast<int>(std::lround(width() * dpr)), static_cast<int>(std::lround(height() * dpr)));
    interactor_->SetEventInformationFlipY(static_cast<int>(std::lround(pos.x() * dpr)),
                                          static_cast<int>(std::lround(pos.y() * dpr)),
                                          (mods & Qt::ControlModifier) ? 1 : 0, (mods & Qt::ShiftModifier) ? 1 : 0);
  }

  void forwardButton(QMouseEvent* e, bool press) {
    setEventPosition(e->position(), e->modifiers());
    unsigned long event = 0;
    switch (e->button()) {
      case Qt::LeftButton: event = press ? vtkCommand::LeftButtonPressEvent : vtkCommand::LeftButtonReleaseEvent; break;
      case Qt::MiddleButton:
        event = press ? vtkCommand::MiddleButtonPressEvent : vtkCommand::MiddleButtonReleaseEvent;
        break;
      case Qt::RightButton:
        event = press ? vtkCommand::RightButtonPressEvent : vtkCommand::RightButtonReleaseEvent;
        break;
      default: return;
    }
    interactor_->InvokeEvent(event);
    update();
  }

  void onMakeCurrent(vtkObject*, unsigned long, void*) {
    // Inside paintGL the context is already current with the widget's framebuffer bound;
    // makeCurrent() would rebind it under VTK's feet.
    if (QOpenGLContext::currentContext() != context()) makeCurrent();
  }
  void onIsCurrent(vtkObject*, unsigned long, void* call_data) {
    *static_cast<bool*>(call_data) = context() && QOpenGLContext::currentContext() == context();
  }

  vtkNew<vtkGenericOpenGLRenderWindow> window_;
  vtkNew<vtkGenericRenderWindowInteractor> interactor_;
  vtkNew<vtkInteractorStyleTrackballCamera> style_;
  std::function<void(const QString&)> on_failure_;
  bool initialized_ = false;
};

Eigen::Vector3d View3D::Placement::toWorld(const Eigen::Vector3d& p, bool levelled) const {
  const Eigen::Vector3d q = (levelled && imu) ? levelPoint(p, *imu) : p;
  return planar.robotToWorld(q) + offset;
}

void View3D::setDefaultSurfaceFormat() {
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setVersion(3, 2);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setDepthBufferSize(24);
  f.setStencilBufferSize(8);
  f.setSamples(0);
  f.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  QSurfaceFormat::setDefaultFormat(f);
}

View3D::View3D(QWidget* parent)
    : QWidget(parent),
      scene_(std::make_unique<VtkScene>()),
      stack_(new QStackedWidget),
      message_(new QLabel),
      levelled_box_(new QCheckBox(tr("Levelled"))),
      point_size_(new QSpinBox) {
  auto* toolbar = new QHBoxLayout;
  toolbar->setContentsMargins(4, 2, 4, 2);
  levelled_box_->setToolTip(tr("Rotate each cloud by its snapshot's IMU roll and pitch (gravity-aligned)"));
  auto* reset = new QPushButton(tr("Reset view"));
  point_size_->setRange(1, 10);
  point_size_->setValue(static_cast<int>(scene_->pointSize()));
  point_size_->setPrefix(tr("Point size "));
  toolbar->addWidget(levelled_box_);
  toolbar->addWidget(reset);
  toolbar->addWidget(point_size_);
  toolbar->addStretch(1);

  message_->setAlignment(Qt::AlignCenter);
  message_->setWordWrap(true);
  stack_->addWidget(message_);
  if (probeOpenGL()) {
    gl_ = new VtkGlArea(
        *scene_,
        [this](const QString& why) {
          // The context failed after all: fall back to the message (the area is dropped later,
          // not inside its own initializeGL).
          message_->setText(why);
          stack_->setCurrentWidget(message_);
          if (gl_) gl_->deleteLater();
          gl_ = nullptr;
        },
        nullptr);
    stack_->addWidget(gl_);
    stack_->setCurrentWidget(gl_);
  } else {
    message_->setText(
        tr("3D view unavailable: no OpenGL on the \"%1\" platform (run on a display, e.g. under xvfb-run).")
            .arg(QGuiApplication::platformName()));
    stack_->setCurrentWidget(message_);
  }

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addLayout(toolbar);
  layout->addWidget(stack_, 1);

  connect(levelled_box_, &QCheckBox::toggled, this, &View3D::setLevelled);
  connect(reset, &QPushButton::clicked, this, &View3D::resetCamera);
  connect(point_size_, &QSpinBox::valueChanged, this, &View3D::setPointSize);
}

View3D::~View3D() {
  delete gl_;  // its render window releases GL resources before the scene's actors go
}

void View3D::setPair(const View& home, const Snapshot& home_snapshot, const View& current,
                     const Snapshot& current_snapshot) {
  home_ = home;
  current_ = current;
  const bool truth = home_snapshot.ground_truth && current_snapshot.ground_truth;
  auto planar = [truth](const Snapshot& s) {
    Pose p;
    if (truth)
      p = Pose{.x = s.ground_truth->x,
               .y = s.ground_truth->y,
               .heading = s.ground_truth->heading,
               .tilt = {},
               .z = s.ground_truth->z};
    return p;
  };
  home_place_ = {planar(home_snapshot), home_snapshot.imu, Eigen::Vector3d::Zero()};
  current_place_ = {planar(current_snapshot), current_snapshot.imu, Eigen::Vector3d::Zero()};
  if (!truth) {
    // Side by side along +Y: the home cloud's Y extent (raw, which contains the levelled one
    // closely enough for spacing) plus a gap.
    double ymin = 0.0, ymax = 0.0;
    bool any = false;
    for (const CloudPoint& c : viewCloud(home, displayCloudOptions())) {
      const double y = c.position.y();
      ymin = any ? std::min(ymin, y) : y, ymax = any ? std::max(ymax, y) : y, any = true;
    }
    current_place_.offset = Eigen::Vector3d(0.0, (ymax - ymin) + kSideBySideGap, 0.0);
  }
  Pose current_frame = current_place_.planar;
  current_frame.x += current_place_.offset.x(), current_frame.y += current_place_.offset.y();
  scene_->setPairFrames({home_place_.planar, current_frame});
  rebuildClouds();
  rebuildLines();
  scene_->resetCamera();
  render();
}

void View3D::rebuildClouds() {
  if (!home_ || !current_) {
    scene_->setClouds({}, {});
    return;
  }
  auto place = [this](const View& view, const Placement& where, bool tint) {
    std::vector<CloudPoint> cloud = viewCloud(view, displayCloudOptions());
    for (CloudPoint& c : cloud) {
      c.position = where.toWorld(c.position.cast<double>(), levelled_).cast<float>();
      if (tint) c = tinted(c, kCurrentTint, kCurrentTintWeight);
    }
    return cloud;
  };
  scene_->setClouds(place(*home_, home_place_, false), place(*current_, current_place_, true));
}

void View3D::setMatches(std::vector<Correspondence> matches) {
  matches_ = std::move(matches);
  selected_ = -1;
  rebuildLines();
  render();
}

void View3D::rebuildLines() {
  std::vector<Segment3> lines;
  line_of_match_.assign(matches_.size(), -1);
  if (home_ && current_) {
    for (size_t i = 0; i < matches_.size(); ++i) {
      const auto a = pointOf(matches_[i].home), b = pointOf(matches_[i].current);
      if (!a || !b) continue;
      line_of_match_[i] = static_cast<int>(lines.size());
      lines.push_back({home_place_.toWorld(*a, levelled_), current_place_.toWorld(*b, levelled_)});
    }
  }
  scene_->setMatchLines(lines);
  const bool valid = selected_ >= 0 && selected_ < static_cast<int>(line_of_match_.size());
  scene_->setSelectedLine(valid ? line_of_match_[static_cast<size_t>(selected_)] : -1);
}

void View3D::selectMatch(int index) {
  selected_ = index;
  const bool valid = index >= 0 && index < static_cast<int>(line_of_match_.size());
  scene_->setSelectedLine(valid ? line_of_match_[static_cast<size_t>(index)] : -1);
  render();
}

void View3D::setTrajectory(std::vector<Pose> poses) {
  scene_->setTrajectory(poses);
  render();
}

void View3D::setRobotPose(std::optional<Pose> pose) {
  scene_->setRobotPose(pose);
  render();
}

void View3D::setLevelled(bool levelled) {
  if (levelled_box_->isChecked() != levelled) levelled_box_->setChecked(levelled);  // re-enters via toggled
  if (levelled_ == levelled) return;
  levelled_ = levelled;
  rebuildClouds();
  rebuildLines();
  render();
}

void View3D::setPointSize(int pixels) {
  const int p = std::clamp(pixels, 1, 10);
  if (point_size_->value() != p) point_size_->setValue(p);
  scene_->setPointSize(static_cast<float>(p));
  render();
}

int View3D::pointSize() const { return static_cast<int>(scene_->pointSize()); }

void View3D::clear() {
  home_.reset();
  current_.reset();
  matches_.clear();
  line_of_match_.clear();
  selected_ = -1;
  scene_->clear();
  scene_->resetCamera();
  render();
}

void View3D::resetCamera() {
  scene_->resetCamera();
  render();
}

QImage View3D::grabImage() {
  if (!gl_) return {};
  return gl_->grabFramebuffer();
}

int View3D::pointCount() const { return scene_->pointCount(); }
int View3D::lineCount() const { return scene_->lineCount(); }
QString View3D::messageText() const { return gl_ ? QString() : message_->text(); }

void View3D::render() {
  if (gl_) gl_->update();
}

}  // namespace hl
