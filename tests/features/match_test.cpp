// Matching: the stages and their statuses, epipolar verification, determinism, errors and
// the conversion to correspondences. Correctness is judged from the rendered worlds'
// ground truth (depth and poses), never from numbers copied from a run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "features/correspondences.h"
#include "features/epipolar_ransac.h"
#include "features/extractor.h"
#include "features/matcher.h"
#include "geometry/pose.h"
#include "sim/views.h"
#include "sim_views.h"

namespace hl {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Home and current poses 0.5 m apart with a 14 degree heading change.
const Pose kHome{.x = 0.2, .y = -0.1, .heading = 0.1};
const Pose kCurrent{.x = 0.5, .y = 0.3, .heading = 0.35};

struct Pair {
  const View* home_view = nullptr;
  const View* current_view = nullptr;
  FeatureSet home, current;
};

Pair labPair(const ViewSpec& spec, const std::string& extractor = "sift-upright", bool colour = false) {
  Pair p;
  p.home_view = &testing::simView("lab", spec, kHome);
  p.current_view = &testing::simView("lab", spec, kCurrent);
  ExtractorOptions e;
  e.name = extractor;
  e.max_features = 1000;
  e.colour = colour;
  p.home = extractFeatures(*p.home_view, e);
  p.current = extractFeatures(*p.current_view, e);
  return p;
}

const Pair& stripPair() {
  static const Pair p = labPair(simStripSpec(160, 120));
  return p;
}

const Pair& panoramaPair() {
  static const Pair p = labPair(simPanoramaSpec());
  return p;
}

MatchResult match(const Pair& p, const MatchOptions& o) {
  return matchFeatures(*p.home_view, p.home, *p.current_view, p.current, o);
}

// Ground truth: the home feature's 3D point carried into the current robot frame, seen
// from the current camera centre, against the matched current feature's ray (rad).
std::optional<double> matchError(const Pair& p, const Match& m) {
  const auto point = p.home_view->point(p.home.keypoints[static_cast<std::size_t>(m.home)].pt);
  const auto ray = p.current_view->spec.ray(p.current.keypoints[static_cast<std::size_t>(m.current)].pt);
  if (!point || !ray) return std::nullopt;
  const Eigen::Vector3d world = kHome.robotToWorld(*point);
  const Eigen::Vector3d seen = kCurrent.worldToRobot(world) - p.current_view->spec.mount.position;
  return std::acos(std::clamp(seen.normalized().dot(ray->normalized()), -1.0, 1.0));
}

struct Grade {
  int correct = 0, wrong = 0;
  double share() const { return correct + wrong > 0 ? static_cast<double>(correct) / (correct + wrong) : 0.0; }
};

Grade grade(const Pair& p, const MatchResult& r, MatchStatus which = MatchStatus::Kept) {
  Grade g;
  for (const Match& m : r.matches) {
    if (m.status != which) continue;
    if (const auto e = matchError(p, m)) (*e <= 1.0 * kDeg ? g.correct : g.wrong)++;
  }
  return g;
}

bool sameMatches(const MatchResult& a, const MatchResult& b) {
  if (a.matches.size() != b.matches.size() || a.geometric != b.geometric || a.colour_checked != b.colour_checked)
    return false;
  for (std::size_t i = 0; i < a.matches.size(); ++i) {
    const Match &x = a.matches[i], &y = b.matches[i];
    if (x.home != y.home || x.current != y.current || x.distance != y.distance ||
        x.second_distance != y.second_distance || x.status != y.status || x.home_depth != y.home_depth ||
        x.current_depth != y.current_depth)
      return false;
  }
  return true;
}

std::set<std::pair<int, int>> keptPairs(const MatchResult& r) {
  std::set<std::pair<int, int>> s;
  for (const Match& m : r.matches)
    if (m.kept()) s.insert({m.home, m.current});
  return s;
}

// A hand-made set: float descriptors given row by row, keypoints on a line.
FeatureSet handSet(const std::vector<std::vector<float>>& rows) {
  FeatureSet f;
  f.descriptors = cv::Mat(static_cast<int>(rows.size()), static_cast<int>(rows.at(0).size()), CV_32F);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < rows[i].size(); ++j)
      f.descriptors.at<float>(static_cast<int>(i), static_cast<int>(j)) = rows[i][j];
    f.keypoints.emplace_back(cv::Point2f(10.0f + 10.0f * static_cast<float>(i), 20.0f), 4.0f);
    f.sub_image.push_back(0);
  }
  return f;
}

