// Matching's errors and edge cases, and the conversion of kept matches to correspondences.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "pipeline/correspondences.h"
#include "features/matcher.h"
#include "match_fixtures.h"
#include "sim/views.h"
#include "sim_views.h"

namespace hl {
namespace {

using test::blankView;
using test::handSet;
using test::kHome;
using test::match;
using test::Pair;
using test::plain;
using test::stripPair;

// ---------------------------------------------------------------- errors and edge cases

TEST(Matcher, RejectsIncompatibleSets) {
  const View v = blankView();
  const FeatureSet f2 = handSet({{0, 1}, {1, 0}});
  const FeatureSet f3 = handSet({{0, 1, 2}, {1, 0, 2}});
  FeatureSet binary = f2;
  binary.descriptors = cv::Mat(2, 32, CV_8U, cv::Scalar(7));
  const MatchOptions o = plain();
  auto message = [&](const FeatureSet& a, const FeatureSet& b) {
    try {
      matchFeatures(v, a, v, b, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  const std::string types = message(f2, binary);
  EXPECT_NE(types.find("home"), std::string::npos) << types;
  EXPECT_NE(types.find("current"), std::string::npos) << types;
  EXPECT_NE(types.find("CV_32F"), std::string::npos) << types;
  EXPECT_NE(types.find("CV_8U"), std::string::npos) << types;
  const std::string widths = message(f2, f3);
  EXPECT_NE(widths.find("x 2"), std::string::npos) << widths;
  EXPECT_NE(widths.find("x 3"), std::string::npos) << widths;

  FeatureSet short_rows = f2;
  short_rows.keypoints.emplace_back(cv::Point2f(1, 1), 2.0f);
  EXPECT_NE(message(short_rows, f2).find("home"), std::string::npos);
  EXPECT_NE(message(f2, short_rows).find("current"), std::string::npos);
  FeatureSet doubles = f2;
  doubles.descriptors.convertTo(doubles.descriptors, CV_64F);
  EXPECT_NE(message(f2, doubles).find("CV_64F"), std::string::npos);
  FeatureSet bad_colour = f2;
  bad_colour.colour = cv::Mat(1, 3, CV_32F, cv::Scalar(0));
  EXPECT_NE(message(bad_colour, f2).find("colour"), std::string::npos);
}

TEST(Matcher, EmptySetsGiveEmptyResults) {
  const View v = blankView();
  const FeatureSet f = handSet({{0, 1}, {1, 0}});
  FeatureSet empty;
  FeatureSet empty_binary;
  empty_binary.descriptors = cv::Mat(0, 32, CV_8U);
  for (const char* matcher : {"bf", "flann"}) {
    MatchOptions o;
    o.matcher = matcher;
    EXPECT_TRUE(matchFeatures(v, empty, v, f, o).matches.empty());
    EXPECT_TRUE(matchFeatures(v, f, v, empty_binary, o).matches.empty());
    EXPECT_TRUE(matchFeatures(v, empty, v, empty, o).matches.empty());
  }
}

TEST(Matcher, SingleCurrentFeatureHasNoSecondDistance) {
  const View v = blankView();
  const FeatureSet home = handSet({{0, 1}, {1, 0}});
  const FeatureSet current = handSet({{0, 2}});
  for (const char* matcher : {"bf", "flann"}) {
    MatchOptions o;
    o.matcher = matcher;
    const MatchResult r = matchFeatures(v, home, v, current, o);
    ASSERT_EQ(r.matches.size(), 2u) << matcher;
    EXPECT_TRUE(std::isinf(r.matches[0].second_distance)) << matcher;
    EXPECT_EQ(r.matches[0].status, MatchStatus::Kept) << matcher;  // passes the ratio, mutual
    EXPECT_EQ(r.matches[1].status, MatchStatus::NotMutual) << matcher;
    EXPECT_EQ(r.geometric, EpipolarOutcome::TooFewCandidates) << matcher;
  }
}

// ---------------------------------------------------------------- correspondences

TEST(Correspondences, ObserveFillsThePointOnlyWhereDepthExists) {
  View v = testing::simView("lab", simPanoramaSpec(), kHome);  // a copy we may edit
  ASSERT_FALSE(v.depth.empty());
  v.depth(cv::Rect(0, 0, 100, v.depth.rows)).setTo(0.0f);  // no reading in the first 100 columns
  const cv::Point2d without(50.0, 70.0), with(400.0, 70.0);
  const FeatureObservation a = observe(v, without, 3.0);
  EXPECT_FALSE(a.point.has_value());
  ASSERT_TRUE(a.bearing.has_value());
  EXPECT_DOUBLE_EQ(*a.bearing, *v.spec.bearing(without));
  ASSERT_TRUE(a.elevation.has_value());
  EXPECT_DOUBLE_EQ(*a.elevation, *v.spec.elevation(without));
  EXPECT_EQ(a.scale, std::optional<double>(3.0));
  EXPECT_EQ(a.pixel, without);

  const FeatureObservation b = observe(v, with);
  ASSERT_TRUE(b.point.has_value());
  EXPECT_TRUE(b.point->isApprox(*v.point(with)));
  EXPECT_FALSE(b.scale.has_value());
  // The point lies along the pixel's ray from the camera centre.
  const Eigen::Vector3d along = (*b.point - v.spec.mount.position).normalized();
  EXPECT_GT(along.dot(*v.spec.ray(with)), std::cos(1e-6));

  // No depth image at all; a panorama without elevation model has a bearing but no elevation.
  View flat = v;
  flat.depth = cv::Mat();
  flat.spec.panorama.elevation = ElevationModel{};
  const FeatureObservation c = observe(flat, with);
  EXPECT_FALSE(c.point.has_value());
  EXPECT_TRUE(c.bearing.has_value());
  EXPECT_FALSE(c.elevation.has_value());
  // Outside the image: nothing but the pixel.
  const FeatureObservation d = observe(v, cv::Point2d(-10.0, 5.0));
  EXPECT_FALSE(d.bearing.has_value() || d.elevation.has_value() || d.point.has_value());
}

TEST(Correspondences, OnePerKeptMatchInMatchOrder) {
  const Pair& p = stripPair();
  const MatchResult r = match(p, MatchOptions{});
  const std::vector<Correspondence> cs = toCorrespondences(*p.home_view, p.home, *p.current_view, p.current, r);
  ASSERT_EQ(static_cast<int>(cs.size()), r.kept());
  int previous = -1;
  int with_points = 0;
  for (const Correspondence& c : cs) {
    ASSERT_GT(c.index, previous);
    previous = c.index;
    const Match& m = r.matches[static_cast<std::size_t>(c.index)];
    ASSERT_TRUE(m.kept());
    const cv::KeyPoint& hk = p.home.keypoints[static_cast<std::size_t>(m.home)];
    const cv::KeyPoint& ck = p.current.keypoints[static_cast<std::size_t>(m.current)];
    EXPECT_EQ(c.home.pixel, cv::Point2d(hk.pt));
    EXPECT_EQ(c.current.pixel, cv::Point2d(ck.pt));
    EXPECT_EQ(c.home.scale, std::optional<double>(static_cast<double>(hk.size)));
    EXPECT_EQ(c.current.scale, std::optional<double>(static_cast<double>(ck.size)));
    EXPECT_EQ(c.home.point.has_value(), m.home_depth);
    EXPECT_EQ(c.current.point.has_value(), m.current_depth);
    EXPECT_TRUE(c.home.bearing.has_value() && c.current.bearing.has_value());
    with_points += m.hasDepth();
  }
  EXPECT_GT(with_points, 0);

  MatchResult broken = r;
  broken.matches.push_back(Match{.home = 0, .current = static_cast<int>(p.current.size())});
  EXPECT_THROW(toCorrespondences(*p.home_view, p.home, *p.current_view, p.current, broken), std::invalid_argument);
}

}  // namespace
}  // namespace hl
