#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include <opencv2/core.hpp>

#include "dataset/view_cloud.h"
#include "geometry/angles.h"

namespace hl {
namespace {

// An RGB-D view of 40x30 px whose depth rises with u, with no reading in row 0 and column 5,
// and a BGR image whose channels encode the pixel (b = u, g = v, r = 200).
View syntheticView() {
  View view;
  view.spec = ViewSpec::makePinhole("cam", ViewKind::Rgbd, pinholeFromFov(40, 30, deg2rad(60)));
  view.spec.mount.position = {0.1, 0.0, 0.5};
  view.depth = cv::Mat(30, 40, CV_32FC1);
  view.image = cv::Mat(30, 40, CV_8UC3);
  for (int v = 0; v < 30; ++v)
    for (int u = 0; u < 40; ++u) {
      view.depth.at<float>(v, u) = (v == 0 || u == 5) ? 0.0f : 1.0f + 0.25f * static_cast<float>(u);
      view.image.at<cv::Vec3b>(v, u) = {static_cast<std::uint8_t>(u), static_cast<std::uint8_t>(v), 200};
    }
  return view;
}

TEST(ViewCloud, PointsAreViewPointsAtTheSampledPixelsWithTheirColours) {
  const View view = syntheticView();
  CloudOptions o;
  o.stride = 1;
  o.max_depth = 100.0;
  const auto cloud = viewCloud(view, o);
  ASSERT_EQ(cloud.size(), static_cast<size_t>(29 * 39));  // every pixel but row 0 and column 5
  size_t i = 0;
  for (int v = 0; v < 30; ++v)
    for (int u = 0; u < 40; ++u) {
      const auto p = view.point({static_cast<double>(u), static_cast<double>(v)});
      if (!p) continue;
      ASSERT_LT(i, cloud.size());
      EXPECT_TRUE(cloud[i].position.isApprox(p->cast<float>(), 1e-6f)) << u << "," << v;
      EXPECT_EQ(cloud[i].b, u);
      EXPECT_EQ(cloud[i].g, v);
      EXPECT_EQ(cloud[i].r, 200);
      ++i;
    }
  EXPECT_EQ(i, cloud.size());
}

TEST(ViewCloud, StrideAndMaxDepthAreRespected) {
  const View view = syntheticView();
  CloudOptions o;
  o.stride = 3;
  o.max_depth = 5.0;  // depth 1 + u/4 <= 5 keeps u <= 16
  const auto cloud = viewCloud(view, o);
  size_t expected = 0;
  for (int v = 3; v < 30; v += 3)  // row 0 has no depth
    for (int u = 0; u <= 16; u += 3) expected += 1;
  EXPECT_EQ(cloud.size(), expected);
  for (const auto& c : cloud) {
    EXPECT_EQ(c.b % 3, 0) << "u not on the stride";
    EXPECT_EQ(c.g % 3, 0) << "v not on the stride";
    EXPECT_LE(c.b, 16) << "reading beyond max_depth kept";
  }
  o.max_depth = 100.0;
  EXPECT_GT(viewCloud(view, o).size(), expected);
}

TEST(ViewCloud, GreyImagesGiveGreyPointsAndMissingImagesMidGrey) {
  View view = syntheticView();
  cv::Mat grey(30, 40, CV_8UC1, cv::Scalar(77));
  view.image = grey;
  CloudOptions o;
  for (const auto& c : viewCloud(view, o)) EXPECT_TRUE(c.r == 77 && c.g == 77 && c.b == 77);
  view.image = cv::Mat();
  const auto cloud = viewCloud(view, o);
  ASSERT_FALSE(cloud.empty());
  EXPECT_EQ(cloud.front().r, 128);
}

TEST(ViewCloud, NoDepthGivesNoPoints) {
  View view = syntheticView();
  view.depth = cv::Mat();
  EXPECT_TRUE(viewCloud(view, CloudOptions{}).empty());
  view = syntheticView();
  view.depth.setTo(0.0f);
  EXPECT_TRUE(viewCloud(view, CloudOptions{}).empty());
}

TEST(ViewCloud, LevelRotatesEachPointAsLevelPointSays) {
  const View view = syntheticView();
  const Tilt tilt{.roll = deg2rad(20), .pitch = deg2rad(-7)};
  CloudOptions raw_o, level_o;
  level_o.level = tilt;
  const auto raw = viewCloud(view, raw_o);
  const auto level = viewCloud(view, level_o);
  ASSERT_EQ(raw.size(), level.size());
  for (size_t i = 0; i < raw.size(); ++i) {
    const Eigen::Vector3d expected = levelPoint(raw[i].position.cast<double>(), tilt);
    EXPECT_TRUE(level[i].position.isApprox(expected.cast<float>(), 1e-5f));
  }
  // Positive roll lifts the left side: the robot's y axis tips up in the levelled frame.
  const Eigen::Vector3d y = levelPoint(Eigen::Vector3d::UnitY(), {.roll = deg2rad(20)});
  EXPECT_NEAR(y.z(), std::sin(deg2rad(20)), 1e-12);
  EXPECT_NEAR(y.y(), std::cos(deg2rad(20)), 1e-12);
  EXPECT_NEAR(y.x(), 0.0, 1e-12);
}

TEST(ViewCloud, FloorSeenByARolledRobotIsHorizontalOnceLevelled) {
  // A camera 0.5 m up on the robot looks 35 degrees down at a flat floor 0.3 m below the
  // robot origin; the robot is rolled by 15 degrees. Depth is built so every pixel sees the floor.
  View view;
  view.spec = ViewSpec::makePinhole("cam", ViewKind::Rgbd, pinholeFromFov(32, 24, deg2rad(50)));
  view.spec.mount.position = {0.0, 0.0, 0.5};
  view.spec.mount.tilt = deg2rad(35);
  view.depth = cv::Mat(24, 32, CV_32FC1, cv::Scalar(0.0f));
  const Tilt tilt{.roll = deg2rad(15), .pitch = 0.0};
  const Eigen::Matrix3d l = tiltToLevel(tilt);
  const double floor_z = -0.3;
  for (int v = 0; v < 24; ++v)
    for (int u = 0; u < 32; ++u) {
      // The spec's point is linear in the depth: p(d) = c + d * w.
      const Eigen::Vector3d c = view.spec.mount.position;
      const Eigen::Vector3d w = *view.spec.point({static_cast<double>(u), static_cast<double>(v)}, 1.0f) - c;
      const double wz = (l * w).z();
      if (wz >= -1e-3) continue;
      const double d = (floor_z - (l * c).z()) / wz;
      if (d > 0 && d < 7.0) view.depth.at<float>(v, u) = static_cast<float>(d);
    }
  CloudOptions o;
  o.stride = 1;
  const auto raw = viewCloud(view, o);
  ASSERT_GT(raw.size(), 300u);
  float raw_min = 1e9f, raw_max = -1e9f;
  for (const auto& c : raw) raw_min = std::min(raw_min, c.position.z()), raw_max = std::max(raw_max, c.position.z());
  EXPECT_GT(raw_max - raw_min, 0.2f) << "the raw floor should be tilted";
  o.level = tilt;
  for (const auto& c : viewCloud(view, o)) EXPECT_NEAR(c.position.z(), floor_z, 1e-3);
}

TEST(ViewCloud, BadOptionsAndInputsAreNamed) {
  CloudOptions o;
  EXPECT_EQ(o.check(), "");
  o.stride = 0;
  EXPECT_NE(o.check().find("stride"), std::string::npos);
  EXPECT_THROW(viewCloud(syntheticView(), o), std::invalid_argument);
  o = CloudOptions{};
  o.max_depth = 0.0;
  EXPECT_NE(o.check().find("max_depth"), std::string::npos);
  o.max_depth = std::nan("");
  EXPECT_NE(o.check().find("max_depth"), std::string::npos);
  o = CloudOptions{};
  o.level = Tilt{.roll = std::nan(""), .pitch = 0.0};
  EXPECT_NE(o.check().find("level"), std::string::npos);

  View view = syntheticView();
  view.image = cv::Mat(10, 10, CV_8UC3, cv::Scalar(0, 0, 0));
  EXPECT_THROW(viewCloud(view, CloudOptions{}), std::invalid_argument);
  view = syntheticView();
  view.image = cv::Mat(30, 40, CV_16UC1, cv::Scalar(0));
  EXPECT_THROW(viewCloud(view, CloudOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace hl