View blankView() {
  View v;
  v.spec = simRgbdSpec(64, 48);
  v.image = cv::Mat(48, 64, CV_8UC3, cv::Scalar(0, 0, 0));
  return v;
}

MatchOptions plain() {
  MatchOptions o;
  o.ratio = 1.0;
  o.mutual = false;
  o.geometric = "none";
  return o;
}

// ---------------------------------------------------------------- options

TEST(MatchOptions, CheckNamesTheField) {
  EXPECT_EQ(MatchOptions{}.check(), "");
  auto bad = [](auto edit) {
    MatchOptions o;
    edit(o);
    return o.check();
  };
  EXPECT_NE(bad([](MatchOptions& o) { o.matcher = "kd"; }).find("matcher"), std::string::npos);
  EXPECT_NE(bad([](MatchOptions& o) { o.ratio = 0.0; }).find("ratio"), std::string::npos);
  EXPECT_NE(bad([](MatchOptions& o) { o.ratio = 1.5; }).find("ratio"), std::string::npos);
  EXPECT_NE(bad([](MatchOptions& o) { o.ratio = std::nan(""); }).find("ratio"), std::string::npos);
  EXPECT_NE(bad([](MatchOptions& o) { o.max_colour_distance = -1; }).find("max_colour_distance"), std::string::npos);
  EXPECT_NE(bad([](MatchOptions& o) { o.geometric = "homography"; }).find("geometric"), std::string::npos);
  EXPECT_NE(bad([](MatchOptions& o) { o.epipolar_threshold_deg = 0; }).find("epipolar_threshold_deg"),
            std::string::npos);
  EXPECT_NE(bad([](MatchOptions& o) { o.ransac_iterations = 0; }).find("ransac_iterations"), std::string::npos);

  const View v = blankView();
  const FeatureSet f = handSet({{0, 1}, {1, 0}});
  MatchOptions o;
  o.matcher = "brute";
  EXPECT_THROW(matchFeatures(v, f, v, f, o), std::invalid_argument);
}

TEST(MatchOptions, KeyChangesWithEveryField) {
  const std::string base = MatchOptions{}.key();
  std::vector<MatchOptions> variants(8);
  variants[0].matcher = "flann";
  variants[1].ratio = 0.8;
  variants[2].mutual = false;
  variants[3].max_colour_distance = 0.2;
  variants[4].geometric = "none";
  variants[5].epipolar_threshold_deg = 2.0;
  variants[6].ransac_iterations = 100;
  variants[7].seed = 7;
  std::set<std::string> keys{base};
  for (const MatchOptions& o : variants) keys.insert(o.key());
  EXPECT_EQ(keys.size(), variants.size() + 1);
}

// ---------------------------------------------------------------- rendered lab pairs

TEST(Matcher, StripPairKeptMatchesAreCorrect) {
  const Pair& p = stripPair();
  ASSERT_GT(p.home.size(), 200u);
  const MatchResult r = match(p, MatchOptions{});
  EXPECT_EQ(r.geometric, EpipolarOutcome::Verified);
  const Grade g = grade(p, r);
  EXPECT_GE(g.correct + g.wrong, 40) << "too few graded kept matches";
  EXPECT_GE(g.share(), 0.9) << g.correct << " correct, " << g.wrong << " wrong";
}

TEST(Matcher, PanoramaPairKeptMatchesAreCorrect) {
  const Pair& p = panoramaPair();
  ASSERT_GT(p.home.size(), 200u);
  const MatchResult r = match(p, MatchOptions{});
  EXPECT_EQ(r.geometric, EpipolarOutcome::Verified);
  const Grade g = grade(p, r);
  EXPECT_GE(g.correct + g.wrong, 40) << "too few graded kept matches";
  EXPECT_GE(g.share(), 0.9) << g.correct << " correct, " << g.wrong << " wrong";
}

