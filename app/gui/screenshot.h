#pragma once
// `hominglab --screenshot FILE.png`: once the window shows the dataset, its first snapshot
// and (with two or more snapshots) the default pair's matches and homing vectors, or right
// away when no dataset was asked for, grab the window into a PNG and quit. Any reported error, or a stall, quits with a
// non-zero code instead.
//
//   hl::gui::ScreenshotOnReady shot(&window, "gui.png", /*expect_dataset=*/true);
//   return app.exec();

#include <QElapsedTimer>
#include <QObject>
#include <QString>

namespace hl::gui {

class MainWindow;

class ScreenshotOnReady : public QObject {
  Q_OBJECT

 public:
  // Exit codes of the application in screenshot mode.
  static constexpr int kSaved = 0, kError = 1, kCannotWrite = 3, kTimedOut = 4;

  // `since` runs from the program's start: the time to the first snapshot on screen and to
  // the first results is printed to stderr (the startup time the README quotes).
  ScreenshotOnReady(MainWindow* window, QString file, bool expect_dataset, QElapsedTimer since = {},
                    int timeout_ms = 120000);

  // The error sink to give the window: prints to stderr and quits with kError.
  static void failOnError(const QString& title, const QString& message);

 private:
  void shootSoon();
  void shoot();

  void readyIf();

  MainWindow* window_;
  QString file_;
  QElapsedTimer since_;
  bool shown_ = false, results_ = false;
  bool done_ = false;
};

}  // namespace hl::gui
