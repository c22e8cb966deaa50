// Perfect memory (core/holistic/perfect_memory.h) on panoramas rendered in the room world:
// a snapshot seen again after a turn is found, with the turn, at any thread count.
#include <gtest/gtest.h>

#include "geometry/angles.h"
#include "holistic/perfect_memory.h"
#include "sim/render.h"
#include "sim/views.h"
#include "sim/world.h"

namespace hl {
namespace {

HolisticImage roomPano(const Pose& p) {
  static const World room = makeWorld("room-grid");
  return preparePanorama(render(room, simPanoramaSpec(180, 40), p, {.supersample = 1, .threads = 2}), {.width = 90});
}

std::vector<HolisticImage> routeImages() {
  std::vector<HolisticImage> out;
  for (int k = 0; k < 6; ++k) out.push_back(roomPano({.x = -0.9 + 0.35 * k, .y = -1.5, .heading = 0.3 * k}));
  return out;
}

TEST(PerfectMemory, FindsTheSnapshotSeenAgainAfterATurnAndTheTurn) {
  const PerfectMemory memory(routeImages(), IdfMetric::Rms);
  for (int k : {0, 2, 5}) {
    // At snapshot k's position, turned by +40 degrees: the memory turns back by -40 degrees.
    const Pose at{.x = -0.9 + 0.35 * k, .y = -1.5, .heading = 0.3 * k + deg2rad(40)};
    const MemoryMatch m = memory.best(roomPano(at));
    EXPECT_EQ(m.snapshot, k);
    EXPECT_NEAR(rad2deg(m.ridf.heading_change), -40.0, 2.0) << k;
    ASSERT_EQ(m.differences.size(), 6u);
    for (size_t j = 0; j < m.differences.size(); ++j) EXPECT_GE(m.differences[j], m.ridf.value);
  }
}

TEST(PerfectMemory, SameAnswerAtAnyThreadCount) {
  const PerfectMemory memory(routeImages(), IdfMetric::Correlation);
  const HolisticImage q = roomPano({.x = 0.1, .y = -1.4, .heading = 2.0});
  const MemoryMatch a = memory.best(q, 1), b = memory.best(q, 2);
  EXPECT_EQ(a.snapshot, b.snapshot);
  EXPECT_EQ(a.ridf.heading_change, b.ridf.heading_change);
  EXPECT_EQ(a.differences, b.differences);
}

TEST(PerfectMemory, RefusesEmptyAndMismatchedImages) {
  EXPECT_THROW(PerfectMemory({}, IdfMetric::Rms), std::invalid_argument);
  std::vector<HolisticImage> images = routeImages();
  HolisticImage wide = images[0];
  wide.pixels = cv::Mat::zeros(wide.rows(), wide.columns() * 2, CV_32FC1);
  EXPECT_THROW(PerfectMemory({images[0], wide}, IdfMetric::Rms), std::invalid_argument);
  const PerfectMemory memory(images, IdfMetric::Rms);
  EXPECT_THROW(memory.best(wide), std::invalid_argument);
}

}  // namespace
}  // namespace hl
