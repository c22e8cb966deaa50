// Colour moments and column segments (the project's own descriptors), and ExtractorOptions' check and key.
#include <gtest/gtest.h>

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "extract_fixtures.h"
#include "features/colour_moments.h"
#include "features/column_segments.h"
#include "features/extractor.h"
#include "sim/views.h"
#include "sim_views.h"

namespace hl {
namespace {

using test::named;
using test::pano;

TEST(ColourMoments, OneRowPerKeypointInRange) {
  for (const std::string& name : {std::string("sift-upright"), std::string("orb"), std::string("column-segments")}) {
    ExtractorOptions o = named(name);
    o.colour = true;
    const FeatureSet f = extractFeatures(pano(), o);
    ASSERT_EQ(f.colour.rows, static_cast<int>(f.size())) << name;
    ASSERT_EQ(f.colour.cols, kColourMomentDims);
    ASSERT_EQ(f.colour.type(), CV_32F);
    EXPECT_TRUE(cv::checkRange(f.colour, true, nullptr, -1.0, 1.0 + 1e-6)) << name;
    // The lab is not grey: the moments vary between features.
    cv::Scalar mean, sd;
    cv::meanStdDev(f.colour.col(0), mean, sd);
    EXPECT_GT(sd[0], 0.05) << name;
  }
}

TEST(ColourMoments, InvariantToChannelGainAndOffset) {
  cv::Mat patch(21, 21, CV_8UC3);
  cv::RNG rng(7);
  for (int y = 0; y < patch.rows; ++y)
    for (int x = 0; x < patch.cols; ++x) {
      const double t = rng.uniform(0.0, 1.0), u = rng.uniform(0.0, 1.0);
      // R follows t, G follows -t, B follows u: C_RG ~ -1, C_RB ~ 0, C_GB ~ 0.
      patch.at<cv::Vec3b>(y, x) =
          cv::Vec3b(cv::saturate_cast<uchar>(40 + 150 * u), cv::saturate_cast<uchar>(200 - 150 * t + 10 * u),
                    cv::saturate_cast<uchar>(30 + 180 * t));
    }
  const std::vector<cv::Rect> all{cv::Rect(0, 0, 21, 21)};
  const cv::Mat c = colourMoments(patch, all);
  EXPECT_LT(c.at<float>(0, 0), -0.9f);
  EXPECT_NEAR(c.at<float>(0, 1), 0.0f, 0.2f);
  // Each channel scaled and offset separately (an illuminant change, a brightness change).
  std::vector<cv::Mat> ch;
  cv::split(patch, ch);
  ch[0].convertTo(ch[0], CV_8U, 0.6, 20);
  ch[1].convertTo(ch[1], CV_8U, 1.2, -10);
  ch[2].convertTo(ch[2], CV_8U, 0.5, 0);
  cv::Mat changed;
  cv::merge(ch, changed);
  const cv::Mat c2 = colourMoments(changed, all);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(c2.at<float>(0, k), c.at<float>(0, k), 0.02f) << k;
}

TEST(ColourMoments, FeaturesKeepTheirMomentsUnderUniformBrightnessScale) {
  const View& v = pano();
  const FeatureSet f = extractFeatures(v, named("sift-upright"));
  cv::Mat darker;
  v.image.convertTo(darker, CV_8U, 0.7);
  const cv::Mat a = colourMoments(v.image, f.keypoints);
  const cv::Mat b = colourMoments(darker, f.keypoints);
  int close = 0;
  for (int i = 0; i < a.rows; ++i) close += cv::norm(a.row(i), b.row(i)) < 0.05;
  std::printf("[ measured ] %d of %d moments within 0.05 after scaling by 0.7\n", close, a.rows);
  EXPECT_GE(close, static_cast<int>(0.99 * a.rows));  // measured (this test): 1,306 of 1,308
  // Not trivially so: a different patch has different moments.
  const cv::Mat other = colourMoments(v.image, std::vector<cv::Rect>{cv::Rect(0, 0, v.image.cols, v.image.rows)});
  int differ = 0;
  for (int i = 0; i < a.rows; ++i) differ += cv::norm(a.row(i), other.row(0)) > 0.1;
  std::printf("[ measured ] %d of %d differ from the whole image's by more than 0.1\n", differ, a.rows);
  EXPECT_GE(differ, static_cast<int>(0.99 * a.rows));  // measured (this test): 1,308 of 1,308
}

TEST(ColumnSegments, FindsTheRunBetweenTwoEdges) {
  // One column pattern everywhere: dark above row 20, red rows 20..59, black below.
  View v;
  v.spec = ViewSpec::makePinhole("mono", ViewKind::Mono, pinholeFromFov(8, 100, 1.0));
  v.image = cv::Mat(100, 8, CV_8UC3, cv::Scalar(10, 10, 10));
  v.image.rowRange(20, 60).setTo(cv::Scalar(20, 30, 220));
  v.image.rowRange(60, 100).setTo(cv::Scalar(5, 5, 5));
  ExtractorOptions o = named("column-segments");
  o.segment_column_step = 2;
  const FeatureSet f = extractFeatures(v, o);
  ASSERT_EQ(f.size(), 4u);  // columns 0, 2, 4, 6
  for (std::size_t i = 0; i < f.size(); ++i) {
    const cv::KeyPoint& k = f.keypoints[i];
    EXPECT_EQ(static_cast<int>(k.pt.x) % 2, 0);
    EXPECT_NEAR(k.pt.y, 39.5f, 1.0f);
    EXPECT_NEAR(k.size, 40.0f, 1.0f);
    EXPECT_EQ(k.angle, 0.0f);
    const float* d = f.descriptors.ptr<float>(static_cast<int>(i));
    EXPECT_NEAR(d[0], 0.40f, 0.01f);         // length / height
    EXPECT_NEAR(d[1], 0.395f, 0.01f);        // centre row / height
    EXPECT_NEAR(d[4], 220.0f / 255, 0.03f);  // mean R
    EXPECT_NEAR(d[2], 20.0f / 255, 0.03f);   // mean B
    EXPECT_LT(d[7], 0.1f);                   // R hardly varies along it
    EXPECT_GT(d[9], 0.0f);                   // brighter below the top edge
    EXPECT_LT(d[10], 0.0f);                  // and darker than what follows
  }
  o.segment_min_length = 42;  // longer than the 40 +- 1 px found above
  EXPECT_EQ(extractFeatures(v, o).size(), 0u);
}

TEST(ColumnSegments, OnPanoramaTheyAreLongEnoughAndOnScannedColumns) {
  const View& v = pano();
  ExtractorOptions o = named("column-segments");
  o.segment_column_step = 3;
  const FeatureSet f = extractFeatures(v, o);
  ASSERT_GE(f.size(), 100u);
  ASSERT_EQ(f.descriptors.cols, 11);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const cv::KeyPoint& k = f.keypoints[i];
    EXPECT_GE(k.size, static_cast<float>(o.segment_min_length));
    EXPECT_EQ(static_cast<int>(k.pt.x) % 3, 0);
    EXPECT_GE(k.response, o.segment_min_gradient);
    EXPECT_NEAR(f.descriptors.at<float>(static_cast<int>(i), 0) * static_cast<float>(v.image.rows), k.size, 1e-3);
  }
  // A higher gradient threshold finds fewer.
  o.segment_min_gradient = 60;
  EXPECT_LT(extractFeatures(v, o).size(), f.size());
}

// Smallest descriptor distance from a's segment i to b's segments centred within 8 px of
// (u, v) (u wrapping round the panorama); also which one, -1 if none is there.
std::pair<double, int> nearestAround(const FeatureSet& a, int i, const FeatureSet& b, float u, float v, float width) {
  double best = std::numeric_limits<double>::max();
  int which = -1;
  for (std::size_t j = 0; j < b.size(); ++j) {
    float du = std::abs(b.keypoints[j].pt.x - u);
    du = std::min(du, width - du);
    if (du > 8.0f || std::abs(b.keypoints[j].pt.y - v) > 8.0f) continue;
    const double d = cv::norm(a.descriptors.row(i), b.descriptors.row(static_cast<int>(j)));
    if (d < best) best = d, which = static_cast<int>(j);
  }
  return {best, which};
}

TEST(ColumnSegments, KeepTheirDescriptorsWhileTheRobotMoves) {
  // 10 cm apart on the floor: bearings move by a few pixels, colours stay.
  const View& a = pano();
  const View& b = testing::simView("lab", simPanoramaSpec(), Pose{.x = 0.6, .y = 0.2});
  const float width = static_cast<float>(a.image.cols);
  const FeatureSet fa = extractFeatures(a, named("column-segments"));
  const FeatureSet fb = extractFeatures(b, named("column-segments"));
  std::vector<double> here, opposite, colour;
  for (int i = 0; i < static_cast<int>(fa.size()); ++i) {
    const cv::Point2f p = fa.keypoints[static_cast<std::size_t>(i)].pt;
    const auto [d, j] = nearestAround(fa, i, fb, p.x, p.y, width);
    // The same search half a turn away, where the scene is a different one.
    const double control = nearestAround(fa, i, fb, std::fmod(p.x + width / 2, width), p.y, width).first;
    if (j < 0 || control == std::numeric_limits<double>::max()) continue;
    here.push_back(d);
    opposite.push_back(control);
    colour.push_back(cv::norm(fa.descriptors.row(i).colRange(2, 5), fb.descriptors.row(j).colRange(2, 5)));
  }
  ASSERT_GE(here.size(), fa.size() / 2);
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  // Where the segment should be, it is: far closer than the best stranger at the same row.
  EXPECT_LT(median(here), 0.5 * median(opposite));
  // Its mean colour hardly changes (0.05 = 13 grey levels over B, G, R together).
  EXPECT_LT(median(colour), 0.05);
}

TEST(ExtractorOptions, CheckNamesTheField) {
  EXPECT_EQ(ExtractorOptions{}.check(), "");
  auto bad = [](auto set) {
    ExtractorOptions o;
    set(o);
    return o.check();
  };
  EXPECT_NE(bad([](ExtractorOptions& o) { o.name = "surf"; }).find("name"), std::string::npos);
  EXPECT_NE(bad([](ExtractorOptions& o) { o.max_features = -1; }).find("max_features"), std::string::npos);
  EXPECT_NE(bad([](ExtractorOptions& o) { o.sift_octave_layers = 0; }).find("sift_octave_layers"), std::string::npos);
  EXPECT_NE(bad([](ExtractorOptions& o) { o.sift_contrast_threshold = std::nan(""); }).find("sift_contrast_threshold"),
            std::string::npos);
  EXPECT_NE(bad([](ExtractorOptions& o) { o.sift_sigma = 0; }).find("sift_sigma"), std::string::npos);
  EXPECT_NE(bad([](ExtractorOptions& o) { o.orb_scale_factor = 1.0; }).find("orb_scale_factor"), std::string::npos);
  EXPECT_NE(bad([](ExtractorOptions& o) { o.akaze_threshold = -1; }).find("akaze_threshold"), std::string::npos);
  EXPECT_NE(bad([](ExtractorOptions& o) { o.segment_min_length = 1; }).find("segment_min_length"), std::string::npos);
  EXPECT_NE(bad([](ExtractorOptions& o) { o.segment_column_step = 0; }).find("segment_column_step"), std::string::npos);
  EXPECT_NE(bad([](ExtractorOptions& o) { o.seam_margin = -1; }).find("seam_margin"), std::string::npos);
}

TEST(ExtractorOptions, KeyChangesExactlyWithWhatChangesTheOutput) {
  const ExtractorOptions base = named("sift-upright");
  EXPECT_EQ(base.key().rfind("sift-upright;", 0), 0u) << base.key();
  auto key = [&](auto set) {
    ExtractorOptions o = base;
    set(o);
    return o.key();
  };
  EXPECT_NE(key([](ExtractorOptions& o) { o.name = "sift"; }), base.key());
  EXPECT_NE(key([](ExtractorOptions& o) { o.max_features = 100; }), base.key());
  EXPECT_NE(key([](ExtractorOptions& o) { o.sift_contrast_threshold = 0.03; }), base.key());
  EXPECT_NE(key([](ExtractorOptions& o) { o.sift_sigma = 1.6000000001; }), base.key());
  EXPECT_NE(key([](ExtractorOptions& o) { o.colour = true; }), base.key());
  EXPECT_NE(key([](ExtractorOptions& o) { o.seam_margin = 16; }), base.key());
  // ORB's and the segments' parameters do not touch SIFT's output, so not its key.
  EXPECT_EQ(key([](ExtractorOptions& o) { o.orb_levels = 4; }), base.key());
  EXPECT_EQ(key([](ExtractorOptions& o) { o.segment_min_length = 9; }), base.key());
  ExtractorOptions orb = named("orb");
  const std::string k = orb.key();
  orb.orb_fast_threshold = 10;
  EXPECT_NE(orb.key(), k);
}

}  // namespace
}  // namespace hl
