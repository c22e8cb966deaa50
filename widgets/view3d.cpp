#include "widgets/view3d.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QOpenGLWidget>
#include <QPainter>
#include <QPushButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QSurfaceFormat>
#include <QTextDocumentFragment>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <functional>

#include <vtkNew.h>

#include "dataset/view_cloud.h"
#include "widgets/vtk_gl_area.h"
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
      empty_(new QLabel(this)),  // a child even without OpenGL, where it stays hidden
      legend_(new QLabel),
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
          updateEmptyState();
        },
        nullptr);
    // The empty state lies over the render area (one grid cell), so the frame itself stays
    // what VTK drew and the area keeps its size.
    auto* area = new QWidget;
    auto* cell = new QGridLayout(area);
    cell->setContentsMargins(0, 0, 0, 0);
    cell->addWidget(gl_, 0, 0);
    cell->addWidget(empty_, 0, 0, Qt::AlignCenter);
    stack_->addWidget(area);
    stack_->setCurrentWidget(area);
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
  layout->addWidget(legend_);

  empty_->setObjectName("emptyState");
  empty_->setWordWrap(true);
  empty_->setAlignment(Qt::AlignCenter);
  empty_->setMargin(12);
  empty_->setStyleSheet("color: #dcdcdc; background: transparent;");
  legend_->setObjectName("legend");
  legend_->setWordWrap(true);
  legend_->setContentsMargins(6, 2, 6, 2);
  auto swatch = [](Rgb c, const char* glyph) {
    return QString("<span style='color:%1'>%2</span>").arg(QColor(c.r, c.g, c.b).name(), glyph);
  };
  legend_->setText(tr("%1 home cloud (image colours) &nbsp; %2 current cloud (tinted orange) &nbsp; %3 match "
                      "&nbsp; %4 selected match &nbsp; %5 trajectory &nbsp; robot and view frames: %6 x %7 y %8 z")
                       .arg(swatch({128, 128, 128}, "&#9632;"), swatch(kCurrentTint, "&#9632;"),
                            swatch(kMatchLineColour, "&#9472;&#9472;"), swatch(kSelectedLineColour, "&#9472;&#9472;"),
                            swatch(kTrajectoryColour, "&#9472;&#9472;"), swatch(kSceneAxisColours[0], "&#9472;"),
                            swatch(kSceneAxisColours[1], "&#9472;"), swatch(kSceneAxisColours[2], "&#9472;")));
  updateEmptyState();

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
  pair_ids_ = QString::fromStdString(home_snapshot.id + " and " + current_snapshot.id);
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
  updateEmptyState();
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
  has_path_ = !poses.empty();
  scene_->setTrajectory(poses);
  updateEmptyState();
  render();
}

void View3D::setRobotPose(std::optional<Pose> pose) {
  has_robot_ = pose.has_value();
  scene_->setRobotPose(pose);
  updateEmptyState();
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
  pair_ids_.clear();
  has_path_ = has_robot_ = false;
  scene_->clear();
  scene_->resetCamera();
  updateEmptyState();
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

QString View3D::emptyText() const { return gl_ && empty_->isVisibleTo(this) ? empty_->text() : QString(); }

QString View3D::legendText() const { return QTextDocumentFragment::fromHtml(legend_->text()).toPlainText(); }

void View3D::updateEmptyState() {
  const bool nothing = pointCount() == 0 && !has_path_ && !has_robot_;
  if (pair_ids_.isEmpty())
    empty_->setText(
        tr("Nothing to show in 3D yet: choose a home and a current snapshot with depth, or run a playback."));
  else
    empty_->setText(tr("No depth in %1: their views carry no depth or 3D points, so there is nothing to place "
                       "in 3D. The matches are in the centre view.")
                        .arg(pair_ids_));
  empty_->setVisible(nothing && gl_ != nullptr);  // without OpenGL the message page says why
  legend_->setVisible(!nothing && gl_ != nullptr);
}

QImage View3D::exportImage() {
  const QImage frame = grabImage();
  if (frame.isNull()) return {};
  const qreal dpr = frame.devicePixelRatio();
  const QSize legend = legend_->isVisible() ? legend_->size() * dpr : QSize();
  QImage out(frame.width(), frame.height() + legend.height(), QImage::Format_RGB32);
  out.fill(palette().color(QPalette::Window));
  QPainter p(&out);
  p.drawImage(0, 0, frame);
  if (!legend.isEmpty()) {
    p.scale(dpr, dpr);
    legend_->render(&p, QPoint(0, static_cast<int>(frame.height() / dpr)), QRegion(), QWidget::DrawChildren);
  }
  return out;
}

void View3D::render() {
  if (gl_) gl_->update();
}

}  // namespace hl
