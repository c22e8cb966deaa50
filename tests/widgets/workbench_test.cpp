// The workbench end to end, through the real main window: open the bundled samples and the
// shared recordings, match, compare every method, compute a field, play back a run, export.
// Screenshots of every panel go to $HOMINGLAB_SCREENSHOT_DIR (the build's screenshots/).
#include <gtest/gtest.h>

#include <cstdio>

#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <QThread>
#include <QTimer>

#include "dataset/load.h"
#include "eval/grid_field.h"
#include "features/feature_cache.h"
#include "help_dialog.h"
#include "homing/registry.h"
#include "main_window.h"
#include "pipeline/pair_matching.h"
#include "playback_dialog.h"
#include "testing.h"
#include "widgets/correspondence_view.h"
#include "widgets/dataset_panel.h"
#include "widgets/map_view.h"
#include "widgets/options_panel.h"
#include "widgets/playback_controls.h"
#include "widgets/results_table.h"
#include "workbench.h"
#include "workbench_fixture.h"
#include "workbench_jobs.h"

namespace hl::gui {
namespace {

TEST_F(WorkbenchFixture, LabStereoShowsEveryMatchAndEveryMethod) {
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "lab-stereo"));
  checkPairShown("lab-stereo");
  // The pair shown is the dataset's home and first current snapshot, both with ground truth:
  // every method that succeeds has an error against it.
  const auto& rows = window->resultsTable()->results();
  int with_errors = 0;
  for (const auto& r : rows) with_errors += r.errors ? 1 : 0;
  EXPECT_GT(with_errors, 0);
  // Picking another current snapshot recomputes.
  QSignalSpy again(window.get(), &MainWindow::resultsShown);
  const int next = (window->workbench()->current() + 1) % static_cast<int>(window->dataset()->snapshots.size());
  emit window->datasetPanel()->currentChosen(next);
  ASSERT_TRUE(again.wait(kWaitMs));
  EXPECT_EQ(window->workbench()->current(), next);
  EXPECT_EQ(static_cast<size_t>(window->correspondenceView()->lineCount()), coreMatchCount());
  // A chosen subset of methods: one row each, in the order given.
  window->workbench()->setMethods({"rhsv", "alv"});
  ASSERT_TRUE(again.wait(kWaitMs));
  ASSERT_EQ(window->resultsTable()->rowCount(), 2);
  EXPECT_EQ(window->resultsTable()->results()[1].method, "alv");
  window->workbench()->setMethods({});
  ASSERT_TRUE(again.wait(kWaitMs));
  EXPECT_EQ(window->resultsTable()->rowCount(), static_cast<int>(window->workbench()->methods().size()));

  savePanel(window->correspondenceView(), "correspondences");
  savePanel(window->resultsTable(), "results");
  savePanel(window->datasetPanel(), "dataset");
  savePanel(window->optionsPanel(), "options");
  savePanel(window.get(), "workbench");
}

TEST_F(WorkbenchFixture, OpensEveryBundledSampleAndSharedRecording) {
  for (const char* name : {"lab-stereo", "room-panorama"}) {
    ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / name));
    checkPairShown(name);
  }
  for (const char* name : {"bob-example_grid", "bob-example_route", "rgbd-office-5"}) {
    HL_REQUIRE_SHARED(dir, name);
    ASSERT_TRUE(openAndCompare(dir));
    checkPairShown(name);
  }
  // A single stereo pair: one snapshot, so no pair to match; it opens without error.
  HL_REQUIRE_SHARED(kitti_dir, "kitti-stereo-pair");
  LoadOptions kitti;
  kitti.intrinsics = LoadIntrinsics{718.856, 718.856, 607.1928, 185.2157};
  kitti.baseline_m = 0.573;
  QSignalSpy shown(window.get(), &MainWindow::snapshotShown);
  window->openDataset(q(kitti_dir), {}, kitti);
  ASSERT_TRUE(shown.wait(kWaitMs)) << errors.join("; ").toStdString();
  EXPECT_TRUE(errors.isEmpty()) << errors.join("; ").toStdString();
}

