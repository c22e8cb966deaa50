#include "widgets/image_view.h"

#include <gtest/gtest.h>
#include <QSignalSpy>

#include "widgets/depth_legend.h"
#include "widgets/depth_view.h"

namespace hl {
namespace {

QImage solid(int w, int h) {
  QImage img(w, h, QImage::Format_RGB32);
  img.fill(Qt::red);
  return img;
}

TEST(ImageView, FitsUntilTheUserZooms) {
  ImageView v;
  v.resize(400, 300);
  v.show();
  v.setImage(solid(200, 100));
  EXPECT_TRUE(v.fitsWindow());
  const double fitted = v.zoom();
  EXPECT_GT(fitted, 1.0);  // 200x100 shown in 400x300 is magnified
  v.zoomBy(2.0);
  EXPECT_FALSE(v.fitsWindow());
  EXPECT_NEAR(v.zoom(), 2.0 * fitted, 1e-9);
  v.setImage(solid(200, 100));  // same size: zoom kept (stepping through snapshots)
  EXPECT_FALSE(v.fitsWindow());
  v.setImage(solid(50, 50));  // new size: fitted again
  EXPECT_TRUE(v.fitsWindow());
}

TEST(ImageView, NullImageShowsPlaceholder) {
  ImageView v;
  v.setPlaceholderText("no depth");
  v.setImage({});
  EXPECT_TRUE(v.image().isNull());
  v.zoomBy(2.0);  // harmless without an image
  EXPECT_TRUE(v.fitsWindow());
}

TEST(DepthView, LegendFollowsTheMap) {
  DepthView d;
  cv::Mat m(4, 4, CV_32FC1, cv::Scalar(0));
  m(cv::Rect(0, 0, 4, 2)).setTo(1.0);
  m(cv::Rect(0, 2, 4, 1)).setTo(3.0);
  d.setDepth(m);
  ASSERT_TRUE(d.range());
  EXPECT_DOUBLE_EQ(d.range()->near, 1.0);
  EXPECT_DOUBLE_EQ(d.range()->far, 3.0);
  EXPECT_EQ(d.legend()->range()->far, 3.0);
  d.setDepth(m, DepthRange{0.0, 5.0});
  EXPECT_DOUBLE_EQ(d.range()->far, 5.0);
  d.setDepth(cv::Mat(2, 2, CV_32FC1, cv::Scalar(0)));  // nothing has a reading: still shown, grey
  EXPECT_FALSE(d.range());
  EXPECT_EQ(d.legend()->range(), std::nullopt);
}

}  // namespace
}  // namespace hl
