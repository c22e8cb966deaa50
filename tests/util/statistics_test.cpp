// Statistics against values known in closed form or published (Welch's example from
// Wikipedia, "Welch's t-test", example 1: t = -2.46, df = 25.0, p = 0.021; the digits below
// were cross-checked by integrating the t density numerically).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "geometry/angles.h"
#include "util/statistics.h"

namespace hl {
namespace {

double binomialTail(int n, int k, double x) {  // P(Bin(n, x) >= k)
  double s = 0;
  for (int j = k; j <= n; ++j)
    s += std::exp(std::lgamma(n + 1.0) - std::lgamma(j + 1.0) - std::lgamma(n - j + 1.0) + j * std::log(x) +
                  (n - j) * std::log1p(-x));
  return s;
}

TEST(Statistics, VarianceIsTheSampleVariance) {
  const std::vector<double> v = {2, 4, 4, 4, 5, 5, 7, 9};  // mean 5, squares sum to 32
  EXPECT_DOUBLE_EQ(mean(v), 5.0);
  EXPECT_DOUBLE_EQ(variance(v), 32.0 / 7.0);
  EXPECT_DOUBLE_EQ(standardDeviation(v), std::sqrt(32.0 / 7.0));
  EXPECT_EQ(variance({3.0}), 0.0);
  EXPECT_EQ(variance({}), 0.0);
}

TEST(Statistics, MedianAndPercentileInterpolateLinearly) {
  const std::vector<double> v = {4, 1, 3, 2};  // unsorted on purpose
  EXPECT_DOUBLE_EQ(median(v), 2.5);
  EXPECT_DOUBLE_EQ(median({5, 1, 3}), 3.0);
  EXPECT_DOUBLE_EQ(percentile(v, 0), 1.0);
  EXPECT_DOUBLE_EQ(percentile(v, 100), 4.0);
  EXPECT_DOUBLE_EQ(percentile(v, 50), 2.5);
  EXPECT_DOUBLE_EQ(percentile(v, 90), 3.7);  // h = 3 * 0.9 = 2.7: 3 + 0.7 * (4 - 3)
  EXPECT_DOUBLE_EQ(percentile(v, 25), 1.75);
  EXPECT_DOUBLE_EQ(percentile({7.0}, 90), 7.0);
  EXPECT_THROW(percentile({}, 50), std::invalid_argument);
  EXPECT_THROW(percentile(v, 101), std::invalid_argument);
  EXPECT_THROW(percentile({1.0, NAN}, 50), std::invalid_argument);
}

TEST(Statistics, SummaryCollectsTheMeasures) {
  EXPECT_FALSE(summarize({}).has_value());
  const auto s = summarize({1, 2, 3, 4, 10});
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->n, 5u);
  EXPECT_DOUBLE_EQ(s->mean, 4.0);
  EXPECT_DOUBLE_EQ(s->median, 3.0);
  EXPECT_DOUBLE_EQ(s->p90, 4 + 0.6 * 6);  // h = 3.6
  EXPECT_DOUBLE_EQ(s->min, 1.0);
  EXPECT_DOUBLE_EQ(s->max, 10.0);
  EXPECT_DOUBLE_EQ(s->sd, std::sqrt(50.0 / 4.0));
}

TEST(Statistics, IncompleteBetaMatchesClosedForms) {
  for (double x : {0.0, 0.01, 0.2, 0.5, 0.77, 0.999, 1.0}) {
    EXPECT_NEAR(regularizedIncompleteBeta(1, 1, x), x, 1e-13);
    EXPECT_NEAR(regularizedIncompleteBeta(3.5, 1, x), std::pow(x, 3.5), 1e-13);
    EXPECT_NEAR(regularizedIncompleteBeta(1, 2.5, x), 1 - std::pow(1 - x, 2.5), 1e-13);
  }
  for (double a : {0.5, 2.0, 7.3, 40.0}) EXPECT_NEAR(regularizedIncompleteBeta(a, a, 0.5), 0.5, 1e-12);
  // Integer a, b: I_x(a, b) = P(Bin(a + b - 1, x) >= a), on both sides of the switch point.
  for (auto [a, b] : {std::pair{2, 3}, {5, 5}, {1, 9}, {50, 70}, {200, 3}})
    for (double x : {0.05, 0.3, 0.45, 0.6, 0.9, 0.99})
      EXPECT_NEAR(regularizedIncompleteBeta(a, b, x), binomialTail(a + b - 1, a, x), 1e-11)
          << "a=" << a << " b=" << b << " x=" << x;
  EXPECT_THROW(regularizedIncompleteBeta(0, 1, 0.5), std::invalid_argument);
  EXPECT_THROW(regularizedIncompleteBeta(1, 1, 1.5), std::invalid_argument);
}

TEST(Statistics, StudentPValues) {
  EXPECT_NEAR(studentTwoSidedP(2.0, 10), 0.07339, 5e-6);
  EXPECT_NEAR(studentTwoSidedP(1.0, 1), 0.5, 1e-12);
  EXPECT_NEAR(studentTwoSidedP(2.228, 10), 0.05, 1e-4);  // the familiar table value
  EXPECT_DOUBLE_EQ(studentTwoSidedP(0.0, 7), 1.0);
  for (double t : {0.1, 0.7, 1.5, 3.0, 12.0}) {
    EXPECT_NEAR(studentTwoSidedP(t, 1), 1 - 2 / kPi * std::atan(t), 1e-12) << t;    // Cauchy
    EXPECT_NEAR(studentTwoSidedP(t, 2), 1 - t / std::sqrt(t * t + 2), 1e-12) << t;  // closed form for df = 2
    EXPECT_DOUBLE_EQ(studentTwoSidedP(-t, 5), studentTwoSidedP(t, 5));
  }
  EXPECT_NEAR(studentTwoSidedP(1.959964, 1e7), 0.05, 1e-5);  // the normal limit
  EXPECT_THROW(studentTwoSidedP(1, 0), std::invalid_argument);
}

TEST(Statistics, WelchTestOnThePublishedExample) {
  const std::vector<double> a = {27.5, 21.0, 19.0, 23.6, 17.0, 17.9, 16.9, 20.1,
                                 21.9, 22.6, 23.1, 19.6, 19.0, 21.7, 21.4};
  const std::vector<double> b = {27.1, 22.0, 20.8, 23.4, 23.4, 23.5, 25.8, 22.0,
                                 24.8, 20.2, 21.9, 22.1, 22.9, 20.5, 24.4};
  const auto w = welchTTest(a, b);
  ASSERT_TRUE(w.has_value());
  EXPECT_NEAR(w->t, -2.45536, 1e-4);
  EXPECT_NEAR(w->df, 24.9885, 1e-3);
  EXPECT_NEAR(w->p, 0.021378, 1e-5);
  const auto flipped = welchTTest(b, a);
  EXPECT_NEAR(flipped->t, -w->t, 1e-12);
  EXPECT_NEAR(flipped->p, w->p, 1e-12);
  EXPECT_FALSE(welchTTest({1.0}, b).has_value());
  EXPECT_FALSE(welchTTest({2, 2, 2}, {3, 3}).has_value());  // no variance: t undefined
  const auto one_sided_spread = welchTTest({1, 2, 3}, {5, 5, 5, 5});
  ASSERT_TRUE(one_sided_spread.has_value());
  EXPECT_NEAR(one_sided_spread->df, 2.0, 1e-12);  // all of the variance from a: n_a - 1
}

TEST(Statistics, AngularErrorWraps) {
  EXPECT_NEAR(angularError(deg2rad(170), deg2rad(-170)), deg2rad(20), 1e-12);
  EXPECT_NEAR(angularError(0.3, 0.1), 0.2, 1e-12);
  EXPECT_NEAR(angularError(kPi, -kPi), 0.0, 1e-12);
  EXPECT_NEAR(angularError(0, kPi), kPi, 1e-12);
}

}  // namespace
}  // namespace hl