TEST(Matcher, GeometricOutliersAreMostlyWrong) {
  // What verification drops should be worse than what it keeps (judged on ground truth).
  const Pair& p = stripPair();
  MatchOptions loose;
  loose.ratio = 0.9;  // let wrong matches through to the geometric stage
  const MatchResult r = match(p, loose);
  ASSERT_EQ(r.geometric, EpipolarOutcome::Verified);
  const Grade kept = grade(p, r), dropped = grade(p, r, MatchStatus::GeometricOutlier);
  ASSERT_GT(dropped.correct + dropped.wrong, 5);
  EXPECT_LT(dropped.share(), 0.5) << dropped.correct << " correct among the geometric outliers";
  EXPECT_GT(kept.share(), dropped.share());
}

TEST(Matcher, StatusesAndCountsAreConsistent) {
  const Pair& p = stripPair();
  const MatchResult r = match(p, MatchOptions{});
  // One candidate per home feature (every one has a nearest current feature), in home order.
  ASSERT_EQ(r.matches.size(), p.home.size());
  int sum = 0;
  for (MatchStatus s : {MatchStatus::Kept, MatchStatus::RatioTest, MatchStatus::NotMutual, MatchStatus::ColourMismatch,
                        MatchStatus::GeometricOutlier})
    sum += r.count(s);
  EXPECT_EQ(sum, static_cast<int>(r.matches.size()));
  EXPECT_EQ(r.kept(), r.count(MatchStatus::Kept));
  EXPECT_EQ(r.count(MatchStatus::ColourMismatch), 0);  // no colour rows, no colour check
  EXPECT_FALSE(r.colour_checked);
  EXPECT_GT(r.count(MatchStatus::RatioTest), 0);
  EXPECT_GT(r.count(MatchStatus::NotMutual), 0);
  EXPECT_GT(r.kept(), 0);
  for (std::size_t i = 0; i < r.matches.size(); ++i) {
    const Match& m = r.matches[i];
    EXPECT_EQ(m.home, static_cast<int>(i));
    ASSERT_GE(m.current, 0);
    ASSERT_LT(m.current, static_cast<int>(p.current.size()));
    EXPECT_LE(m.distance, m.second_distance);
    EXPECT_TRUE(std::isfinite(m.distance));
    // Descriptor distance as stated.
    const double d = cv::norm(p.home.descriptors.row(m.home), p.current.descriptors.row(m.current), cv::NORM_L2);
    EXPECT_NEAR(m.distance, d, 1e-3 * (1.0 + d));
    EXPECT_EQ(m.home_depth, p.home_view->depthAt(p.home.keypoints[i].pt).has_value());
    EXPECT_EQ(m.current_depth,
              p.current_view->depthAt(p.current.keypoints[static_cast<std::size_t>(m.current)].pt).has_value());
  }

  // First failing stage wins: without verification, its outliers are kept and nothing else changes.
  MatchOptions none;
  none.geometric = "none";
  const MatchResult n = match(p, none);
  ASSERT_EQ(n.matches.size(), r.matches.size());
  EXPECT_EQ(n.geometric, EpipolarOutcome::NotRun);
  EXPECT_EQ(n.count(MatchStatus::GeometricOutlier), 0);
  for (std::size_t i = 0; i < r.matches.size(); ++i) {
    const MatchStatus expected =
        r.matches[i].status == MatchStatus::GeometricOutlier ? MatchStatus::Kept : r.matches[i].status;
    EXPECT_EQ(n.matches[i].status, expected) << "home " << i;
  }
}

