// What the workbench shows after a playback and after opening another dataset: the playback
// panel's summary and plots against the run's JSON, the map's layers (a world run hides the
// dataset; a field and pair vectors do not stay under a run) and nothing of a closed dataset.
#include <gtest/gtest.h>

#include <fstream>

#include <QLabel>
#include <QTest>
#include <nlohmann/json.hpp>

#include "widgets/display_format.h"
#include "widgets/elided_label.h"
#include "widgets/map_view.h"
#include "widgets/playback_controls.h"
#include "widgets/playback_panel.h"
#include "widgets/step_plots.h"
#include "widgets/view3d.h"
#include "workbench_fixture.h"
#include "workbench_jobs.h"

namespace hl::gui {
namespace {

struct WorkbenchStateFixture : WorkbenchFixture {
  // A short HSV run in the lab world, shown.
  ::testing::AssertionResult runWorldPlayback() {
    PlaybackRequest r;
    r.world = "lab";
    r.options = window->optionsPanel()->options();
    r.options.method = "hsv";
    r.options.max_steps = 4;
    r.start = Pose{.x = 1.5, .y = 0.3, .heading = 0.2};
    QSignalSpy ready(window->workbench(), &Workbench::playbackReady);
    QSignalSpy shown(window.get(), &MainWindow::resultsShown);
    window->workbench()->runPlayback(r);
    if (!ready.wait(kWaitMs)) return ::testing::AssertionFailure() << "no run: " << errors.join("; ").toStdString();
    if (shown.isEmpty() && !shown.wait(kWaitMs)) return ::testing::AssertionFailure() << "step 0 not shown";
    return ::testing::AssertionSuccess();
  }
  PlaybackPanel* panel() const { return window->playbackPanel(); }
};

nlohmann::json readJson(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST_F(WorkbenchStateFixture, PlaybackSummaryAndPlotsEqualTheRunsJsonAlsoWhenReopened) {
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "lab-stereo"));
  EXPECT_EQ(panel()->run(), nullptr);
  EXPECT_FALSE(panel()->plots()->stepCount());
  ASSERT_TRUE(runWorldPlayback());
  const QString saved = q(tmp.path() / "run");
  window->workbench()->saveRun(saved);
  const nlohmann::json j = readJson(tmp.path() / "run" / "run.json");
  auto check = [&](const std::string& what) {
    SCOPED_TRACE(what);
    const int steps = j["steps"].get<int>();
    EXPECT_EQ(panel()->summaryText("steps"), QString::number(steps));
    EXPECT_EQ(panel()->summaryText("final_error"), formatMetres(j["final_error_m"].get<double>()) + " (from " +
                                                       formatMetres(j["start_error_m"].get<double>()) + ")");
    EXPECT_EQ(panel()->summaryText("path"), formatMetres(j["path_length_m"].get<double>()));
    EXPECT_EQ(panel()->summaryText("collisions"), QString::number(j["collisions"].get<int>()));
    EXPECT_TRUE(panel()->summaryText("stop_reason").startsWith(QString::fromStdString(j["stop_reason"]) + ": "))
        << panel()->summaryText("stop_reason").toStdString();
    EXPECT_TRUE(
        panel()->summaryText("outcome").startsWith(j["reached_home"].get<bool>() ? "reached home" : "not home"));
    EXPECT_TRUE(panel()->summaryText("time").endsWith("(initial matching " +
                                                      formatSeconds(j["initial_ms"].get<double>() / 1000.0, 2) + ")"));
    // Four plots over the steps; the distance plot is the trajectory's error column.
    ASSERT_EQ(panel()->plots()->series().size(), 4u);
    EXPECT_EQ(panel()->plots()->stepCount(), steps);
    EXPECT_NEAR(panel()->plots()->series()[0].values.back(), window->workbench()->playback()->run->steps.back().error,
                1e-4);
  };
  check("the run");
  const std::vector<StepSeriesPlot> fresh = panel()->plots()->series();
  QSignalSpy reopened(window->workbench(), &Workbench::playbackReady);
  window->workbench()->openRun(saved);
  ASSERT_TRUE(reopened.wait(kWaitMs)) << errors.join("; ").toStdString();
  check("the saved run, opened");
  // Equal to what the files hold: poses to 0.1 mm (a direction error moves by up to 0.02 deg
  // at 0.2 m from home), matches exactly; step times are wall clock, printed to 0.001 ms.
  const double tolerance[] = {1e-4, 0.02, 0.0};
  for (size_t i = 0; i < 3; ++i)
    for (size_t k = 0; k < fresh[i].values.size(); ++k) {
      const double a = fresh[i].values[k], b = panel()->plots()->series()[i].values[k];
      EXPECT_TRUE(std::isnan(a) ? std::isnan(b) : std::abs(a - b) <= tolerance[i])
          << fresh[i].title.toStdString() << " at step " << k << ": " << a << " then " << b;
    }
  EXPECT_TRUE(errors.isEmpty()) << errors.join("; ").toStdString();
}

TEST_F(WorkbenchStateFixture, ClickingAPlotMovesTheCursorEverywhere) {
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "lab-stereo"));
  ASSERT_TRUE(runWorldPlayback());
  raiseDockOf(panel());
  StepPlots* plots = panel()->plots();
  const int last = plots->stepCount() - 1;
  ASSERT_GE(last, 1);
  const QRectF r = plots->plotRect(0);
  QSignalSpy shown(window.get(), &MainWindow::resultsShown);
  QTest::mouseClick(plots, Qt::LeftButton, {}, QPointF(r.right() - 1, r.center().y()).toPoint());
  EXPECT_EQ(plots->cursor(), last);
  EXPECT_EQ(window->playbackControls()->step(), last);
  EXPECT_EQ(window->mapView()->cursorStep(), last);
  ASSERT_TRUE(shown.wait(kWaitMs));
  EXPECT_EQ(window->workbench()->pair()->step, last);
  // And the transport moves the plots' cursor.
  window->playbackControls()->setStep(0);
  EXPECT_EQ(plots->cursor(), 0);
  EXPECT_FALSE(plots->cursorText(0).isEmpty());
}

