#include "main_window.h"

#include <gtest/gtest.h>
#include <QApplication>
#include <QDropEvent>
#include <QLabel>
#include <QMenu>
#include <QMimeData>
#include <QSettings>
#include <QSignalSpy>
#include <QToolButton>
#include <QUrl>

#include "dataset/native_format.h"
#include "sample_dataset.h"
#include "testing.h"
#include "widgets/correspondence_view.h"
#include "widgets/dataset_panel.h"
#include "widgets/image_view.h"
#include "widgets/map_view.h"
#include "widgets/results_table.h"
#include "widgets/sensor_panel.h"
#include "widgets/snapshot_list.h"
#include "widgets/snapshot_list_model.h"
#include "widgets/snapshot_view.h"
#include "widgets/view_panel.h"

namespace hl::gui {
namespace {

constexpr int kWaitMs = 30000;  // generous: CI machines are shared

QString q(const std::filesystem::path& p) { return QString::fromStdString(p.string()); }

// A window whose errors are collected instead of shown in modal dialogs.
struct WindowFixture : ::testing::Test {
  test::TempDir tmp;
  QSettings settings{q(tmp.path() / "settings.ini"), QSettings::IniFormat};
  QStringList errors;
  std::unique_ptr<MainWindow> window;

  void SetUp() override {
    MainWindowOptions o;
    o.settings = &settings;
    o.restore_layout = false;
    o.error_sink = [this](const QString&, const QString& message) { errors << message; };
    window = std::make_unique<MainWindow>(o);
    window->show();
  }

  std::filesystem::path sample(const std::string& name = "lab", int n = 3) {
    return test::writeSampleDataset(tmp.path() / name, n);
  }

  std::filesystem::path broken() {
    test::writeText(tmp.path() / "broken" / "dataset.yaml", "format: native\nviews: [ {{{ not yaml ::: \n");
    test::writeText(tmp.path() / "broken" / "snapshots.csv", "id\ns0\n");
    return tmp.path() / "broken";
  }

  // Opens and waits until the first (or selected) snapshot is on screen.
  ::testing::AssertionResult openAndWait(const std::filesystem::path& dir, const QString& select = {}) {
    QSignalSpy shown(window.get(), &MainWindow::snapshotShown);
    window->openDataset(q(dir), select);
    if (!shown.wait(kWaitMs))
      return ::testing::AssertionFailure() << "no snapshot shown; errors: " << errors.join("; ").toStdString();
    return ::testing::AssertionSuccess();
  }

