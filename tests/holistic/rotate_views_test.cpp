// --rotate-views (LoadOptions::rotate_views): each panorama is turned by whole columns at load
// and its true heading and compass with it, in the sense the RIDF measures turns.
#include <gtest/gtest.h>

#include "dataset/load.h"
#include "geometry/angles.h"
#include "holistic/image_difference.h"

#include <opencv2/core.hpp>
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

Dataset room(bool rotate, unsigned long long seed = 1) {
  LoadOptions o;
  o.rotate_views = rotate;
  o.rotate_seed = seed;
  return loadDataset(test::sourceRoot() / "datasets/room-panorama", o);
}

TEST(RotateViews, TurnsEachPanoramaWithItsHeadingAndCompass) {
  const Dataset plain = room(false), turned = room(true);
  ASSERT_EQ(plain.snapshots.size(), turned.snapshots.size());
  int nonzero = 0;
  for (size_t k = 0; k < plain.snapshots.size(); k += 17) {
    const Snapshot &a = plain.snapshots[k], &b = turned.snapshots[k];
    const double turn = wrap(b.ground_truth->heading - a.ground_truth->heading);
    EXPECT_NEAR(wrap(b.view_turn - turn), 0.0, 1e-9);
    ASSERT_TRUE(a.compass && b.compass);
    EXPECT_NEAR(wrap(*b.compass - *a.compass - turn), 0.0, 1e-9);
    nonzero += std::abs(turn) > 1e-9 ? 1 : 0;
    // The RIDF of the turned view against the plain one: heading change theta_plain - theta_turned.
    const HolisticImage home = preparePanorama(loadViews(plain, a)[0]), cur = preparePanorama(loadViews(turned, b)[0]);
    const RidfMinimum m = ridfMinimum(rotationalIdf(home, cur, IdfMetric::Rms), home.step());
    EXPECT_NEAR(wrap(m.heading_change + turn), 0.0, 1e-6) << a.id;
    EXPECT_NEAR(m.value, 0.0, 1e-6) << a.id;  // whole columns: the same pixels
  }
  EXPECT_GE(nonzero, 8);
  // Another seed, other turns; the same seed, the same ones.
  EXPECT_NE(room(true, 2).snapshots[0].view_turn, turned.snapshots[0].view_turn);
  EXPECT_EQ(room(true, 1).snapshots[5].view_turn, turned.snapshots[5].view_turn);
}

TEST(RotateViews, RefusesViewsThatAreNotPanoramas) {
  LoadOptions o;
  o.rotate_views = true;
  try {
    loadDataset(test::sourceRoot() / "datasets/lab-stereo", o);
    FAIL() << "no error";
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.field(), "--rotate-views");
    EXPECT_NE(e.message().find("only panoramas"), std::string::npos) << e.what();
  }
}

TEST(RotateViews, ClockwiseAndCounterClockwisePanoramasTurnAlike) {
  const Dataset plain = room(false);
  View cw = loadViews(plain, plain.snapshots[7])[0];
  // The same pixels, stored counter-clockwise: columns mirrored, the left edge the old right one.
  View ccw = cw;
  ccw.image = cv::Mat();  // not the shared pixels: flip into a buffer of its own
  cv::flip(cw.image, ccw.image, 1);
  ccw.spec.panorama.clockwise = false;
  ccw.spec.panorama.azimuth_left = wrap(cw.spec.panorama.azimuth_left - kTwoPi);
  for (int u : {0, 40, 287}) {
    const auto a = cw.spec.bearing({static_cast<double>(u), 30.0});
    const auto b = ccw.spec.bearing({static_cast<double>(287 - u), 30.0});
    ASSERT_TRUE(a && b);
    ASSERT_NEAR(wrap(*a - *b), 0.0, 1e-9) << u;  // the mirrored spec looks where the original does
  }
  for (const double turn : {deg2rad(30.0), deg2rad(-97.5)}) {
    View t1 = cw, t2 = ccw;  // turnPanorama replaces the images, never writes into them
    turnPanorama(t1, turn);
    turnPanorama(t2, turn);
    cv::Mat back;
    cv::flip(t2.image, back, 1);
    EXPECT_EQ(cv::norm(t1.image, back, cv::NORM_INF), 0.0) << turn;
    EXPECT_GT(cv::norm(t1.image, cw.image, cv::NORM_INF), 0.0);  // it did turn
  }
}

TEST(IgnoreCompass, DropsEveryReadingAndExcludesCompassFromTruth) {
  LoadOptions o;
  o.ignore_compass = true;
  const Dataset ds = loadDataset(test::sourceRoot() / "datasets/room-panorama", o);
  for (const Snapshot& s : ds.snapshots) EXPECT_FALSE(s.compass) << s.id;
  o.compass_from_truth = true;
  EXPECT_NE(o.check().find("--ignore-compass"), std::string::npos);
}

}  // namespace
}  // namespace hl
