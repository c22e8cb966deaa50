#include "screenshot.h"

#include <QCoreApplication>
#include <QPixmap>
#include <QTimer>
#include <cstdio>

#include "dataset/dataset.h"
#include "main_window.h"

namespace hl::gui {

namespace {
// Quitting is queued so it also works before app.exec() has started.
void quitLater(int code) {
  QMetaObject::invokeMethod(
      qApp, [code] { QCoreApplication::exit(code); }, Qt::QueuedConnection);
}
}  // namespace

ScreenshotOnReady::ScreenshotOnReady(MainWindow* window, QString file, bool expect_dataset, QElapsedTimer since,
                                     int timeout_ms)
    : QObject(window), window_(window), file_(std::move(file)), since_(since) {
  if (!expect_dataset) {
    shootSoon();
    return;
  }
  connect(window, &MainWindow::snapshotShown, this, [this] {
    if (!shown_ && since_.isValid())
      std::fprintf(stderr, "hominglab: first snapshot on screen after %lld ms\n", since_.elapsed());
    shown_ = true;
    readyIf();
  });
  connect(window, &MainWindow::resultsShown, this, [this] {
    if (!results_ && since_.isValid())
      std::fprintf(stderr, "hominglab: matches and homing vectors on screen after %lld ms\n", since_.elapsed());
    results_ = true;
    readyIf();
  });
  connect(window, &MainWindow::datasetOpened, this, [this] {
    const Dataset* ds = window_->dataset();
    if (ds && ds->snapshots.empty()) shootSoon();
    if (ds && ds->snapshots.size() < 2) results_ = true;  // no pair to match
  });
  QTimer::singleShot(timeout_ms, this, [this, timeout_ms] {
    if (done_) return;
    std::fprintf(stderr, "hominglab: --screenshot: nothing to show after %d ms\n", timeout_ms);
    QCoreApplication::exit(kTimedOut);
  });
}

void ScreenshotOnReady::failOnError(const QString& title, const QString& message) {
  std::fprintf(stderr, "hominglab: %s: %s\n", qPrintable(title), qPrintable(message));
  quitLater(kError);
}

void ScreenshotOnReady::readyIf() {
  if (shown_ && results_) shootSoon();
}

void ScreenshotOnReady::shootSoon() {
  if (done_) return;
  done_ = true;
  // One more turn of the event loop lets layouts and image fitting settle.
  QTimer::singleShot(200, this, &ScreenshotOnReady::shoot);
}

void ScreenshotOnReady::shoot() {
  if (!window_->grab().save(file_, "PNG")) {
    std::fprintf(stderr, "hominglab: --screenshot: cannot write %s\n", qPrintable(file_));
    QCoreApplication::exit(kCannotWrite);
    return;
  }
  std::fprintf(stderr, "hominglab: wrote %s\n", qPrintable(file_));
  QCoreApplication::exit(kSaved);
}

}  // namespace hl::gui