TEST(Matcher, LowerRatioDropsMore) {
  const Pair& p = stripPair();
  int previous_dropped = -1, previous_kept = std::numeric_limits<int>::max();
  for (double ratio : {0.9, 0.75, 0.6, 0.45}) {
    MatchOptions o;
    o.ratio = ratio;
    o.mutual = false;
    o.geometric = "none";
    const MatchResult r = match(p, o);
    const int dropped = r.count(MatchStatus::RatioTest);
    EXPECT_GT(dropped, previous_dropped) << "ratio " << ratio;
    EXPECT_LT(r.kept(), previous_kept) << "ratio " << ratio;
    previous_dropped = dropped;
    previous_kept = r.kept();
    for (const Match& m : r.matches) {
      const bool passes = static_cast<double>(m.distance) < ratio * static_cast<double>(m.second_distance);
      EXPECT_EQ(m.status == MatchStatus::RatioTest, !passes);
    }
  }
  // Ratio 1 disables the test.
  MatchOptions off = plain();
  EXPECT_EQ(match(p, off).count(MatchStatus::RatioTest), 0);
}

TEST(Matcher, MutualCheckAgainstBruteForce) {
  const Pair& p = stripPair();
  MatchOptions o;
  o.geometric = "none";
  const MatchResult r = match(p, o);
  auto nearestHome = [&](int c) {
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (int h = 0; h < p.home.descriptors.rows; ++h) {
      const double d = cv::norm(p.home.descriptors.row(h), p.current.descriptors.row(c), cv::NORM_L2);
      if (d < best_d) best_d = d, best = h;
    }
    return best;
  };
  int mutual = 0, not_mutual = 0;
  for (const Match& m : r.matches) {
    if (m.status == MatchStatus::RatioTest) continue;
    const bool is_mutual = nearestHome(m.current) == m.home;
    EXPECT_EQ(m.status == MatchStatus::NotMutual, !is_mutual) << "home " << m.home;
    (is_mutual ? mutual : not_mutual)++;
  }
  EXPECT_GT(mutual, 0);
  EXPECT_GT(not_mutual, 0);

  MatchOptions off = o;
  off.mutual = false;
  const MatchResult without = match(p, off);
  EXPECT_EQ(without.count(MatchStatus::NotMutual), 0);
  EXPECT_EQ(without.kept(), r.kept() + r.count(MatchStatus::NotMutual));
}

TEST(Matcher, MutualCheckOnHandMadeSets) {
  // Home 0 and 1 both have current 0 nearest; current 0's nearest is home 1.
  const View v = blankView();
  const FeatureSet home = handSet({{0.0f, 0.0f}, {1.0f, 0.1f}, {5.0f, 5.0f}});
  const FeatureSet current = handSet({{1.0f, 0.0f}, {5.0f, 5.2f}, {-9.0f, 9.0f}});
  MatchOptions o = plain();
  o.mutual = true;
  const MatchResult r = matchFeatures(v, home, v, current, o);
  ASSERT_EQ(r.matches.size(), 3u);
  EXPECT_EQ(r.matches[0].current, 0);
  EXPECT_EQ(r.matches[0].status, MatchStatus::NotMutual);
  EXPECT_EQ(r.matches[1].current, 0);
  EXPECT_EQ(r.matches[1].status, MatchStatus::Kept);
  EXPECT_EQ(r.matches[2].current, 1);
  EXPECT_EQ(r.matches[2].status, MatchStatus::Kept);
  EXPECT_FALSE(r.matches[0].home_depth);  // the view has no depth
}

TEST(Matcher, EqualDistancesGoToTheLowerIndex) {
  const View v = blankView();
  const FeatureSet home = handSet({{0.0f, 0.0f}, {0.0f, 0.0f}});
  const FeatureSet current = handSet({{3.0f, 4.0f}, {9.0f, 9.0f}, {4.0f, 3.0f}, {-4.0f, 3.0f}});
  // Brute force only: FLANN can break ties only among the neighbours its search returns.
  MatchOptions o = plain();
  o.mutual = true;
  const MatchResult r = matchFeatures(v, home, v, current, o);
  ASSERT_EQ(r.matches.size(), 2u);
  EXPECT_EQ(r.matches[0].current, 0);  // three at distance 5: the lowest index
  EXPECT_FLOAT_EQ(r.matches[0].distance, 5.0f);
  EXPECT_FLOAT_EQ(r.matches[0].second_distance, 5.0f);
  // Both home features are identical: current 0's nearest is home 0, so home 1 is not mutual.
  EXPECT_EQ(r.matches[0].status, MatchStatus::Kept);
  EXPECT_EQ(r.matches[1].status, MatchStatus::NotMutual);
}

