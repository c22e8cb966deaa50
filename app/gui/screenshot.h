#pragma once
// `hominglab --screenshot FILE.png`: once the window shows the dataset and its first
// snapshot (or right away when no dataset was asked for), grab the window into a PNG and
// quit. Any reported error, or a stall, quits with a non-zero code instead.
//
//   hl::gui::ScreenshotOnReady shot(&window, "gui.png", /*expect_dataset=*/true);
//   return app.exec();

#include <QObject>
#include <QString>

namespace hl::gui {

class MainWindow;

class ScreenshotOnReady : public QObject {
  Q_OBJECT

 public:
  // Exit codes of the application in screenshot mode.
  static constexpr int kSaved = 0, kError = 1, kCannotWrite = 3, kTimedOut = 4;

  ScreenshotOnReady(MainWindow* window, QString file, bool expect_dataset, int timeout_ms = 120000);

  // The error sink to give the window: prints to stderr and quits with kError.
  static void failOnError(const QString& title, const QString& message);

 private:
  void shootSoon();
  void shoot();

  MainWindow* window_;
  QString file_;
  bool done_ = false;
};

}  // namespace hl::gui