TEST_F(WorkbenchStateFixture, AWorldRunReplacesTheDatasetOnTheMapUntilAPairIsPicked) {
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "lab-stereo"));
  MapView* map = window->mapView();
  const int snapshots = map->drawnSnapshotCount();
  ASSERT_GT(snapshots, 0);
  ASSERT_FALSE(map->scene().vectors.empty());
  ASSERT_TRUE(runWorldPlayback());
  // The world's frame is not the dataset's: no snapshot dots, home, current marker or vectors.
  EXPECT_FALSE(map->scene().show_dataset);
  EXPECT_EQ(map->drawnSnapshotCount(), 0);
  EXPECT_TRUE(map->scene().vectors.empty());
  EXPECT_EQ(map->scene().current, -1);
  EXPECT_NE(map->scene().run, nullptr);
  EXPECT_TRUE(window->view3d()->hasTrajectory());
  // Picking a pair brings the dataset back and takes the world run off the map...
  QSignalSpy shown(window.get(), &MainWindow::resultsShown);
  emit window->datasetPanel()->currentChosen(3);
  ASSERT_TRUE(shown.wait(kWaitMs));
  EXPECT_TRUE(map->scene().show_dataset);
  EXPECT_EQ(map->drawnSnapshotCount(), snapshots);
  EXPECT_EQ(map->scene().run, nullptr);
  EXPECT_FALSE(map->scene().vectors.empty());
  EXPECT_FALSE(window->view3d()->hasTrajectory());  // the world's path is not in the dataset's frame either
  // ...and stepping the run again puts it back.
  window->playbackControls()->setStep(1);
  EXPECT_NE(map->scene().run, nullptr);
  EXPECT_FALSE(map->scene().show_dataset);
  EXPECT_TRUE(window->view3d()->hasTrajectory());
  EXPECT_TRUE(waitUntilDrained());
  EXPECT_TRUE(errors.isEmpty()) << errors.join("; ").toStdString();
}

