// Every method on perfect synthetic correspondences: direction error below 1 degree, or
// below its documented bias (docs/algorithms.md "Every method"). Measured figures are printed.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <map>

#include "homing/registry.h"
#include "homing_test_util.h"

namespace hl {
namespace {

using test::pose;

struct Stats {
  double worst = 0, sum = 0;
  int n = 0, failed = 0;
  double mean() const { return n ? sum / n : 0.0; }
};

// Direction errors of `method` from each current pose to the home pose (0, 0, 0).
Stats directionErrors(const std::string& method, const std::vector<Eigen::Vector3d>& lm, const std::vector<Pose>& poses,
                      const SyntheticOptions& o) {
  const auto m = makeMethod(method);
  Stats s;
  for (const Pose& c : poses) {
    const auto p = makeSyntheticPair(lm, pose(0, 0, 0), c, o);
    const HomingVector v = m->compute(p.input);
    if (!v.ok()) {
      ++s.failed;
      continue;
    }
    const double e = test::directionErrorDeg(v, p.truth);
    s.worst = std::max(s.worst, e);
    s.sum += e;
    ++s.n;
  }
  std::printf("[ measured ] %-15s worst %7.3f deg, mean %7.3f deg over %d poses\n", method.c_str(), s.worst, s.mean(),
              s.n);
  return s;
}

SyntheticOptions panoramaWithDepth() {
  SyntheticOptions o;
  o.view.kind = SyntheticView::Panorama;  // bearings, elevations and 3D points all round
  return o;
}

// 1 m from home in 8 directions, with assorted headings.
std::vector<Pose> nearPoses() {
  std::vector<Pose> out;
  for (int k = 0; k < 8; ++k) {
    const double a = 0.3 + 0.77 * k;  // not a symmetry of the ring
    out.push_back(pose(std::cos(a), std::sin(a), -150.0 + 41.0 * k));
  }
  return out;
}

// Up to 5 m from home (Schroeter & Newman's 10 x 10 m grid), assorted headings.
std::vector<Pose> farPoses() {
  std::vector<Pose> out;
  SplitMixRng rng(3);
  for (int k = 0; k < 12; ++k) out.push_back(pose(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-180, 180)));
  return out;
}

TEST(PerfectData, StructureMethodsAreExactOnAnyLayout) {
  // rigid (3D points) and Goedemé et al.'s structure-based methods (bearing + elevation) need no
  // assumption about the layout: on perfect data they recover the geometry exactly.
  const auto lm = randomLandmarks(40, {0, 0}, 3.0, 20.0, 0.0, 3.0, 11);
  for (const char* m : {"rigid", "goedeme-ransac", "goedeme-ekf"}) {
    const Stats s = directionErrors(m, lm, farPoses(), panoramaWithDepth());
    EXPECT_EQ(s.failed, 0) << m;
    EXPECT_LT(s.worst, 1e-6) << m;
  }
  // The strip sees 270 degrees: same on the stereo strip in a room.
  const Stats s = directionErrors("rigid", test::wallLandmarks(15, 3), farPoses(), SyntheticOptions{});
  EXPECT_LT(s.worst, 1e-6);
}

TEST(PerfectData, BearingOnlyMethodsAreExactWithinTheirBiasOnIsotropicLandmarks) {
  // Isotropic layout: 72 landmarks evenly spaced on a 10 m ring around home, robot 1 m away.
  // The equal distance assumption (Schroeter & Newman 2008 methods) and Argyros' implicit isotropy then hold
  // to first order in the displacement.
  const auto ring = ringLandmarks(72, {0, 0}, 10.0, 0.0, 3.0, 5);
  // Worst errors measured (homing_test, 2026-12-17) in the comments; bounds a little above.
  const std::map<std::string, double> bound = {
      {"alv", 1e-9},        // exact by symmetry (6e-14)
      {"grad-aw", 1e-9},    // exact by symmetry (6e-14)
      {"grad-kw", 0.008},   // kernel weights: second-order effects (0.0066)
      {"grad-nw", 2.2},     // sign weights: each landmark counts fully, so the 5 deg spacing quantises (2.076)
      {"predsearch", 0.5},  // 1 degree search grid: <= 0.5 deg, plus EDA (0.458)
      {"argyros", 0.035},   // (0.0289)
  };
  for (const auto& [m, b] : bound) {
    const Stats s = directionErrors(m, ring, nearPoses(), panoramaWithDepth());
    EXPECT_EQ(s.failed, 0) << m;
    EXPECT_LT(s.worst, b) << m;
  }
}

TEST(PerfectData, BearingOnlyMethodsAreBiasedButHomewardOnTheBearingOnlyPapersLayouts) {
  // Schroeter & Newman 2008 layout (25 landmarks, 5-20 m): the equal distance / isotropy assumptions fail,
  // directions are biased (documented), yet every vector still points homeward (< 90 deg),
  // which is what makes the fields convex (Schroeter & Newman 2008 section 4.2).
  // Worst and mean error per layout (seeds 100-103), measured (homing_test, 2026-12-17); margins
  // 0.5 and 0.25 deg for compiler and libm differences, so that a bias of a few degrees fails.
  struct Measured {
    std::array<double, 4> worst, mean;
  };
  const std::vector<std::pair<const char*, Measured>> measured = {
      {"alv", {{13.562, 17.848, 16.634, 5.087}, {7.102, 9.080, 9.785, 2.785}}},
      {"grad-aw", {{12.258, 19.411, 19.540, 6.306}, {5.797, 8.666, 10.370, 3.245}}},
      {"grad-nw", {{17.332, 22.266, 22.385, 17.539}, {6.615, 10.485, 12.861, 8.584}}},
      {"grad-kw", {{13.022, 18.044, 22.435, 13.621}, {5.731, 8.699, 12.018, 6.372}}},
      {"predsearch", {{11.977, 18.599, 18.225, 5.791}, {5.751, 8.142, 9.590, 2.966}}},
      {"argyros", {{10.837, 13.189, 9.990, 4.534}, {5.722, 4.396, 6.043, 2.103}}},
  };
  for (size_t layout = 0; layout < 4; ++layout) {
    const auto lm = randomLandmarks(25, {0, 0}, 5.0, 20.0, 0.0, 3.0, 100 + layout);
    for (const auto& [m, e] : measured) {
      const Stats s = directionErrors(m, lm, farPoses(), panoramaWithDepth());
      EXPECT_EQ(s.failed, 0) << m;
      EXPECT_LT(s.worst, e.worst[layout] + 0.5) << m << " layout " << layout;
      EXPECT_LT(s.mean(), e.mean[layout] + 0.25) << m << " layout " << layout;
    }
  }
}

TEST(PerfectData, HsvDirectionIsExactWhenHomeIsOnItsAxis) {
  // HSV is rotate-then-drive: its direction is a (or a + pi), exact when home lies on the
  // robot's x axis after the rotation; elsewhere it is a heading, not a direction (bias
  // documented in hsv.h; tests/homing/hsv_test.cpp checks the motion instead).
  const auto lm = test::wallLandmarks(15, 3);
  const std::vector<Pose> on_axis = {pose(-2, 0, 0), pose(1.5, 0, 0), pose(-0.5, 0, 0), pose(3, 0, 0)};
  for (const char* m : {"hsv", "rhsv"}) {
    const Stats s = directionErrors(m, lm, on_axis, SyntheticOptions{});
    EXPECT_LT(s.worst, 1.0) << m;
  }
  // Pure rotations: the heading change is exact.
  const auto hsv = makeMethod("hsv");
  for (double h : {-120.0, -30.0, 10.0, 90.0}) {
    const auto p = makeSyntheticPair(lm, pose(0, 0, 0), pose(0, 0, h), SyntheticOptions{});
    const HomingVector v = hsv->compute(p.input);
    ASSERT_TRUE(v.ok());
    EXPECT_NEAR(*v.heading_change, p.truth.heading_change, 1e-9) << h;
    EXPECT_NEAR(*v.distance, 0.0, 1e-9) << h;
  }
}

}  // namespace
}  // namespace hl
