// The exact brute-force kernel (features/nearest_whole.h): its neighbours and distances are
// cv::BFMatcher's bit for bit, on both code paths, and the matcher gives the same result
// through it as through OpenCV.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include "features/matcher.h"
#include "features/nearest_whole.h"
#include "match_fixtures.h"

namespace hl {
namespace {

using detail::WholeKernel;

cv::Mat wholeRows(int rows, int cols, int max_value, std::mt19937& rng) {
  std::uniform_int_distribution<int> v(0, max_value);
  cv::Mat m(rows, cols, CV_32F);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m.at<float>(r, c) = static_cast<float>(v(rng));
  return m;
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(WholeNearest, EqualsBruteForceBitForBitOnBothKernels) {
  std::mt19937 rng(5);
  int compared = 0;
  for (const int cols : {128, 61, 258})
    for (const int max_value : {2, 255})  // 2: many equal distances, so ties are exercised
      for (const int home_rows : {1, 2, 3, 5, 37})
        for (const int current_rows : {1, 4, 7, 130}) {
          const cv::Mat h = wholeRows(home_rows, cols, max_value, rng),
                        c = wholeRows(current_rows, cols, max_value, rng);
          std::vector<std::vector<cv::DMatch>> forward, backward;
          cv::BFMatcher(cv::NORM_L2).knnMatch(h, c, forward, 2);
          cv::BFMatcher(cv::NORM_L2).knnMatch(c, h, backward, 1);
          const auto ph = detail::packWhole(h), pc = detail::packWhole(c);
          ASSERT_TRUE(ph && pc);
          for (const WholeKernel k : {WholeKernel::Best, WholeKernel::Portable}) {
            SCOPED_TRACE(::testing::Message() << cols << " cols, values <= " << max_value << ", " << home_rows << " x "
                                            << current_rows << (k == WholeKernel::Best ? " best" : " portable"));
            const detail::BothWays w = detail::nearestBothWays(*ph, *pc, k);
            ASSERT_EQ(w.forward.size(), static_cast<size_t>(home_rows));
            ASSERT_EQ(w.backward.size(), static_cast<size_t>(current_rows));
            for (int i = 0; i < home_rows; ++i) {
              const detail::Nearest2& n = w.forward[static_cast<size_t>(i)];
              const auto& f = forward[static_cast<size_t>(i)];
              ASSERT_EQ(n.first, f[0].trainIdx) << "home row " << i;
              ASSERT_TRUE(sameBits(n.first_distance, f[0].distance)) << "home row " << i;
              if (f.size() > 1) {
                ASSERT_EQ(n.second, f[1].trainIdx) << "home row " << i;
                ASSERT_TRUE(sameBits(n.second_distance, f[1].distance)) << "home row " << i;
              } else {
                ASSERT_EQ(n.second, -1);
              }
              ++compared;
            }
            for (int j = 0; j < current_rows; ++j)
              ASSERT_EQ(w.backward[static_cast<size_t>(j)], backward[static_cast<size_t>(j)][0].trainIdx)
                  << "current row " << j;
          }
        }
  EXPECT_GT(compared, 1000);
  std::cout << "kernel on this CPU: " << detail::bestWholeKernel() << "\n";
}

TEST(WholeNearest, PacksOnlyWholeNumbersWhoseSumsFloatHoldsExactly) {
  const auto with = [](float v, int cols = 128) {
    cv::Mat m(3, cols, CV_32F, cv::Scalar(7));
    m.at<float>(1, 5) = v;
    return detail::packWhole(m).has_value();
  };
  EXPECT_TRUE(with(0.0f));
  EXPECT_TRUE(with(255.0f));
  EXPECT_TRUE(with(7.0f, 258));
  EXPECT_FALSE(with(7.0f, 259));  // 259 * 255^2 > 2^24: BFMatcher's float sums could round
  EXPECT_FALSE(with(0.5f));
  EXPECT_FALSE(with(-1.0f));
  EXPECT_FALSE(with(256.0f));
  EXPECT_FALSE(with(std::numeric_limits<float>::quiet_NaN()));
  EXPECT_FALSE(detail::packWhole(cv::Mat(3, 32, CV_8U, cv::Scalar(1))).has_value());
  const auto packed = detail::packWhole(cv::Mat(5, 20, CV_32F, cv::Scalar(3)));
  ASSERT_TRUE(packed);
  EXPECT_EQ(packed->stride, 32);
  EXPECT_EQ(packed->norms[4], 20 * 9);
}

// The lab pair's SIFT features through the kernel, and the same features widened by zero
// columns (same distances, but too wide for the kernel) through cv::BFMatcher.
TEST(Matcher, TheExactKernelAndOpenCvsMatcherGiveTheSameResult) {
  const test::Pair& p = test::stripPair();
  MatchOptions o;
  o.mutual = true;
  ASSERT_TRUE(packForMatching(p.home, o).has_value());
  test::Pair wide = p;
  for (FeatureSet* f : {&wide.home, &wide.current})
    cv::hconcat(f->descriptors, cv::Mat::zeros(f->descriptors.rows, 131, CV_32F), f->descriptors);
  ASSERT_FALSE(packForMatching(wide.home, o).has_value());
  const MatchResult a = test::match(p, o), b = test::match(wide, o);
  ASSERT_EQ(a.matches.size(), b.matches.size());
  ASSERT_GT(a.kept(), 50);
  EXPECT_GT(a.count(MatchStatus::NotMutual), 0);
  EXPECT_GT(a.count(MatchStatus::RatioTest), 0);
  for (size_t i = 0; i < a.matches.size(); ++i) {
    const Match &x = a.matches[i], &y = b.matches[i];
    ASSERT_EQ(std::tie(x.home, x.current, x.status), std::tie(y.home, y.current, y.status)) << "match " << i;
    ASSERT_TRUE(sameBits(x.distance, y.distance) && sameBits(x.second_distance, y.second_distance)) << "match " << i;
  }
}

TEST(Matcher, RefusesPackedDescriptorsOfAnotherSet) {
  const test::Pair& p = test::stripPair();
  const MatchOptions o;
  const PackedDescriptors other = detail::packWhole(p.current.descriptors.rowRange(0, 10));
  EXPECT_THROW(matchFeatures(*p.home_view, p.home, &other, *p.current_view, p.current, nullptr, o),
               std::invalid_argument);
}

}  // namespace
}  // namespace hl
