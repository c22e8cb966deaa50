#pragma once
// The main window under test: a fresh window per test with its own settings, feature cache and
// error list, and the waits and checks the workbench tests share. Screenshots of panels go to
// $HOMINGLAB_SCREENSHOT_DIR (the build's screenshots/).
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include <QCoreApplication>
#include <QDockWidget>
#include <QPixmap>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QStringList>

#include "dataset/load.h"
#include "homing/registry.h"
#include "main_window.h"
#include "pipeline/pair_matching.h"
#include "testing.h"
#include "widgets/correspondence_view.h"
#include "widgets/options_panel.h"
#include "widgets/results_table.h"
#include "workbench.h"

namespace hl::gui {

inline constexpr int kWaitMs = 120000;  // generous: CI machines are shared, and SIFT on a strip takes a while

inline QString q(const std::filesystem::path& p) { return QString::fromStdString(p.string()); }

inline std::filesystem::path sourceRoot() {
  const char* root = std::getenv("HOMINGLAB_SOURCE_ROOT");
  return root ? std::filesystem::path(root) : std::filesystem::current_path();
}

struct WorkbenchFixture : ::testing::Test {
  test::TempDir tmp;
  QSettings settings{q(tmp.path() / "settings.ini"), QSettings::IniFormat};
  QStringList errors;
  std::unique_ptr<MainWindow> window;

  void SetUp() override {
    MainWindowOptions o;
    o.settings = &settings;
    o.restore_layout = false;
    o.cache_path = q(tmp.path() / "features.sqlite");
    o.error_sink = [this](const QString&, const QString& message) { errors << message; };
    window = std::make_unique<MainWindow>(o);
    window->resize(1500, 950);
    window->show();
  }

  // Waits until every job started so far has come back, superseded and cancelled ones
  // included, so that a negative check cannot pass by looking before a late result.
  ::testing::AssertionResult waitUntilDrained() {
    JobRunner& jobs = window->workbench()->jobs();
    if (jobs.inFlight() == 0) return ::testing::AssertionSuccess();
    QSignalSpy drained(&jobs, &JobRunner::drained);
    if (!drained.wait(kWaitMs)) return ::testing::AssertionFailure() << jobs.inFlight() << " jobs still in flight";
    QCoreApplication::processEvents();  // results queued behind the last watcher
    return ::testing::AssertionSuccess();
  }

  // Opens a dataset and waits until the default pair's results are on screen.
  ::testing::AssertionResult openAndCompare(const std::filesystem::path& dir, const LoadOptions& load = {}) {
    QSignalSpy results(window.get(), &MainWindow::resultsShown);
    window->openDataset(q(dir), {}, load);
    if (!results.wait(kWaitMs))
      return ::testing::AssertionFailure() << dir << ": no results; errors: " << errors.join("; ").toStdString();
    return ::testing::AssertionSuccess();
  }

  // The core's own matching of the pair the window shows, with the same options.
  size_t coreMatchCount() const {
    const Dataset& ds = *window->dataset();
    const Workbench* wb = window->workbench();
    const PairMatches p = matchSnapshots(ds, ds.snapshots[static_cast<size_t>(wb->home())],
                                         ds.snapshots[static_cast<size_t>(wb->current())],
                                         window->optionsPanel()->featureOptions(), nullptr);
    return p.correspondences.size();
  }

  void checkPairShown(const std::string& what) {
    SCOPED_TRACE(what);
    EXPECT_TRUE(errors.isEmpty()) << errors.join("; ").toStdString();
    const size_t n = coreMatchCount();
    EXPECT_GT(n, 0u);
    EXPECT_EQ(static_cast<size_t>(window->correspondenceView()->lineCount()), n);
    // Every method the view allows: the whole-image ones only on panoramas.
    const auto& ds = *window->workbench()->dataset();
    size_t allowed = 0;
    for (const auto& m : methodTable()) allowed += ds.views[0].kind == ViewKind::Panorama || !m.whole_image;
    EXPECT_EQ(window->workbench()->methods().size(), allowed);
    EXPECT_EQ(window->resultsTable()->rowCount(), static_cast<int>(allowed));
  }

  // Brings the dock holding `w` to the front of its tabs; the dock, or null for the central view.
  static QWidget* raiseDockOf(QWidget* w) {
    QWidget* dock = w;
    while (dock && !qobject_cast<QDockWidget*>(dock)) dock = dock->parentWidget();
    if (dock) dock->raise();
    QCoreApplication::processEvents();
    return dock;
  }

  // A screenshot of one panel (its dock, or the central view) for the README and CI artefacts.
  void savePanel(QWidget* w, const QString& name) {
    const QString dir = qEnvironmentVariable("HOMINGLAB_SCREENSHOT_DIR", q(tmp.path()));
    std::filesystem::create_directories(dir.toStdString());
    QWidget* dock = raiseDockOf(w);
    const QPixmap shot = (dock ? dock : w)->grab();
    EXPECT_FALSE(shot.isNull()) << name.toStdString();
    EXPECT_TRUE(shot.save(dir + "/" + name + ".png")) << (dir + "/" + name).toStdString();
  }
};

}  // namespace hl::gui
