// The image-difference panel through the real main window: the RIDF of the pair shown and,
// on a grid of panoramas, the IDF to home over every cell, both following the pair; on a
// dataset of stereo strips each side says why it is empty.
#include <gtest/gtest.h>

#include <QSignalSpy>

#include "geometry/angles.h"
#include "widgets/dataset_panel.h"
#include "widgets/image_difference_panel.h"
#include "workbench_fixture.h"

namespace hl::gui {
namespace {

TEST_F(WorkbenchFixture, ImageDifferencePanelFollowsThePair) {
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "room-panorama"));
  ASSERT_TRUE(waitUntilDrained());
  ImageDifferencePanel* idf = window->imageDifferencePanel();
  ASSERT_TRUE(idf->ridf()) << idf->ridfText().toStdString();
  ASSERT_TRUE(idf->idfMap()) << idf->mapText().toStdString();
  const Dataset& ds = *window->dataset();
  const IdfMap& m = *idf->idfMap();
  EXPECT_EQ(m.home, ds.snapshots[static_cast<size_t>(window->workbench()->home())].id);
  // Every cell has a value; home's own is 0 and the smallest.
  int cells = 0;
  for (const auto& v : m.values) cells += v ? 1 : 0;
  EXPECT_EQ(cells, 170);
  const Snapshot& home = ds.snapshots[static_cast<size_t>(window->workbench()->home())];
  ASSERT_TRUE(home.cell);
  EXPECT_NEAR(*m.at(*home.cell), 0.0, 1e-12);
  EXPECT_NEAR(m.min, 0.0, 1e-12);
  EXPECT_GT(m.max, 0.01);
  // The RIDF: one sample per prepared column (ridf.width 180), its minimum near 0 (a shared heading).
  EXPECT_EQ(idf->ridf()->values.size(), 180u);
  EXPECT_LT(std::abs(rad2deg(idf->ridf()->minimum.heading_change)), 10.0);
  EXPECT_TRUE(idf->mapText().contains("IDF to home")) << idf->mapText().toStdString();
  savePanel(idf, "image-difference");

  // Another current snapshot: a new curve and the map's current cell with it.
  const std::vector<double> before = idf->ridf()->values;
  QSignalSpy shown(window.get(), &MainWindow::resultsShown);
  const int next = (window->workbench()->current() + 40) % static_cast<int>(ds.snapshots.size());
  emit window->datasetPanel()->currentChosen(next);
  ASSERT_TRUE(shown.wait(kWaitMs));
  ASSERT_TRUE(waitUntilDrained());
  ASSERT_TRUE(idf->ridf());
  EXPECT_NE(idf->ridf()->values, before);
  const auto d = m.at(*ds.snapshots[static_cast<size_t>(next)].cell);
  ASSERT_TRUE(d);
  EXPECT_TRUE(idf->mapText().contains(QString::number(*d, 'f', 3))) << idf->mapText().toStdString();
}

TEST_F(WorkbenchFixture, ImageDifferencePanelSaysWhyOnStereoStrips) {
  ASSERT_TRUE(openAndCompare(sourceRoot() / "datasets" / "lab-stereo"));
  ASSERT_TRUE(waitUntilDrained());
  ImageDifferencePanel* idf = window->imageDifferencePanel();
  EXPECT_FALSE(idf->ridf());
  EXPECT_TRUE(idf->ridfText().contains("panoramas")) << idf->ridfText().toStdString();
  EXPECT_FALSE(idf->idfMap());
  EXPECT_TRUE(idf->mapText().contains("panorama view")) << idf->mapText().toStdString();
  EXPECT_TRUE(errors.isEmpty()) << errors.join("; ").toStdString();
}

}  // namespace
}  // namespace hl::gui