TEST_F(WorkbenchFixture, FieldDrawsOneArrowPerCellWithoutStallingTheGuiThread) {
  const auto dir = sourceRoot() / "datasets" / "room-panorama";
  ASSERT_TRUE(openAndCompare(dir));
  const Dataset& ds = *window->dataset();
  const int home = static_cast<int>(ds.find("g_4_8") - ds.snapshots.data());
  QSignalSpy paired(window.get(), &MainWindow::resultsShown);
  emit window->datasetPanel()->homeChosen(home);
  ASSERT_TRUE(paired.wait(kWaitMs));  // the new pair's panels first: the probe times the field alone

  // Event-loop latency probe: a 10 ms timer whose longest gap is measured while the field runs.
  // The load: the field's default, one worker per core (all of them), so the GUI thread
  // shares the cores with the field; ctest runs this program alone (RUN_SERIAL), so nothing
  // else competes. Under that load the GUI thread must still answer within 100 ms (three times
  // that under the sanitizers, where every thread runs 2 to 4 times slower).
  QElapsedTimer clock;
  qint64 last = 0, worst = 0;
  QTimer probe;
  probe.setInterval(10);
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const qint64 now = clock.elapsed();
    worst = std::max(worst, now - last);
    last = now;
  });
  QSignalSpy field(window->workbench(), &Workbench::fieldReady);
  clock.start();
  probe.start();
  window->computeField("alv");
  ASSERT_TRUE(field.wait(kWaitMs)) << errors.join("; ").toStdString();
  probe.stop();
  std::printf("[ measured ] GUI thread's longest gap %lld ms while the field ran on all %d cores\n",
              static_cast<long long>(worst), QThread::idealThreadCount());
  const int bound = 100 * hl::test::kSanitizerSlowdown;
  EXPECT_LT(worst, bound) << "the GUI thread stalled for " << worst << " ms (bound " << bound << " ms)";

  const size_t cells = gridFieldCurrents(ds, "g_4_8").size();
  int with_direction = 0;
  for (const auto& r : window->workbench()->field()) with_direction += r.direction ? 1 : 0;
  EXPECT_EQ(window->workbench()->field().size(), cells);
  EXPECT_EQ(window->mapView()->fieldArrowCount(), with_direction);
  std::printf("[ measured ] %d of %zu cells with a direction\n", with_direction, cells);
  EXPECT_GE(with_direction, static_cast<int>(cells) - 2);  // measured (this test): 169 of 169
  savePanel(window->mapView(), "map-field");
}

TEST_F(WorkbenchFixture, ANewerFieldRequestSupersedesTheOlder) {
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "room-panorama"));
  QSignalSpy field(window->workbench(), &Workbench::fieldReady);
  window->computeField("alv");
  window->computeField("argyros");
  ASSERT_TRUE(waitUntilDrained());  // both jobs back: a late "alv" would be counted below
  ASSERT_EQ(field.count(), 1);
  EXPECT_TRUE(field.at(0).at(1).toString().startsWith("argyros"));
  for (const auto& r : window->workbench()->field()) EXPECT_EQ(r.method, "argyros");
}

TEST_F(WorkbenchFixture, CancelStopsTheFieldAndDropsItsResult) {
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "room-panorama"));
  QSignalSpy field(window->workbench(), &Workbench::fieldReady);
  QSignalSpy busy(&window->workbench()->jobs(), &JobRunner::busyChanged);
  window->computeField("alv");
  ASSERT_TRUE(window->workbench()->jobs().running("field"));
  window->workbench()->jobs().cancelAll();
  EXPECT_FALSE(window->workbench()->jobs().busy());
  ASSERT_FALSE(busy.isEmpty());
  EXPECT_FALSE(busy.last().at(0).toBool());
  ASSERT_TRUE(waitUntilDrained());
  EXPECT_EQ(field.count(), 0) << "a cancelled field must not arrive";
  EXPECT_TRUE(window->workbench()->field().empty());
}

TEST_F(WorkbenchFixture, ClicksOnTheMapPickHomeAndCurrent) {
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "lab-stereo"));
  const Dataset& ds = *window->dataset();
  const int cell = static_cast<int>(ds.find("g_2_2") - ds.snapshots.data());
  const int other = static_cast<int>(ds.find("g_0_2") - ds.snapshots.data());
  QSignalSpy results(window.get(), &MainWindow::resultsShown);
  emit window->mapView()->snapshotClicked(cell, Qt::ShiftModifier);
  EXPECT_EQ(window->workbench()->home(), cell);
  EXPECT_EQ(window->datasetPanel()->home(), cell);
  emit window->mapView()->snapshotClicked(other, Qt::NoModifier);
  EXPECT_EQ(window->workbench()->current(), other);
  EXPECT_EQ(window->datasetPanel()->current(), other);
  ASSERT_TRUE(results.wait(kWaitMs));
  EXPECT_EQ(window->workbench()->pair()->home, cell);
  EXPECT_EQ(window->workbench()->pair()->current, other);
}

TEST_F(WorkbenchFixture, PlaybackDialogBuildsTheRequest) {
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "room-panorama"));
  PlaybackOptions o;
  o.method = "alv";
  PlaybackDialog dialog(window->workbench()->dataset(), window->workbench()->home(), o);
  // A grid dataset is offered first: the run is on it, with the chosen home snapshot.
  PlaybackRequest grid = dialog.request();
  EXPECT_TRUE(grid.world.empty());
  EXPECT_EQ(grid.options.method, "alv");
  EXPECT_FALSE(grid.home_id.empty());
  dialog.environmentBox()->setCurrentIndex(1);  // the first synthetic world
  const PlaybackRequest world = dialog.request();
  EXPECT_EQ(world.world, "lab");
  EXPECT_EQ(world.view, "strip");
}

