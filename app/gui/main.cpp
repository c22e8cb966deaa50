// hominglab: the Qt6 workbench. All logic lives in hl_gui_app (testable); this only wires it.
#include <QApplication>
#include <QElapsedTimer>
#include <QIcon>
#include <QImageReader>
#include <QSettings>
#include <QTemporaryDir>
#include <cstdio>

#include "command_line.h"
#include "hominglab/version.h"
#include "main_window.h"
#include "screenshot.h"
#include "widgets/view3d.h"

namespace {

QIcon appIcon() {
  // Qt reads SVG only with the optional qt6-svg plugin; the PNG rendering always works.
  if (QImageReader::supportedImageFormats().contains("svg")) return QIcon(":/icons/hominglab.svg");
  return QIcon(":/icons/hominglab-256.png");
}

}  // namespace

int main(int argc, char** argv) {
  QElapsedTimer since_start;
  since_start.start();
  // Arguments are parsed before QApplication exists, so --help works without a display.
  QStringList args;
  for (int i = 0; i < argc; ++i) args << QString::fromLocal8Bit(argv[i]);
  const hl::gui::CommandLine cl = hl::gui::parseCommandLine(args);
  if (!cl.error.isEmpty()) {
    std::fprintf(stderr, "hominglab: %s\n\n%s", qPrintable(cl.error), qPrintable(cl.help_text));
    return 2;
  }
  if (cl.help || cl.version) {
    std::printf("%s", cl.help ? qPrintable(cl.help_text) : qPrintable(QString("hominglab %1\n").arg(hl::kVersion)));
    return 0;
  }

  // The 3D view's OpenGL 3.2 core surface must be the default before QApplication exists.
  hl::View3D::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("HomingLab");
  QApplication::setApplicationName("HomingLab");
  QApplication::setApplicationVersion(hl::kVersion);
  QApplication::setWindowIcon(appIcon());
  QGuiApplication::setDesktopFileName("hominglab");  // share/applications/hominglab.desktop: the shell's icon and name

  hl::gui::MainWindowOptions options;
  // Screenshots are reproducible: a throw-away settings file (no saved layout, no recent list
  // changes) and errors on stderr instead of dialogs nobody will click.
  QTemporaryDir scratch;
  std::unique_ptr<QSettings> scratch_settings;
  const bool screenshot = !cl.screenshot.isEmpty();
  if (screenshot) {
    scratch_settings = std::make_unique<QSettings>(scratch.filePath("settings.ini"), QSettings::IniFormat);
    options.settings = scratch_settings.get();
    options.restore_layout = false;
    options.error_sink = &hl::gui::ScreenshotOnReady::failOnError;
  }

  hl::gui::MainWindow window(options);
  if (screenshot) new hl::gui::ScreenshotOnReady(&window, cl.screenshot, !cl.dataset.isEmpty(), since_start);
  window.show();
  if (!cl.dataset.isEmpty()) window.openDataset(cl.dataset, cl.select, cl.load);
  return QApplication::exec();
}