TEST(Matcher, ColourCheck) {
  const View v = blankView();
  FeatureSet home = handSet({{0.0f, 0.0f}, {10.0f, 0.0f}, {0.0f, 10.0f}});
  FeatureSet current = handSet({{0.1f, 0.0f}, {10.0f, 0.1f}, {0.0f, 10.1f}});
  home.colour = (cv::Mat_<float>(3, 3) << 0.1f, 0.2f, 0.3f, 0.5f, 0.5f, 0.5f, -0.2f, 0.0f, 0.4f);
  current.colour = (cv::Mat_<float>(3, 3) << 0.1f, 0.25f, 0.3f, -0.5f, 0.5f, 0.5f, -0.2f, 0.1f, 0.4f);
  MatchOptions o = plain();
  o.max_colour_distance = 0.2;
  const MatchResult r = matchFeatures(v, home, v, current, o);
  EXPECT_TRUE(r.colour_checked);
  ASSERT_EQ(r.matches.size(), 3u);
  EXPECT_EQ(r.matches[0].status, MatchStatus::Kept);            // colour distance 0.05
  EXPECT_EQ(r.matches[1].status, MatchStatus::ColourMismatch);  // 1.0
  EXPECT_EQ(r.matches[2].status, MatchStatus::Kept);            // 0.1

  // An earlier stage wins: the ratio test drops home 1 before colour is looked at.
  FeatureSet crowded = current;
  crowded.descriptors.push_back(cv::Mat((cv::Mat_<float>(1, 2) << 10.0f, -0.1f)));
  crowded.keypoints.emplace_back(cv::Point2f(50, 20), 4.0f);
  crowded.sub_image.push_back(0);
  crowded.colour.push_back(cv::Mat((cv::Mat_<float>(1, 3) << 0.5f, 0.5f, 0.5f)));
  MatchOptions ratio = o;
  ratio.ratio = 0.6;
  EXPECT_EQ(matchFeatures(v, home, v, crowded, ratio).matches[1].status, MatchStatus::RatioTest);

  // Off without a threshold or without colour on both sides.
  MatchOptions off = o;
  off.max_colour_distance = 0.0;
  EXPECT_FALSE(matchFeatures(v, home, v, current, off).colour_checked);
  FeatureSet grey = current;
  grey.colour = cv::Mat();
  const MatchResult g = matchFeatures(v, home, v, grey, o);
  EXPECT_FALSE(g.colour_checked);
  EXPECT_EQ(g.count(MatchStatus::ColourMismatch), 0);
}

TEST(Matcher, ColourCheckOnRenderedPair) {
  // Real colour moments: the check removes some candidates, and what it removes is not
  // better than what it keeps.
  const Pair p = labPair(simStripSpec(160, 120), "sift-upright", true);
  ASSERT_EQ(p.home.colour.rows, static_cast<int>(p.home.size()));
  MatchOptions o;
  o.max_colour_distance = 0.3;
  const MatchResult r = match(p, o);
  EXPECT_TRUE(r.colour_checked);
  EXPECT_GT(r.count(MatchStatus::ColourMismatch), 0);
  for (const Match& m : r.matches) {
    if (m.status == MatchStatus::RatioTest || m.status == MatchStatus::NotMutual) continue;
    const double d = cv::norm(p.home.colour.row(m.home), p.current.colour.row(m.current), cv::NORM_L2);
    EXPECT_EQ(m.status == MatchStatus::ColourMismatch, d > 0.3);
  }
  EXPECT_GE(grade(p, r).share(), 0.9);
}

TEST(Matcher, DeterministicAtAnyThreadCount) {
  const Pair& p = panoramaPair();
  const int threads = cv::getNumThreads();
  for (const char* matcher : {"bf", "flann"}) {
    MatchOptions o;
    o.matcher = matcher;
    cv::setNumThreads(1);
    const MatchResult one = match(p, o);
    cv::setNumThreads(2);
    const MatchResult two = match(p, o);
    EXPECT_TRUE(sameMatches(one, two)) << matcher;
    EXPECT_GT(one.kept(), 0) << matcher;
  }
  cv::setNumThreads(threads);
}