TEST_F(WorkbenchFixture, PlaybackStepsMoveTheCursorAndTheViews) {
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "lab-stereo"));
  PlaybackRequest r;
  r.world = "lab";
  r.options = window->optionsPanel()->options();
  r.options.method = "hsv";
  r.options.max_steps = 4;
  r.home = Pose{};
  r.start.x = 1.5;
  r.start.y = 0.3;
  r.start.heading = 0.2;
  QSignalSpy ready(window->workbench(), &Workbench::playbackReady);
  window->workbench()->runPlayback(r);
  ASSERT_TRUE(ready.wait(kWaitMs)) << errors.join("; ").toStdString();
  const PlaybackJob* pb = window->workbench()->playback();
  ASSERT_NE(pb, nullptr);
  const int steps = static_cast<int>(pb->run->steps.size());
  ASSERT_GE(steps, 2);
  PlaybackControls* controls = window->playbackControls();
  EXPECT_EQ(controls->stepCount(), steps);

  // Each step moves the map's cursor and brings that step's view, matches and vectors.
  QSignalSpy shown(window.get(), &MainWindow::resultsShown);
  ASSERT_TRUE(shown.wait(kWaitMs));  // step 0, shown when the run arrives
  const QPointF first = window->mapView()->cursorScreenPosition();
  controls->setStep(steps - 1);
  EXPECT_EQ(window->mapView()->cursorStep(), steps - 1);
  EXPECT_NE(window->mapView()->cursorScreenPosition(), first);
  ASSERT_TRUE(shown.wait(kWaitMs));
  ASSERT_NE(window->workbench()->pair(), nullptr);
  EXPECT_EQ(window->workbench()->pair()->step, steps - 1);
  EXPECT_EQ(static_cast<size_t>(window->correspondenceView()->lineCount()),
            window->workbench()->pair()->pair->correspondences.size());
  savePanel(window->mapView(), "map-playback");
  savePanel(controls, "playback");

  // Saved and opened again, the run shows the same steps.
  const QString saved = q(tmp.path() / "run");
  window->workbench()->saveRun(saved);
  EXPECT_TRUE(QFile::exists(saved + "/trajectory.csv"));
  QSignalSpy reopened(window->workbench(), &Workbench::playbackReady);
  window->workbench()->openRun(saved);
  ASSERT_TRUE(reopened.wait(kWaitMs)) << errors.join("; ").toStdString();
  EXPECT_EQ(controls->stepCount(), steps);
  EXPECT_TRUE(errors.isEmpty()) << errors.join("; ").toStdString();
}

TEST_F(WorkbenchFixture, TrackedPlaybackStepsShowTheirKltTracks) {
  PlaybackRequest r;
  r.world = "lab";
  r.view = "pano";
  r.options = window->optionsPanel()->options();
  r.options.method = "goedeme-ekf";
  r.options.max_steps = 3;
  r.start = Pose{.x = -1.2, .y = 0.4, .heading = -0.2};
  QSignalSpy ready(window->workbench(), &Workbench::playbackReady);
  QSignalSpy shown(window.get(), &MainWindow::resultsShown);
  window->workbench()->runPlayback(r);
  ASSERT_TRUE(ready.wait(kWaitMs)) << errors.join("; ").toStdString();
  const PlaybackRun& run = *window->workbench()->playback()->run;
  ASSERT_GE(run.steps.size(), 2u);
  ASSERT_FALSE(run.steps[1].tracks.empty());
  ASSERT_TRUE(shown.wait(kWaitMs));  // step 0: matched
  window->playbackControls()->setStep(1);
  ASSERT_TRUE(shown.wait(kWaitMs));
  const PairJob* pair = window->workbench()->pair();
  ASSERT_NE(pair, nullptr);
  EXPECT_EQ(pair->step, 1);
  EXPECT_EQ(pair->pair->correspondences.size(), run.steps[1].tracks.size());
  EXPECT_EQ(static_cast<size_t>(window->correspondenceView()->lineCount()), run.steps[1].tracks.size());
}

