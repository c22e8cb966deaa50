// The image-level functions of core/holistic: preparation, image differences, the RIDF,
// MinWarping and MFDID on panoramas rendered in the room world, whose answers are known.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "geometry/angles.h"
#include "holistic/image_difference.h"
#include "holistic/mfdid.h"
#include "holistic/min_warping.h"
#include "holistic/panorama.h"
#include "holistic/warping.h"
#include "sim/render.h"
#include "sim/views.h"
#include "sim/world.h"

namespace hl {
namespace {

const World& room() {
  static const World w = makeWorld("room-grid");
  return w;
}

View pano(const Pose& p, int width = 360, int height = 75) {
  return render(room(), simPanoramaSpec(width, height), p, {.supersample = 1, .threads = 2});
}

double angleError(double a, double b) { return std::abs(wrap(a - b)); }

// Home direction in the current robot frame, from the two poses.
double trueDirection(const Pose& home, const Pose& cur) {
  return wrap(std::atan2(home.y - cur.y, home.x - cur.x) - cur.heading);
}

TEST(Panorama, ColumnsRunCounterClockwiseFromBearing0) {
  const View v = pano({.x = 0.2, .y = 0.1, .heading = 0.4});
  const HolisticImage h = preparePanorama(v);
  ASSERT_EQ(h.columns(), 360);
  // The spec's clockwise column u is the prepared column w - 1 - u, at the same bearing.
  for (int u : {0, 17, 180, 359}) {
    const double b = *v.spec.bearing({double(u), 30.0});
    EXPECT_NEAR(angleError(h.bearing(359 - u), b), 0.0, 1e-9) << u;
  }
  // The elevation model puts the horizon in the middle of the +-30 degree panorama.
  EXPECT_NEAR(h.horizon, 37.0, 0.51);
}

TEST(Panorama, ResizesAndMasksRows) {
  const View v = pano({});
  const HolisticImage h = preparePanorama(v, {.width = 90, .sky_rows = 0.2, .ground_rows = 0.2});
  EXPECT_EQ(h.columns(), 90);
  EXPECT_EQ(h.rows(), 19 - 4 - 4);  // 75 * 90 / 360 rounded, then 20 % off each end
  EXPECT_THROW(preparePanorama(v, {.sky_rows = 0.6, .ground_rows = 0.5}), std::invalid_argument);
  View strip = v;
  strip.spec = simStripSpec();
  EXPECT_THROW(preparePanorama(strip), std::invalid_argument);
}

TEST(ImageDifference, MetricsMeanWhatTheySay) {
  cv::Mat a(20, 30, CV_32F), b;
  cv::randu(a, 0.0, 1.0);
  EXPECT_EQ(imageDifference(a, a, IdfMetric::Rms), 0.0);
  b = a + 0.1f;
  EXPECT_NEAR(imageDifference(a, b, IdfMetric::Absolute), 0.1, 1e-6);
  EXPECT_NEAR(imageDifference(a, b, IdfMetric::Rms), 0.1, 1e-6);
  // Correlation ignores gain and offset, which is what makes it robust to illumination.
  EXPECT_NEAR(imageDifference(a, a * 0.5 + 0.2, IdfMetric::Correlation), 0.0, 1e-6);
  EXPECT_GT(imageDifference(a, 1.0 - a, IdfMetric::Correlation), 1.9);
  EXPECT_THROW(imageDifference(a, a.colRange(0, 10), IdfMetric::Rms), std::invalid_argument);
  EXPECT_EQ(idfMetricFromString("correlation"), IdfMetric::Correlation);
  EXPECT_FALSE(idfMetricFromString("l2"));
}

TEST(Ridf, ExactRotationIsFoundAtItsColumn) {
  const HolisticImage home = preparePanorama(pano({.x = 0.3}), {.width = 120});
  for (int k : {0, 1, 17, 60, 119}) {
    HolisticImage cur = home;
    cur.pixels = rotateColumns(home.pixels, k);
    const std::vector<double> curve = rotationalIdf(home, cur, IdfMetric::Absolute);
    ASSERT_EQ(curve.size(), 120u);
    EXPECT_EQ(curve[size_t(k)], 0.0) << k;
    const RidfMinimum m = ridfMinimum(curve, home.step());
    EXPECT_NEAR(angleError(m.heading_change, k * home.step()), 0.0, 1e-9) << k;
    EXPECT_GT(m.depth, 0.3);
  }
}

TEST(Ridf, RotationalCatchmentIsTheValleyAroundTheMinimum) {
  // Minimum at 3; the curve rises to 1 on the left (0 dips again) and to 7 on the right.
  const std::vector<double> curve{2, 4, 3, 0, 1, 2, 3, 4, 2, 1};
  const RidfMinimum m = ridfMinimum(curve, 1.0);
  EXPECT_DOUBLE_EQ(m.shift, 3.25);     // the parabola through 3, 0, 1
  EXPECT_DOUBLE_EQ(m.catchment, 6.0);  // 2 steps left, 4 right
  const std::vector<double> flat(8, 1.0);
  EXPECT_DOUBLE_EQ(ridfMinimum(flat, 1.0).catchment, 7.0);  // never falls: the whole circle
  // A real panorama: its own RIDF has one wide valley around 0.
  const HolisticImage home = preparePanorama(pano({.x = 0.3}), {.width = 90});
  const RidfMinimum self = ridfMinimum(rotationalIdf(home, home, IdfMetric::Rms), home.step());
  EXPECT_GT(rad2deg(self.catchment), 20.0);
  EXPECT_LE(self.catchment, kTwoPi);
}

TEST(Ridf, RenderedTurnInPlaceGivesTheHeadingChange) {
  const Pose home{.x = -0.4, .y = 0.5, .heading = 0.2};
  const HolisticImage h = preparePanorama(pano(home), {.width = 180});
  for (IdfMetric metric : {IdfMetric::Absolute, IdfMetric::Rms, IdfMetric::Correlation})
    for (double turn : {0.0, 0.7, -2.0, 3.0}) {
      Pose cur = home;
      cur.heading = home.heading - turn;  // heading change wrap(theta_home - theta_current) = turn
      const HolisticImage c = preparePanorama(pano(cur), {.width = 180});
      const RidfMinimum m = ridfMinimum(rotationalIdf(h, c, metric), h.step());
      EXPECT_LT(rad2deg(angleError(m.heading_change, turn)), 1.5) << toString(metric) << " " << turn;
    }
}

TEST(MinWarping, RecoversTurnAndDirectionOfKnownDisplacements) {
  const Pose home{.x = 0.0, .y = 0.0, .heading = 0.0};
  const HolisticImage h = preparePanorama(pano(home), {.width = 96});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0), turn(-kPi, kPi);
  for (int k = 0; k < 6; ++k) {
    const Pose cur{.x = 0.9 * u(rng), .y = 1.5 * u(rng), .heading = turn(rng)};
    const HolisticImage c = preparePanorama(pano(cur), {.width = 96});
    const MinWarpingResult r = minWarping(h, c, {.threads = 2});
    EXPECT_LT(rad2deg(angleError(r.heading_change, home.heading - cur.heading)), 8.0) << k;
    EXPECT_LT(rad2deg(angleError(r.home_direction, trueDirection(home, cur))), 20.0) << k;
    EXPECT_LT(r.score, r.mean_score);
  }
}

TEST(MinWarping, SameAnswerForAnyThreadCountAndChecksItsOptions) {
  const HolisticImage h = preparePanorama(pano({}), {.width = 96});
  const HolisticImage c = preparePanorama(pano({.x = 0.5, .y = -0.6, .heading = 1.0}), {.width = 96});
  const MinWarpingResult a = minWarping(h, c, {.threads = 1}), b = minWarping(h, c, {.threads = 2});
  EXPECT_EQ(a.home_direction, b.home_direction);
  EXPECT_EQ(a.score, b.score);
  EXPECT_NE(MinWarpingSearch{.direction_steps = 50}.check(96), "");
  EXPECT_THROW(minWarping(h, c, {.compass_steps = 40}), std::invalid_argument);
}

TEST(Warping, ExactForEqualDistancesAndCloseInTheRoom) {
  // A ring of landmarks at one distance: a painted cylinder of radius 1 around home, seen
  // from 0.4 m away after a turn. The prediction model is exact there.
  const int w = 180;
  const auto paint = [](double world) { return 0.5 + 0.3 * std::sin(3 * world) + 0.2 * std::cos(7 * world); };
  const auto view = [&](double x, double y, double heading) {
    HolisticImage h;
    h.pixels = cv::Mat(4, w, CV_32F);
    h.bearing0 = 0.0;
    for (int j = 0; j < w; ++j) {
      const double b = heading + j * kTwoPi / w;  // world bearing of the column's ray
      // Where that ray from (x, y) meets the unit circle.
      const double dx = std::cos(b), dy = std::sin(b), p = x * dx + y * dy;
      const double t = -p + std::sqrt(p * p - (x * x + y * y - 1));
      for (int r = 0; r < 4; ++r)
        h.pixels.at<float>(r, j) = static_cast<float>(paint(std::atan2(y + t * dy, x + t * dx)));
    }
    return h;
  };
  const HolisticImage home = view(0, 0, 0.3), cur = view(0.4 * std::cos(2.0), 0.4 * std::sin(2.0), -0.5);
  const WarpingResult r = warping(home, cur, {.direction_steps = 90, .compass_steps = 180, .distance_steps = 9});
  EXPECT_LT(rad2deg(angleError(r.heading_change, 0.3 - -0.5)), 2.1);
  EXPECT_LT(rad2deg(angleError(r.home_direction, wrap(2.0 + kPi + 0.5))), 4.1);  // home frame is 0.3
  EXPECT_NEAR(r.ratio, 0.4, 0.051);
  EXPECT_THROW(warping(home, cur, {.max_ratio = 1.0}), std::invalid_argument);
}

TEST(Mfdid, DescendsTowardsHomeWhenAligned) {
  const Pose home{.x = 0.2, .y = 0.3, .heading = 0.5};
  const HolisticImage h = preparePanorama(pano(home), {.width = 180});
  int good = 0, n = 0;
  for (double a = 0; a < kTwoPi - 1e-9; a += kPi / 4, ++n) {
    const Pose cur{.x = home.x + 0.5 * std::cos(a), .y = home.y + 0.5 * std::sin(a), .heading = -1.0};
    const HolisticImage c = alignToHome(preparePanorama(pano(cur), {.width = 180}), home.heading - cur.heading);
    const double d = mfdidGradient(h, c).direction() + (home.heading - cur.heading);  // home -> current frame
    const double err = rad2deg(angleError(d, trueDirection(home, cur)));
    EXPECT_LT(err, 60.0) << a;
    good += err < 30.0;
  }
  EXPECT_GE(good, n - 1);
}

}  // namespace
}  // namespace hl