TEST(Matcher, FlannIsRepeatableAndLeavesTheCallersRng) {
  const Pair& p = stripPair();
  MatchOptions o;
  o.matcher = "flann";
  cv::theRNG() = cv::RNG(12345);
  const MatchResult a = match(p, o);
  EXPECT_EQ(cv::theRNG().state, cv::RNG(12345).state);  // restored after seeding the index
  cv::Mat noise(10, 10, CV_32F);
  cv::randu(noise, 0.0, 1.0);  // a different global RNG state must not matter
  const MatchResult b = match(p, o);
  EXPECT_TRUE(sameMatches(a, b));
}

TEST(Matcher, FlannAgreesWithBruteForce) {
  for (const Pair* p : {&stripPair(), &panoramaPair()}) {
    MatchOptions bf, flann;
    flann.matcher = "flann";
    const auto exact = keptPairs(match(*p, bf));
    const auto approx = keptPairs(match(*p, flann));
    std::vector<std::pair<int, int>> common;
    std::set_intersection(exact.begin(), exact.end(), approx.begin(), approx.end(), std::back_inserter(common));
    ASSERT_GT(exact.size(), 20u);
    EXPECT_GE(static_cast<double>(common.size()), 0.9 * static_cast<double>(exact.size()));
    EXPECT_GE(static_cast<double>(common.size()), 0.9 * static_cast<double>(approx.size()));
  }
}

TEST(Matcher, BinaryDescriptorsWithBothMatchers) {
  const Pair p = labPair(simPanoramaSpec(), "orb");
  ASSERT_TRUE(p.home.binary());
  ASSERT_GT(p.home.size(), 100u);
  MatchOptions bf, flann;
  flann.matcher = "flann";
  const MatchResult exact = match(p, bf), approx = match(p, flann);
  for (const Match& m : exact.matches) {
    const double d = cv::norm(p.home.descriptors.row(m.home), p.current.descriptors.row(m.current), cv::NORM_HAMMING);
    EXPECT_EQ(static_cast<double>(m.distance), d);
  }
  EXPECT_GT(exact.kept(), 20);
  EXPECT_GE(grade(p, exact).share(), 0.8);
  // LSH is coarse: it may miss candidates, but what it keeps is mostly what brute force keeps.
  const auto e = keptPairs(exact), a = keptPairs(approx);
  std::vector<std::pair<int, int>> common;
  std::set_intersection(e.begin(), e.end(), a.begin(), a.end(), std::back_inserter(common));
  EXPECT_GT(a.size(), 10u);
  EXPECT_GE(static_cast<double>(common.size()), 0.7 * static_cast<double>(a.size()));
}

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

// ---------------------------------------------------------------- epipolar RANSAC on synthetic rays

struct RayPairs {
  std::vector<Eigen::Vector3d> home, current;
  Eigen::Matrix3d essential;  // truth, unit norm
};

// Points in the lab-sized room seen from two robot poses (cameras 0.4 m up); `height` picks
// the points' z range. Rays optionally perturbed by `noise_deg` (Gaussian per axis).
RayPairs rayPairs(int n, double z_lo, double z_hi, double noise_deg, unsigned seed) {
  std::mt19937 gen(seed);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(gen()) / 4294967296.0; };
  const Eigen::Vector3d cam(0, 0, kSimCameraHeight);
  std::normal_distribution<double> noise(0.0, noise_deg * kDeg);
  auto perturb = [&](Eigen::Vector3d r) {
    if (noise_deg > 0) r += Eigen::Vector3d(noise(gen), noise(gen), noise(gen));
    return r.normalized();
  };
  RayPairs p;
  while (static_cast<int>(p.home.size()) < n) {
    const double a = uniform(-3.14159, 3.14159), d = uniform(2.0, 4.5);
    const Eigen::Vector3d world(d * std::cos(a), d * std::sin(a), uniform(z_lo, z_hi));
    const Eigen::Vector3d h = kHome.worldToRobot(world) - cam, c = kCurrent.worldToRobot(world) - cam;
    p.home.push_back(perturb(h));
    p.current.push_back(perturb(c));
  }
  // c = R h + t with R = Rc^T Rh, t = Rc^T (ch - cc) for camera centres ch, cc in the world.
  const Eigen::Matrix3d r = kCurrent.rotation().transpose() * kHome.rotation();
  const Eigen::Vector3d t = kCurrent.rotation().transpose() * (kHome.robotToWorld(cam) - kCurrent.robotToWorld(cam));
  Eigen::Matrix3d tx;
  tx << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  p.essential = (tx * r).normalized();
  return p;
}

