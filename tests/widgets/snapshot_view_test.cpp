#include "widgets/snapshot_view.h"

#include <gtest/gtest.h>

#include "geometry/angles.h"
#include "sample_dataset.h"
#include "widgets/depth_view.h"
#include "widgets/image_view.h"
#include "widgets/view_panel.h"

namespace hl {
namespace {

TEST(SnapshotView, OneTabPerViewWithImageAndDepth) {
  SnapshotView sv;
  EXPECT_TRUE(sv.showingMessage());
  const Dataset meta = test::sampleMeta();
  sv.setViews(test::sampleViews(meta, 0));
  EXPECT_FALSE(sv.showingMessage());
  ASSERT_EQ(sv.viewCount(), 2);
  EXPECT_EQ(sv.panel(0)->imageView()->image().size(), QSize(test::kPanoWidth, test::kPanoHeight));
  EXPECT_TRUE(sv.panel(0)->depthView()->isHidden());  // the panorama has no depth
  EXPECT_TRUE(describeView(sv.panel(0)->view().spec).endsWith(", no depth"))
      << describeView(sv.panel(0)->view().spec).toStdString();
  EXPECT_FALSE(sv.panel(1)->depthView()->isHidden());
  EXPECT_EQ(sv.panel(1)->depthView()->imageView()->image().size(), QSize(test::kStripWidth, test::kStripHeight));
}

TEST(SnapshotView, SteppingKeepsTheOpenTab) {
  SnapshotView sv;
  const Dataset meta = test::sampleMeta();
  sv.setViews(test::sampleViews(meta, 0));
  sv.setCurrentView(1);
  ViewPanel* strip = sv.panel(1);
  sv.setViews(test::sampleViews(meta, 1));
  EXPECT_EQ(sv.currentView(), 1);
  EXPECT_EQ(sv.panel(1), strip);  // reused, so its zoom is kept
  sv.showMessage("broken");
  EXPECT_TRUE(sv.showingMessage());
  EXPECT_EQ(sv.message(), "broken");
  sv.setViews({});
  EXPECT_TRUE(sv.showingMessage());
  EXPECT_EQ(sv.viewCount(), 0);
}

TEST(ViewPanel, DescribesThePixelUnderTheMouse) {
  const Dataset meta = test::sampleMeta();
  const std::vector<View> views = test::sampleViews(meta, 0);
  const QString pano = describePixel(views[0], QPointF(35.6, 10));
  EXPECT_TRUE(pano.contains("u 36, v 10")) << pano.toStdString();
  EXPECT_TRUE(pano.contains("bearing")) << pano.toStdString();
  EXPECT_TRUE(pano.contains("elevation")) << pano.toStdString();
  EXPECT_FALSE(pano.contains("depth")) << pano.toStdString();
  const QString strip = describePixel(views[1], QPointF(36, 10));
  EXPECT_TRUE(strip.contains("depth 2.800 m")) << strip.toStdString();
  EXPECT_TRUE(describePixel(views[1], QPointF(5, 1)).contains("no depth reading"));
  EXPECT_TRUE(describeView(views[0].spec).startsWith(QString::fromUtf8("pano: panorama 72×16")));
  EXPECT_TRUE(describeView(views[1].spec).contains("5 sub-images, depth"));
}

}  // namespace
}  // namespace hl
