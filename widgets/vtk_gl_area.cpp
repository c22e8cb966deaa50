#include "widgets/vtk_gl_area.h"

#include <QGuiApplication>
#include <QOffscreenSurface>

#include "widgets/view3d.h"

namespace hl {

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

}  // namespace hl
