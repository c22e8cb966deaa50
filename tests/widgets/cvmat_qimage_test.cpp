#include "widgets/cvmat_qimage.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace hl {
namespace {

TEST(MatToQImage, GreyKeepsValues) {
  cv::Mat m(2, 3, CV_8UC1);
  for (int i = 0; i < 6; ++i) m.data[i] = static_cast<uchar>(40 * i);
  const QImage img = matToQImage(m);
  ASSERT_FALSE(img.isNull());
  EXPECT_EQ(img.format(), QImage::Format_Grayscale8);
  EXPECT_EQ(img.size(), QSize(3, 2));
  EXPECT_EQ(qGray(img.pixel(2, 1)), 200);
  EXPECT_EQ(qGray(img.pixel(0, 0)), 0);
}

TEST(MatToQImage, BgrBecomesRgb) {
  cv::Mat m(1, 2, CV_8UC3, cv::Scalar(10, 20, 30));  // B, G, R
  const QImage img = matToQImage(m);
  ASSERT_FALSE(img.isNull());
  const QRgb p = img.pixel(1, 0);
  EXPECT_EQ(qRed(p), 30);
  EXPECT_EQ(qGreen(p), 20);
  EXPECT_EQ(qBlue(p), 10);
}

TEST(MatToQImage, BgraKeepsAlpha) {
  cv::Mat m(1, 1, CV_8UC4, cv::Scalar(10, 20, 30, 128));
  const QRgb p = matToQImage(m).pixel(0, 0);
  EXPECT_EQ(qRed(p), 30);
  EXPECT_EQ(qBlue(p), 10);
  EXPECT_EQ(qAlpha(p), 128);
}

TEST(MatToQImage, RespectsStrideOfSubImages) {
  cv::Mat big(10, 10, CV_8UC1, cv::Scalar(0));
  big(cv::Rect(3, 4, 5, 2)).setTo(99);
  const QImage img = matToQImage(big(cv::Rect(3, 4, 5, 2)));  // not continuous
  ASSERT_EQ(img.size(), QSize(5, 2));
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 5; ++x) EXPECT_EQ(qGray(img.pixel(x, y)), 99);
}

TEST(MatToQImage, OwnsItsPixels) {
  QImage img;
  {
    cv::Mat m(4, 4, CV_8UC1, cv::Scalar(7));
    img = matToQImage(m);
  }
  EXPECT_EQ(qGray(img.pixel(3, 3)), 7);
}

TEST(MatToQImage, SixteenBitGrey) {
  cv::Mat m(1, 1, CV_16UC1, cv::Scalar(65535));
  const QImage img = matToQImage(m);
  EXPECT_EQ(img.format(), QImage::Format_Grayscale16);
  EXPECT_EQ(qGray(img.pixel(0, 0)), 255);
}

TEST(MatToQImage, UnsupportedOrEmptyGivesNull) {
  EXPECT_TRUE(matToQImage(cv::Mat()).isNull());
  EXPECT_TRUE(matToQImage(cv::Mat(2, 2, CV_32FC3)).isNull());
  EXPECT_TRUE(matToQImage(cv::Mat(2, 2, CV_64FC1)).isNull());
}

TEST(DepthToQImage, FalseColourAndNoReading) {
  cv::Mat d(1, 5, CV_32FC1);
  d.at<float>(0, 0) = 0.0f;                                     // no reading
  d.at<float>(0, 1) = std::numeric_limits<float>::quiet_NaN();  // no reading
  d.at<float>(0, 2) = 1.0f;                                     // near
  d.at<float>(0, 3) = 3.0f;                                     // far
  d.at<float>(0, 4) = -1.0f;                                    // no reading
  const DepthRange range{1.0, 3.0};
  const QImage img = depthToQImage(d, range);
  ASSERT_EQ(img.size(), QSize(5, 1));
  EXPECT_EQ(img.pixel(0, 0), kNoReadingColour);
  EXPECT_EQ(img.pixel(1, 0), kNoReadingColour);
  EXPECT_EQ(img.pixel(4, 0), kNoReadingColour);
  EXPECT_EQ(img.pixel(2, 0), falseColour(0.0));
  EXPECT_EQ(img.pixel(3, 0), falseColour(1.0));
  EXPECT_NE(falseColour(0.0), falseColour(1.0));
}

TEST(DepthToQImage, RejectsNonFloat) { EXPECT_TRUE(depthToQImage(cv::Mat(2, 2, CV_16UC1), {}).isNull()); }

TEST(FalseColour, NoReadingGreyIsNotInTheMap) {
  for (int i = 0; i <= 255; ++i) EXPECT_NE(falseColour(i / 255.0), kNoReadingColour);
}

TEST(FalseColour, ClampsOutOfRange) {
  EXPECT_EQ(falseColour(-3.0), falseColour(0.0));
  EXPECT_EQ(falseColour(7.0), falseColour(1.0));
  EXPECT_EQ(depthColour(10.0, {1.0, 2.0}), falseColour(1.0));
}

TEST(AutoDepthRange, IgnoresPixelsWithoutReading) {
  cv::Mat d(10, 10, CV_32FC1, cv::Scalar(0));
  d(cv::Rect(0, 0, 10, 5)).setTo(2.0);
  d(cv::Rect(0, 5, 10, 4)).setTo(4.0);
  const auto r = autoDepthRange(d);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->near, 2.0);
  EXPECT_DOUBLE_EQ(r->far, 4.0);
}

TEST(AutoDepthRange, NoReadingsGivesNullopt) {
  EXPECT_FALSE(autoDepthRange(cv::Mat(3, 3, CV_32FC1, cv::Scalar(0))));
  EXPECT_FALSE(autoDepthRange(cv::Mat()));
}

TEST(AutoDepthRange, FlatMapStillHasARange) {
  const auto r = autoDepthRange(cv::Mat(3, 3, CV_32FC1, cv::Scalar(1.5)));
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->valid());
  EXPECT_LE(r->near, 1.5);
  EXPECT_GE(r->far, 1.5);
}

TEST(NiceTicks, RoundEvenlySpacedInside) {
  const auto t = niceTicks(0.37, 4.2, 6);
  ASSERT_GE(t.size(), 2u);
  EXPECT_LE(t.size(), 6u);
  EXPECT_GE(t.front(), 0.37);
  EXPECT_LE(t.back(), 4.2);
  const double step = t[1] - t[0];
  for (size_t i = 1; i < t.size(); ++i) EXPECT_NEAR(t[i] - t[i - 1], step, 1e-9);
  EXPECT_NEAR(std::remainder(t[0], step), 0.0, 1e-9);
  EXPECT_TRUE(niceTicks(2.0, 1.0, 5).empty());
}

}  // namespace
}  // namespace hl
