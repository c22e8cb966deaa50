// Matching: its options, and on rendered pairs the stages, statuses, both matchers and determinism.
// Correctness is judged from the rendered worlds' ground truth (depth and poses), never from
// numbers copied from a run.
#include <gtest/gtest.h>

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "features/matcher.h"
#include "match_fixtures.h"
#include "sim/views.h"

namespace hl {
namespace {

using test::blankView;
using test::Grade;
using test::grade;
using test::handSet;
using test::keptPairs;
using test::labPair;
using test::match;
using test::Pair;
using test::panoramaPair;
using test::plain;
using test::sameMatches;
using test::stripPair;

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
  std::printf("[ measured ] %d kept, %d correct, %d wrong\n", r.kept(), g.correct, g.wrong);
  // Measured (this test): 354 kept, 352 correct.
  EXPECT_GE(g.correct + g.wrong, 330) << "too few graded kept matches";
  EXPECT_GE(g.share(), 0.99) << g.correct << " correct, " << g.wrong << " wrong";
}

TEST(Matcher, PanoramaPairKeptMatchesAreCorrect) {
  const Pair& p = panoramaPair();
  ASSERT_GT(p.home.size(), 200u);
  const MatchResult r = match(p, MatchOptions{});
  EXPECT_EQ(r.geometric, EpipolarOutcome::Verified);
  const Grade g = grade(p, r);
  std::printf("[ measured ] %d kept, %d correct, %d wrong\n", r.kept(), g.correct, g.wrong);
  // Measured (this test): 488 kept, 486 correct.
  EXPECT_GE(g.correct + g.wrong, 460) << "too few graded kept matches";
  EXPECT_GE(g.share(), 0.99) << g.correct << " correct, " << g.wrong << " wrong";
}

TEST(Matcher, GeometricOutliersAreMostlyWrong) {
  // What verification drops should be worse than what it keeps (judged on ground truth).
  const Pair& p = stripPair();
  MatchOptions loose;
  loose.ratio = 0.9;  // let wrong matches through to the geometric stage
  const MatchResult r = match(p, loose);
  ASSERT_EQ(r.geometric, EpipolarOutcome::Verified);
  const Grade kept = grade(p, r), dropped = grade(p, r, MatchStatus::GeometricOutlier);
  std::printf("[ measured ] kept %d correct / %d wrong, geometric outliers %d correct / %d wrong\n", kept.correct,
              kept.wrong, dropped.correct, dropped.wrong);
  // Measured (this test): kept 448 correct and 8 wrong; the 34 outliers all wrong.
  ASSERT_GT(dropped.correct + dropped.wrong, 25);
  EXPECT_LE(dropped.share(), 0.1) << dropped.correct << " correct among the geometric outliers";
  EXPECT_GE(kept.share(), 0.975);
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
  const Grade g = grade(p, r);
  std::printf("[ measured ] colour check: %d dropped, kept %d correct / %d wrong\n",
              r.count(MatchStatus::ColourMismatch), g.correct, g.wrong);
  EXPECT_GE(r.count(MatchStatus::ColourMismatch), 5);  // measured (this test): 9
  EXPECT_GE(g.share(), 0.99);                          // measured (this test): 344 of 345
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
    std::printf("[ measured ] brute force %zu, flann %zu, common %zu\n", exact.size(), approx.size(), common.size());
    // Measured (this test): strip 354, 357 and 353 in common; panorama 488, 493 and 488.
    ASSERT_GT(exact.size(), 300u);
    EXPECT_GE(static_cast<double>(common.size()), 0.98 * static_cast<double>(exact.size()));
    EXPECT_GE(static_cast<double>(common.size()), 0.98 * static_cast<double>(approx.size()));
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
  const Grade g = grade(p, exact);
  std::printf("[ measured ] orb brute force: %d kept, %d correct, %d wrong\n", exact.kept(), g.correct, g.wrong);
  EXPECT_GT(exact.kept(), 150);  // measured (this test): 168, all correct
  EXPECT_GE(g.share(), 0.99);
  // LSH is coarse: it may miss candidates, but what it keeps is mostly what brute force keeps.
  const auto e = keptPairs(exact), a = keptPairs(approx);
  std::vector<std::pair<int, int>> common;
  std::set_intersection(e.begin(), e.end(), a.begin(), a.end(), std::back_inserter(common));
  std::printf("[ measured ] orb flann %zu kept, %zu of them also by brute force\n", a.size(), common.size());
  EXPECT_GT(a.size(), 160u);  // measured (this test): 181, 168 of them also by brute force (0.93)
  EXPECT_GE(static_cast<double>(common.size()), 0.9 * static_cast<double>(a.size()));
}

}  // namespace
}  // namespace hl