TEST_F(WorkbenchFixture, ExportsWriteNonEmptyFiles) {
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "lab-stereo"));
  for (const char* suffix : {"png", "svg", "pdf"}) {
    const QString map = q(tmp.path() / (std::string("map.") + suffix));
    const QString matches = q(tmp.path() / (std::string("matches.") + suffix));
    EXPECT_TRUE(window->exportMap(map)) << errors.join("; ").toStdString();
    EXPECT_TRUE(window->exportCorrespondences(matches)) << errors.join("; ").toStdString();
    EXPECT_GT(QFile(map).size(), 100) << map.toStdString();
    EXPECT_GT(QFile(matches).size(), 100) << matches.toStdString();
  }
  const QString csv = q(tmp.path() / "results.csv");
  EXPECT_TRUE(window->exportResults(csv));
  QFile f(csv);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  EXPECT_EQ(f.readAll().count('\n'), static_cast<qsizetype>(window->workbench()->methods().size() + 1));
  // A bad target is reported, not fatal.
  EXPECT_FALSE(window->exportMap(q(tmp.path() / "no-such-dir" / "map.png")));
  EXPECT_FALSE(errors.isEmpty());
}

TEST_F(WorkbenchFixture, BrokenDatasetGivesAnErrorNamingTheFile) {
  test::writeText(tmp.path() / "broken" / "dataset.yaml", "format: native\nviews: [ {{{ not yaml ::: \n");
  QSignalSpy reported(window.get(), &MainWindow::errorReported);
  window->openDataset(q(tmp.path() / "broken"));
  ASSERT_TRUE(reported.wait(kWaitMs));
  EXPECT_TRUE(errors.join("\n").contains("dataset.yaml")) << errors.join("; ").toStdString();
  EXPECT_EQ(window->dataset(), nullptr);
}

TEST_F(WorkbenchFixture, ABrokenSavedRunGivesAnErrorNamingTheFile) {
  test::writeText(tmp.path() / "run" / "trajectory.csv", "step,x_m\n0,abc\n");
  QSignalSpy reported(window.get(), &MainWindow::errorReported);
  window->workbench()->openRun(q(tmp.path() / "run"));
  ASSERT_TRUE(reported.wait(kWaitMs));
  const QString all = errors.join("\n");
  EXPECT_TRUE(all.contains("trajectory.csv") || all.contains("run.json")) << all.toStdString();
  EXPECT_EQ(window->workbench()->playback(), nullptr);
}

TEST(HelpTest, EveryMethodHasItsPaper) {
  const QString html = helpHtml();
  for (const auto& m : methodTable()) {
    EXPECT_TRUE(html.contains(QString::fromStdString(m.name))) << m.name;
    EXPECT_TRUE(html.contains(QString::fromStdString(m.citation).toHtmlEscaped())) << m.name;
  }
  EXPECT_TRUE(html.contains("bob")) << "formats come from the importer table";
  // Every file the help names exists (it once cited a formats file under a name the repository never had).
  const QRegularExpression file(R"(\b[\w-]+(?:/[\w.-]+)*\.md\b)");
  int named = 0;
  for (auto it = file.globalMatch(html); it.hasNext(); ++named) {
    const QString path = it.next().captured(0);
    EXPECT_TRUE(std::filesystem::exists(sourceRoot() / path.toStdString())) << path.toStdString();
  }
  EXPECT_GE(named, 3);
}

}  // namespace
}  // namespace hl::gui

namespace hl::gui {
namespace {

// The GUI's field is a journalled FieldRun: cut short, it resumes when asked for again, and
// the resumed rows equal a fresh run's.
TEST(FieldJobTest, ResumesFromItsJournalNextToTheCache) {
  test::TempDir tmp;
  auto ds = std::make_shared<const Dataset>(loadDataset(sourceRoot() / "datasets" / "room-panorama"));
  FeatureCache cache(tmp.path() / "features.sqlite");
  PlaybackOptions o;
  CancelFlag cancel{false};
  int reports = 0;
  const JobContext cut(&cancel, [&](double, std::string_view) {
    if (++reports == 4) cancel = true;
  });
  EXPECT_THROW(fieldJob(ds, "g_4_8", "alv", o, &cache, cut), Cancelled);
  const auto journals = [&] {
    std::vector<std::filesystem::path> out;
    if (std::filesystem::exists(tmp.path() / "fields"))
      for (const auto& e : std::filesystem::directory_iterator(tmp.path() / "fields")) out.push_back(e.path());
    return out;
  };
  ASSERT_EQ(journals().size(), 1u);
  EXPECT_GT(std::filesystem::file_size(journals().front()), 100u);  // the finished pairs
  const std::vector<FieldRow> resumed = fieldJob(ds, "g_4_8", "alv", o, &cache, {});
  EXPECT_TRUE(journals().empty());  // removed once complete
  const std::vector<FieldRow> fresh = fieldJob(ds, "g_4_8", "alv", o, nullptr, {});
  ASSERT_EQ(resumed.size(), fresh.size());
  for (size_t i = 0; i < fresh.size(); ++i) {
    EXPECT_EQ(resumed[i].current, fresh[i].current);
    EXPECT_EQ(resumed[i].direction, fresh[i].direction) << fresh[i].current;
  }
}

}  // namespace
}  // namespace hl::gui