TEST(Epipolar, ResidualIsTheAngleToTheEpipolarPlane) {
  const RayPairs p = rayPairs(20, 0.0, 2.5, 0.0, 3);
  for (std::size_t i = 0; i < p.home.size(); ++i) {
    EXPECT_LT(epipolarResidual(p.essential, p.home[i], p.current[i]), 1e-9);
    // Tilt the current ray out of its epipolar plane by a known angle.
    const Eigen::Vector3d normal = (p.essential * p.home[i]).normalized();
    const double delta = 2.0 * kDeg;
    const Eigen::Vector3d tilted = (std::cos(delta) * p.current[i] + std::sin(delta) * normal).normalized();
    const double r = epipolarResidual(p.essential, p.home[i], tilted);
    EXPECT_GE(r, delta - 1e-9);  // the current side is exactly delta, the home side may be larger
    EXPECT_LT(r, 90.0 * kDeg);
    // Symmetric: swapping the views (and transposing E) gives the same residual.
    EXPECT_NEAR(r, epipolarResidual(p.essential.transpose(), tilted, p.home[i]), 1e-12);
  }
}

TEST(Epipolar, EightPointRecoversTheEssentialMatrix) {
  const RayPairs p = rayPairs(8, 0.0, 2.5, 0.0, 5);
  std::vector<int> all(8);
  std::iota(all.begin(), all.end(), 0);
  Eigen::Matrix3d e;
  ASSERT_TRUE(essentialFromRays(p.home, p.current, all, &e));
  const double err = std::min((e - p.essential).norm(), (e + p.essential).norm());
  EXPECT_LT(err, 1e-6);
  std::vector<int> seven(all.begin(), all.end() - 1);
  EXPECT_FALSE(essentialFromRays(p.home, p.current, seven, &e));
}

TEST(Epipolar, FlagsShuffledMatches) {
  for (double noise : {0.0, 0.1}) {
    RayPairs p = rayPairs(200, 0.0, 2.5, noise, 11);
    // Corrupt 30 %: rotate the current rays of every third-ish match among themselves.
    std::vector<int> corrupted;
    for (int i = 0; i < 200; ++i)
      if (i % 10 < 3) corrupted.push_back(i);
    const std::vector<Eigen::Vector3d> original = p.current;
    for (std::size_t k = 0; k < corrupted.size(); ++k)
      p.current[static_cast<std::size_t>(corrupted[k])] =
          original[static_cast<std::size_t>(corrupted[(k + 1) % corrupted.size()])];
    const EpipolarFit fit = verifyEpipolar(p.home, p.current, EpipolarOptions{});
    ASSERT_EQ(fit.outcome, EpipolarOutcome::Verified) << "noise " << noise;
    ASSERT_EQ(fit.inlier.size(), 200u);
    EXPECT_EQ(fit.inliers, static_cast<int>(std::count(fit.inlier.begin(), fit.inlier.end(), true)));
    int true_kept = 0, flagged = 0, flaggable = 0;
    for (int i = 0; i < 200; ++i) {
      const auto u = static_cast<std::size_t>(i);
      const bool bad = i % 10 < 3;
      if (!bad) {
        true_kept += fit.inlier[u];
        continue;
      }
      // Only a wrong match that is far from its true epipolar plane can be seen as wrong.
      if (epipolarResidual(p.essential, p.home[u], p.current[u]) > 2.0 * kDeg) {
        ++flaggable;
        flagged += !fit.inlier[u];
      }
    }
    EXPECT_GE(flaggable, 50) << "noise " << noise;
    EXPECT_EQ(flagged, flaggable) << "noise " << noise;
    if (noise == 0.0)
      EXPECT_EQ(true_kept, 140);
    else
      EXPECT_GE(true_kept, 137) << "noise " << noise;  // 0.1 deg noise against a 1 deg threshold
    const double err = std::min((fit.essential - p.essential).norm(), (fit.essential + p.essential).norm());
    EXPECT_LT(err, noise == 0.0 ? 1e-6 : 0.05) << "noise " << noise;
  }
}

