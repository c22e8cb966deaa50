// Renderer behaviour: determinism, thread independence, validation, and texture richness
// of every named world.
#include <cstring>

#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "geometry/angles.h"
#include "sim/projection.h"
#include "sim/render.h"
#include "sim/views.h"
#include "sim/world.h"

namespace hl {
namespace {

bool sameBytes(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  if (a.empty()) return true;
  return std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

const Pose kPose{.x = 0.5, .y = -0.3, .heading = 0.8, .tilt = {0.05, -0.03}};

TEST(Render, OutputsMatchTheSpec) {
  const World lab = makeWorld("lab");
  for (const ViewSpec& spec :
       {simStripSpec(80, 60), simPanoramaSpec(180, 40), simRgbdSpec(64, 48), simOmniRawSpec(64)}) {
    const View v = render(lab, spec, kPose, {.supersample = 1, .threads = 1});
    EXPECT_EQ(v.spec.name, spec.name);
    EXPECT_EQ(v.image.type(), CV_8UC3);
    EXPECT_EQ(v.image.size(), spec.imageSize());
    EXPECT_EQ(v.depth.type(), CV_32FC1);
    EXPECT_EQ(v.depth.size(), spec.imageSize());
  }
  ViewSpec no_depth = simPanoramaSpec(90, 20);
  no_depth.depth = {};
  EXPECT_TRUE(render(lab, no_depth, kPose).depth.empty());
}

TEST(Render, SameSeedSameBytesAnyThreadCount) {
  const ViewSpec spec = simStripSpec(96, 72);
  const View a = render(makeWorld("lab", 5), spec, kPose, {.supersample = 2, .threads = 1});
  const View b = render(makeWorld("lab", 5), spec, kPose, {.supersample = 2, .threads = 2});
  const View c = render(makeWorld("lab", 5), spec, kPose, {.supersample = 2, .threads = 3});
  EXPECT_TRUE(sameBytes(a.image, b.image));
  EXPECT_TRUE(sameBytes(a.depth, b.depth));
  EXPECT_TRUE(sameBytes(a.image, c.image));
  EXPECT_TRUE(sameBytes(a.depth, c.depth));
  const View other = render(makeWorld("lab", 6), spec, kPose, {.supersample = 2, .threads = 2});
  EXPECT_FALSE(sameBytes(a.image, other.image));  // the seed changes the textures...
  EXPECT_TRUE(sameBytes(a.depth, other.depth));   // ...but not the lab's geometry
}

TEST(Render, OddSupersampleGivesTheSameDepth) {
  const World lab = makeWorld("lab");
  const ViewSpec spec = simRgbdSpec(64, 48);
  const View a = render(lab, spec, kPose, {.supersample = 1, .threads = 1});
  const View b = render(lab, spec, kPose, {.supersample = 2, .threads = 1});
  const View c = render(lab, spec, kPose, {.supersample = 3, .threads = 1});
  EXPECT_TRUE(sameBytes(a.depth, b.depth));
  EXPECT_TRUE(sameBytes(a.depth, c.depth));
}

TEST(Render, RejectsBadInput) {
  const World lab = makeWorld("lab");
  EXPECT_THROW(render(lab, simRgbdSpec(), kPose, {.supersample = 0}), std::invalid_argument);
  EXPECT_THROW(render(lab, simRgbdSpec(), kPose, {.supersample = 17}), std::invalid_argument);
  ViewSpec broken = simRgbdSpec();
  broken.pinhole.fx = 0;
  EXPECT_THROW(render(lab, broken, kPose), std::invalid_argument);
  Pose bad = kPose;
  bad.x = std::nan("");
  EXPECT_THROW(render(lab, simRgbdSpec(), bad), std::invalid_argument);
}

TEST(Render, OmniOutsideTheRingIsBlackWithoutDepth) {
  const ViewSpec spec = simOmniRawSpec(120);
  const View v = render(makeWorld("lab"), spec, kPose, {.supersample = 2, .threads = 2});
  EXPECT_EQ(v.image.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(v.image.at<cv::Vec3b>(60, 60), cv::Vec3b(0, 0, 0));  // inside r_inner
  EXPECT_EQ(v.depth.at<float>(60, 60), 0.0f);
  EXPECT_GT(v.depth.at<float>(60, 60 - 30), 0.0f);  // on the ring
}

TEST(Render, FieldSkyHasNoDepth) {
  const ViewSpec spec = simPanoramaSpec(360, 75);
  const View v = render(makeWorld("field"), spec, Pose{}, {.supersample = 1, .threads = 2});
  int sky = 0;
  for (int c = 0; c < v.depth.cols; ++c) sky += v.depth.at<float>(0, c) == 0.0f;  // +30 deg: mostly sky
  EXPECT_GT(sky, v.depth.cols / 2);
  for (int c = 0; c < v.depth.cols; ++c) EXPECT_GT(v.depth.at<float>(v.depth.rows - 1, c), 0.0f);  // ground
  // Every range fits Depth16 at 1 mm, even from a corner of the open area.
  const View corner = render(makeWorld("field"), spec, Pose{.x = 3.5, .y = 3.5, .heading = -2.3, .tilt = {}},
                             {.supersample = 1, .threads = 2});
  double max_depth = 0;
  cv::minMaxLoc(corner.depth, nullptr, &max_depth);
  EXPECT_GT(max_depth, 20.0);
  EXPECT_LT(max_depth, 65.5);
}

struct Richness {
  double stddev = 0, gradient = 0;
  int fast = 0, sift = 0;
};

Richness measure(const cv::Mat& bgr) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  Richness r;
  cv::Scalar mean, sd;
  cv::meanStdDev(grey, mean, sd);
  r.stddev = sd[0];
  cv::Mat gx, gy, mag;
  cv::Sobel(grey, gx, CV_32F, 1, 0);
  cv::Sobel(grey, gy, CV_32F, 0, 1);
  cv::magnitude(gx, gy, mag);
  r.gradient = cv::mean(mag)[0];
  std::vector<cv::KeyPoint> kp;
  cv::FAST(grey, kp, 20);
  r.fast = static_cast<int>(kp.size());
  kp.clear();
  cv::SIFT::create()->detect(grey, kp);
  r.sift = static_cast<int>(kp.size());
  return r;
}

// Every world is textured richly enough for feature methods: each 320 x 240 strip
// sub-image (and the panorama) has contrast, gradients, FAST corners and SIFT keypoints.
TEST(Render, EveryWorldIsRichlyTextured) {
  for (const std::string& name : worldNames()) {
    const World w = makeWorld(name, 3);
    const Eigen::Vector2d c = w.open_area.center();
    const Pose pose{.x = c.x() + 0.2, .y = c.y() - 0.1, .heading = 1.0, .tilt = {}};
    const ViewSpec strip = simStripSpec(320, 240);
    const View v = render(w, strip, pose, {.supersample = 2, .threads = 2});
    for (int i = 0; i < 5; ++i) {
      const Richness r = measure(v.image(cv::Rect(320 * i, 0, 320, 240)));
      EXPECT_GT(r.stddev, 15) << name << " sub-image " << i;
      EXPECT_GT(r.gradient, 12) << name << " sub-image " << i;
      EXPECT_GT(r.fast, 80) << name << " sub-image " << i;
      EXPECT_GT(r.sift, 50) << name << " sub-image " << i;
    }
    const Richness p = measure(render(w, simPanoramaSpec(), pose, {.supersample = 2, .threads = 2}).image);
    EXPECT_GT(p.sift, 250) << name << " panorama";
  }
}

// Textures are fixed to surfaces: SIFT matches between two nearby views agree with the
// ground-truth geometry (keypoint in A, its depth, the relative pose -> keypoint in B).
TEST(Render, SiftFeaturesAreStableAcrossViews) {
  const World lab = makeWorld("lab", 8);
  const ViewSpec spec = simRgbdSpec(320, 240);
  const Pose a{.x = 0.0, .y = 0.0, .heading = 0.2, .tilt = {}};
  const Pose b{.x = 0.15, .y = 0.08, .heading = 0.3, .tilt = {0.03, -0.02}};
  const View va = render(lab, spec, a, {.supersample = 2, .threads = 2});
  const View vb = render(lab, spec, b, {.supersample = 2, .threads = 2});
  auto sift = cv::SIFT::create();
  std::vector<cv::KeyPoint> ka, kb;
  cv::Mat da, db, ga, gb;
  cv::cvtColor(va.image, ga, cv::COLOR_BGR2GRAY);
  cv::cvtColor(vb.image, gb, cv::COLOR_BGR2GRAY);
  sift->detectAndCompute(ga, cv::noArray(), ka, da);
  sift->detectAndCompute(gb, cv::noArray(), kb, db);
  std::vector<std::vector<cv::DMatch>> knn;
  cv::BFMatcher(cv::NORM_L2).knnMatch(da, db, knn, 2);
  int good = 0, consistent = 0;
  for (const auto& m : knn) {
    if (m.size() < 2 || m[0].distance > 0.7f * m[1].distance) continue;
    const cv::Point2d pa = ka[static_cast<size_t>(m[0].queryIdx)].pt, pb = kb[static_cast<size_t>(m[0].trainIdx)].pt;
    const auto p = va.point(pa);
    if (!p) continue;
    const auto predicted = projectToPixel(spec, b.worldToRobot(a.robotToWorld(*p)));
    if (!predicted) continue;
    ++good;
    consistent += cv::norm(*predicted - pb) < 2.0;
  }
  std::printf("[ measured ] %d ratio-test matches, %d within 2 px of the geometry\n", good, consistent);
  // Measured (this test): 414 matches, 413 consistent.
  EXPECT_GT(good, 390);
  EXPECT_GE(consistent, good - 3);
}

}  // namespace
}  // namespace hl
