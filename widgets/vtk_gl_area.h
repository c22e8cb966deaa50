#pragma once
// The render area of the 3D view: a QOpenGLWidget that lets VTK draw into it. VTK gets Qt's
// context (it owns none), renders into its own framebuffer and blits the frame into the
// widget's, which is bound during paintGL; mouse and wheel events go to VTK's trackball
// interactor. Private to hl_view3d (View3D hosts it).

#include <cmath>
#include <functional>

#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLWidget>
#include <QWheelEvent>

#include "widgets/vtk_scene.h"

namespace hl {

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

}  // namespace hl