  ::testing::AssertionResult waitForError() {
    QSignalSpy reported(window.get(), &MainWindow::errorReported);
    if (!reported.wait(kWaitMs)) return ::testing::AssertionFailure() << "no error reported";
    return ::testing::AssertionSuccess();
  }
};

TEST_F(WindowFixture, StartsEmpty) {
  EXPECT_EQ(window->windowTitle(), "HomingLab");
  EXPECT_EQ(window->dataset(), nullptr);
  EXPECT_TRUE(window->snapshotView()->showingMessage());
}

TEST_F(WindowFixture, OpensANativeDatasetAndShowsItsFirstSnapshot) {
  const auto dir = sample();
  ASSERT_TRUE(openAndWait(dir));
  EXPECT_TRUE(errors.isEmpty()) << errors.join("; ").toStdString();
  ASSERT_NE(window->dataset(), nullptr);
  EXPECT_EQ(window->windowTitle(), QString::fromUtf8("HomingLab — sample-lab"));
  EXPECT_EQ(window->snapshotList()->model()->rowCount(), 3);
  EXPECT_EQ(window->snapshotList()->currentSnapshot(), 0);
  SnapshotView* sv = window->snapshotView();
  EXPECT_FALSE(sv->showingMessage());
  ASSERT_EQ(sv->viewCount(), 2);
  const QImage pano = sv->panel(0)->imageView()->image();
  ASSERT_EQ(pano.size(), QSize(test::kPanoWidth, test::kPanoHeight));
  // Pixel (10, 5) was written as B = 30, G = 50, R = 0.
  EXPECT_EQ(qBlue(pano.pixel(10, 5)), 30);
  EXPECT_EQ(qGreen(pano.pixel(10, 5)), 50);
  EXPECT_EQ(window->sensorPanel()->value(SensorPanel::kId), "s0");
  EXPECT_EQ(window->sensorPanel()->value(SensorPanel::kCompass), QString::fromUtf8("30.0°"));
  EXPECT_EQ(window->recentDatasets().paths().value(0), window->datasetPath());
  EXPECT_FALSE(window->isLoading());
}

TEST_F(WindowFixture, ASingleSnapshotSaysAPairNeedsTwo) {
  ASSERT_TRUE(openAndWait(sample("one", 1)));
  EXPECT_TRUE(window->correspondenceView()->message().contains("one snapshot (s0)"))
      << window->correspondenceView()->message().toStdString();
  EXPECT_TRUE(window->resultsTable()->message().contains("a homing pair needs"))
      << window->resultsTable()->message().toStdString();
  EXPECT_TRUE(errors.isEmpty()) << errors.join("; ").toStdString();
}

TEST_F(WindowFixture, APairWithoutGroundTruthSaysTheErrorsStayEmpty) {
  const Dataset meta = test::sampleMeta();
  NativeWriter w(tmp.path() / "blind", meta);
  for (int k = 0; k < 2; ++k) {
    Snapshot s = test::sampleSnapshot(k);
    s.ground_truth.reset();
    s.cell.reset();
    w.add(s, test::sampleViews(meta, k));
  }
  w.commit();
  QSignalSpy results(window.get(), &MainWindow::resultsShown);
  window->openDataset(q(tmp.path() / "blind"));
  ASSERT_TRUE(results.wait(kWaitMs)) << errors.join("; ").toStdString();
  EXPECT_EQ(window->resultsTable()->message(), "No ground truth for s0 and s1: the error columns stay empty.");
  EXPECT_TRUE(mapEmptyText(window->mapView()->scene()).contains("ground-truth position"));
}

TEST_F(WindowFixture, SelectsTheRequestedSnapshotAndFollowsTheList) {
  ASSERT_TRUE(openAndWait(sample(), "s2"));
  EXPECT_EQ(window->snapshotList()->currentSnapshot(), 2);
  EXPECT_EQ(window->sensorPanel()->value(SensorPanel::kId), "s2");

  QSignalSpy shown(window.get(), &MainWindow::snapshotShown);
  window->snapshotList()->selectSnapshot(1);
  EXPECT_EQ(window->sensorPanel()->value(SensorPanel::kId), "s1");  // immediately, no decoding needed
  ASSERT_TRUE(shown.wait(kWaitMs));
  EXPECT_EQ(shown.takeFirst().at(0).toInt(), 1);
}

TEST_F(WindowFixture, UnknownSelectionIsReportedAndTheFirstIsShown) {
  ASSERT_TRUE(openAndWait(sample(), "nope"));
  ASSERT_EQ(errors.size(), 1);
  EXPECT_TRUE(errors[0].contains("nope"));
  EXPECT_EQ(window->snapshotList()->currentSnapshot(), 0);
}

TEST_F(WindowFixture, BrokenDatasetIsReportedNotFatal) {
  window->openDataset(q(broken()));
  ASSERT_TRUE(waitForError());
  ASSERT_EQ(errors.size(), 1);
  EXPECT_FALSE(errors[0].isEmpty());
  EXPECT_EQ(window->dataset(), nullptr);
  EXPECT_EQ(window->windowTitle(), "HomingLab");
  EXPECT_EQ(window->snapshotList()->model()->rowCount(), 0);
  EXPECT_FALSE(window->isLoading());
}

TEST_F(WindowFixture, MissingFolderIsReported) {
  window->openDataset(q(tmp.path() / "does-not-exist"));
  ASSERT_TRUE(waitForError());
  EXPECT_TRUE(errors.value(0).contains("does-not-exist")) << errors.value(0).toStdString();
}

TEST_F(WindowFixture, AFailedOpenKeepsTheOpenDataset) {
  ASSERT_TRUE(openAndWait(sample()));
  window->openDataset(q(broken()));
  ASSERT_TRUE(waitForError());
  ASSERT_NE(window->dataset(), nullptr);
  EXPECT_EQ(window->windowTitle(), QString::fromUtf8("HomingLab — sample-lab"));
  EXPECT_EQ(window->snapshotList()->model()->rowCount(), 3);
}

TEST_F(WindowFixture, CorruptImageIsReportedNotFatal) {
  const auto dir = sample();
  // Keep the PNG header (so the dataset may still open) but cut the pixel data.
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("s0_", 0) == 0 && e.path().extension() == ".png") {
      const std::string bytes = test::readText(e.path());
      test::writeText(e.path(), bytes.substr(0, 40));
    }
  }
  window->openDataset(q(dir));
  ASSERT_TRUE(waitForError());
  EXPECT_FALSE(errors.value(0).isEmpty());
  // Whether the header check or the decoder caught it, nothing of s0 is on screen.
  EXPECT_TRUE(window->snapshotView()->showingMessage());
}

TEST_F(WindowFixture, LatestOpenWins) {
  const auto a = sample("a", 2);
  const auto b = sample("b", 4);
  QSignalSpy opened(window.get(), &MainWindow::datasetOpened);
  window->openDataset(q(a));
  window->openDataset(q(b));
  ASSERT_TRUE(opened.wait(kWaitMs));
  EXPECT_EQ(opened.count(), 1);
  EXPECT_EQ(window->snapshotList()->model()->rowCount(), 4);
}