TEST_F(WorkbenchStateFixture, AGridRunClearsTheFieldAndThePairsVectors) {
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "room-panorama"));
  MapView* map = window->mapView();
  QSignalSpy field(window->workbench(), &Workbench::fieldReady);
  window->computeField("alv");
  ASSERT_TRUE(field.wait(kWaitMs)) << errors.join("; ").toStdString();
  ASSERT_GT(map->fieldArrowCount(), 0);
  PlaybackRequest r;
  r.options = window->optionsPanel()->options();
  r.options.method = "alv";
  r.options.max_steps = 3;
  r.home_id = window->dataset()->snapshots[static_cast<size_t>(window->workbench()->home())].id;
  r.start = Pose{.x = 1.0, .y = 1.0};
  QSignalSpy ready(window->workbench(), &Workbench::playbackReady);
  window->workbench()->runPlayback(r);
  ASSERT_TRUE(ready.wait(kWaitMs)) << errors.join("; ").toStdString();
  EXPECT_EQ(map->fieldArrowCount(), 0);
  EXPECT_TRUE(map->scene().vectors.empty());
  EXPECT_TRUE(map->scene().show_dataset);  // the run is on the open dataset: its cells stay
  EXPECT_GT(map->drawnSnapshotCount(), 0);
  EXPECT_TRUE(waitUntilDrained());
}

TEST_F(WorkbenchStateFixture, OpeningASecondDatasetLeavesNothingOfTheFirst) {
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "lab-stereo"));
  ASSERT_TRUE(runWorldPlayback());
  ASSERT_NE(panel()->run(), nullptr);
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "room-panorama"));
  const Dataset* ds = window->dataset();
  ASSERT_NE(ds, nullptr);
  EXPECT_EQ(panel()->run(), nullptr);
  EXPECT_EQ(window->playbackControls()->stepCount(), 0);
  EXPECT_EQ(window->playbackControls()->label(), "No playback run");
  EXPECT_EQ(panel()->plots()->stepCount(), 0);
  EXPECT_EQ(window->workbench()->playback(), nullptr);
  const MapScene& scene = window->mapView()->scene();
  EXPECT_EQ(scene.dataset.get(), ds);
  EXPECT_EQ(scene.run, nullptr);
  EXPECT_TRUE(scene.run_map.empty());
  EXPECT_TRUE(scene.show_dataset);
  EXPECT_TRUE(scene.field.empty());
  // The pair and its results are the new dataset's.
  const PairJob* pair = window->workbench()->pair();
  ASSERT_NE(pair, nullptr);
  EXPECT_EQ(pair->home_snapshot.id, ds->snapshots[static_cast<size_t>(window->workbench()->home())].id);
  EXPECT_NE(ds->find(pair->current_snapshot.id), nullptr);
  EXPECT_TRUE(waitUntilDrained());
  EXPECT_TRUE(errors.isEmpty()) << errors.join("; ").toStdString();
}

TEST_F(WorkbenchStateFixture, OptionsAreRememberedPerDatasetAndACarryOverIsShown) {
  auto extractor = [&] { return window->optionsPanel()->options().features.extractor.name; };
  auto setExtractor = [&](const char* name) {
    PlaybackOptions o = window->optionsPanel()->options();
    o.features.extractor.name = name;
    window->optionsPanel()->setOptions(o);
  };
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "lab-stereo"));
  setExtractor("orb");
  EXPECT_TRUE(window->optionsStatus().startsWith("orb, bf")) << window->optionsStatus().toStdString();
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "room-panorama"));
  // A dataset seen for the first time keeps the options in use, and the status bar says so.
  EXPECT_EQ(extractor(), "orb");
  EXPECT_TRUE(window->optionsStatus().endsWith("options carried over from lab-stereo"))
      << window->optionsStatus().toStdString();
  EXPECT_EQ(window->findChild<ElidedLabel*>("optionsStatus")->fullText(), window->optionsStatus());
  setExtractor("akaze");
  // Back on lab-stereo its own options come back; then room-panorama's.
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "lab-stereo"));
  EXPECT_EQ(extractor(), "orb");
  EXPECT_TRUE(window->optionsStatus().endsWith("options remembered for this dataset"))
      << window->optionsStatus().toStdString();
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "room-panorama"));
  EXPECT_EQ(extractor(), "akaze");
  EXPECT_TRUE(waitUntilDrained());
  EXPECT_TRUE(errors.isEmpty()) << errors.join("; ").toStdString();
}

}  // namespace
}  // namespace hl::gui