TEST(Epipolar, DeterministicForASeed) {
  RayPairs p = rayPairs(100, 0.0, 2.5, 0.2, 17);
  std::swap(p.current[0], p.current[50]);
  std::swap(p.current[1], p.current[60]);
  EpipolarOptions o;
  o.iterations = 50;
  const EpipolarFit a = verifyEpipolar(p.home, p.current, o), b = verifyEpipolar(p.home, p.current, o);
  EXPECT_EQ(a.inlier, b.inlier);
  EXPECT_EQ(a.essential, b.essential);
}

TEST(Epipolar, HorizontalRaysUnderPlanarMotionKeepEverything) {
  // Every point at camera height: all rays horizontal, the epipolar plane is the horizontal
  // plane for every match, and no sample has a unique solution.
  RayPairs p = rayPairs(60, kSimCameraHeight, kSimCameraHeight, 0.0, 23);
  std::swap(p.current[0], p.current[30]);
  const EpipolarFit fit = verifyEpipolar(p.home, p.current, EpipolarOptions{});
  EXPECT_EQ(fit.outcome, EpipolarOutcome::Degenerate);
  EXPECT_EQ(fit.inliers, 60);
  EXPECT_EQ(std::count(fit.inlier.begin(), fit.inlier.end(), false), 0);

  // Nearly horizontal (points within 5 cm of camera height): correct matches all survive.
  const RayPairs near = rayPairs(60, kSimCameraHeight - 0.05, kSimCameraHeight + 0.05, 0.05, 29);
  const EpipolarFit f2 = verifyEpipolar(near.home, near.current, EpipolarOptions{});
  EXPECT_EQ(std::count(f2.inlier.begin(), f2.inlier.end(), false), 0) << toString(f2.outcome);
}

TEST(Epipolar, TooFewCandidatesOrInliersKeepEverything) {
  const RayPairs p = rayPairs(7, 0.0, 2.5, 0.0, 31);
  const EpipolarFit few = verifyEpipolar(p.home, p.current, EpipolarOptions{});
  EXPECT_EQ(few.outcome, EpipolarOutcome::TooFewCandidates);
  EXPECT_EQ(few.inlier, std::vector<bool>(7, true));

  // Unrelated rays: no model explains 8 of them within a tiny threshold.
  std::mt19937 gen(37);
  std::normal_distribution<double> g;
  std::vector<Eigen::Vector3d> a, b;
  for (int i = 0; i < 12; ++i) {
    a.push_back(Eigen::Vector3d(g(gen), g(gen), g(gen)).normalized());
    b.push_back(Eigen::Vector3d(g(gen), g(gen), g(gen)).normalized());
  }
  EpipolarOptions tight;
  tight.threshold_deg = 0.01;
  const EpipolarFit none = verifyEpipolar(a, b, tight);
  EXPECT_EQ(none.outcome, EpipolarOutcome::TooFewInliers);
  EXPECT_EQ(none.inliers, 12);

  EXPECT_THROW(verifyEpipolar(a, std::vector<Eigen::Vector3d>(3), EpipolarOptions{}), std::invalid_argument);
  EpipolarOptions bad;
  bad.iterations = 0;
  EXPECT_NE(bad.check().find("iterations"), std::string::npos);
  EXPECT_THROW(verifyEpipolar(a, b, bad), std::invalid_argument);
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