TEST_F(WindowFixture, DroppingAFolderOpensIt) {
  const auto dir = sample();
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(q(dir))});
  const QPointF centre(window->width() / 2.0, window->height() / 2.0);
  QDragEnterEvent enter(centre.toPoint(), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(window.get(), &enter);
  EXPECT_TRUE(enter.isAccepted());
  QMimeData text;
  text.setText("not a folder");
  QDragEnterEvent refused(centre.toPoint(), Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(window.get(), &refused);
  EXPECT_FALSE(refused.isAccepted());
  QSignalSpy shown(window.get(), &MainWindow::snapshotShown);
  QDropEvent drop(centre, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(window.get(), &drop);
  ASSERT_TRUE(shown.wait(kWaitMs)) << errors.join("; ").toStdString();
  EXPECT_EQ(window->snapshotList()->model()->rowCount(), 3);
}

TEST_F(WindowFixture, OpenRecentListsOpenedDatasetsAndPrunesMissingOnes) {
  const auto a = sample("a", 1);
  const auto b = sample("b", 1);
  ASSERT_TRUE(openAndWait(a));
  ASSERT_TRUE(openAndWait(b));
  const auto entries = [&] {
    QStringList paths;
    emit window->recentMenu()->aboutToShow();
    for (QAction* act : window->recentMenu()->actions())
      if (!act->data().toString().isEmpty()) paths << act->data().toString();
    return paths;
  };
  QStringList e = entries();
  ASSERT_EQ(e.size(), 2);
  EXPECT_EQ(e[0], q(b));
  EXPECT_EQ(e[1], q(a));
  std::filesystem::remove_all(a);
  e = entries();
  ASSERT_EQ(e.size(), 1);
  EXPECT_EQ(e[0], q(b));
}

// What loading found odd but a real recording may do (Dataset::warnings) stands above the list,
// and goes with its dataset.
TEST_F(WindowFixture, TheDatasetsWarningsAreShownUntilAnotherOpens) {
  const auto dir = sample("odd");
  const std::string csv = test::readText(dir / "snapshots.csv");
  const auto at = csv.find(",0.75,");  // s0's second sonar reading
  ASSERT_NE(at, std::string::npos) << csv;
  test::writeText(dir / "snapshots.csv", std::string(csv).replace(at, 6, ",750,"));
  ASSERT_TRUE(openAndWait(dir));
  QLabel* w = window->datasetPanel()->warnings();
  EXPECT_TRUE(w->isVisible());
  EXPECT_TRUE(w->text().contains("1 sonar reading(s) in 1 snapshot(s) exceed")) << w->text().toStdString();
  EXPECT_TRUE(w->text().contains("millimetres")) << w->text().toStdString();
  EXPECT_TRUE(errors.isEmpty());  // a warning, not an error
  ASSERT_TRUE(openAndWait(sample("plain")));
  EXPECT_FALSE(w->isVisible());
}

// The status bar's Cancel stops a dataset load too (it checks between snapshots); nothing opens,
// nothing is reported, and the next open works.
TEST_F(WindowFixture, CancelStopsALoad) {
  QToolButton* cancel = nullptr;
  for (QToolButton* b : window->findChildren<QToolButton*>())
    if (b->text() == "Cancel") cancel = b;
  ASSERT_NE(cancel, nullptr);
  const auto dir = sample("four", 4);  // the sample grid holds 4
  QSignalSpy opened(window.get(), &MainWindow::datasetOpened);
  QSignalSpy reported(window.get(), &MainWindow::errorReported);
  window->openDataset(q(dir));
  EXPECT_TRUE(window->isLoading());
  EXPECT_TRUE(cancel->isVisible());
  cancel->click();
  EXPECT_FALSE(window->isLoading());
  EXPECT_FALSE(opened.wait(1000));  // the job comes back and is dropped
  EXPECT_EQ(reported.count(), 0);
  EXPECT_EQ(window->dataset(), nullptr);
  EXPECT_FALSE(cancel->isVisible());
  ASSERT_TRUE(openAndWait(dir));
  EXPECT_EQ(window->snapshotList()->model()->rowCount(), 4);
}

TEST_F(WindowFixture, CloseDatasetReturnsToTheStart) {
  ASSERT_TRUE(openAndWait(sample()));
  window->closeDataset();
  EXPECT_EQ(window->dataset(), nullptr);
  EXPECT_EQ(window->windowTitle(), "HomingLab");
  EXPECT_TRUE(window->snapshotView()->showingMessage());
  EXPECT_EQ(window->sensorPanel()->value(SensorPanel::kId), QString::fromUtf8("\u2014"));
}

}  // namespace
}  // namespace hl::gui
