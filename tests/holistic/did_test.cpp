// DID (holistic/did.h, the `did` method, pipeline/test_views.h): the least-squares gradient,
// the method on test steps rendered in the room world, and the grid neighbours it reads on a
// grid database.
#include <gtest/gtest.h>

#include "dataset/load.h"
#include "geometry/angles.h"
#include "holistic/did.h"
#include "homing/comparison.h"
#include "homing/registry.h"
#include "pipeline/test_views.h"
#include "sim/render.h"
#include "sim/views.h"
#include "sim/world.h"
#include "testing.h"

namespace hl {
namespace {

TEST(DidGradient, RecoversALinearDifferenceAndRefusesCollinearSteps) {
  const Eigen::Vector2d g(0.3, -0.7);
  std::vector<DidSample> s;
  for (const Eigen::Vector2d& o : {Eigen::Vector2d(0.1, 0), Eigen::Vector2d(0, 0.1), Eigen::Vector2d(-0.1, 0.05)})
    s.push_back({o, 2.0 + g.dot(o)});
  const auto fit = didGradient(2.0, s);
  ASSERT_TRUE(fit);
  EXPECT_NEAR((*fit - g).norm(), 0.0, 1e-9);
  EXPECT_FALSE(didGradient(2.0, {s[0]}));
  EXPECT_FALSE(didGradient(2.0, {{{0.1, 0}, 2.1}, {{-0.2, 0}, 1.9}}));  // both on the x axis
}

View roomView(const Pose& p) {
  static const World w = makeWorld("room-grid");
  return render(w, simPanoramaSpec(288, 60), p, {.supersample = 1, .threads = 2});
}

TEST(DidMethod, TestStepsPointHomeFromHalfAMetre) {
  const Pose home{.x = 0.0, .y = 0.0, .heading = 0.0};
  int good = 0;
  for (int k = 0; k < 8; ++k) {
    const double a = k * kPi / 4;
    const Pose cur{.x = 0.5 * std::cos(a), .y = 0.5 * std::sin(a), .heading = 0.4 * k};
    HomingInput in;
    in.home_panorama = roomView(home);
    in.current_panorama = roomView(cur);
    in.home_compass = home.heading;
    in.current_compass = cur.heading;
    for (const Eigen::Vector2d& d : {Eigen::Vector2d(0.1, 0), Eigen::Vector2d(0, 0.1)}) {
      Pose p = cur;
      p.x += std::cos(cur.heading) * d.x() - std::sin(cur.heading) * d.y();
      p.y += std::sin(cur.heading) * d.x() + std::cos(cur.heading) * d.y();
      in.test_views.push_back({roomView(p), d, 0.0});
    }
    const HomingVector v = makeMethod("did")->compute(in);
    ASSERT_TRUE(v.ok()) << v.reason;
    const double err = std::abs(wrap(v.direction - homingTruth(cur, home).direction));
    good += err < deg2rad(30) ? 1 : 0;
  }
  EXPECT_GE(good, 7);
}

TEST(DidMethod, NeedsTwoTestViewsOffTheLine) {
  HomingInput in;
  in.home_panorama = roomView({});
  in.current_panorama = roomView({.x = 0.4});
  EXPECT_NE(makeMethod("did")->compute(in).reason.find("a short step away"), std::string::npos);
  in.test_views = {{roomView({.x = 0.5}), {0.1, 0}, 0.0}, {roomView({.x = 0.3}), {-0.1, 0}, 0.0}};
  EXPECT_NE(makeMethod("did")->compute(in).reason.find("one line"), std::string::npos);
  EXPECT_TRUE(methodInfo("did").test_views);
  EXPECT_FALSE(methodInfo("mfdid").test_views);
}

TEST(GridTestViews, TheFourNeighboursInTheCurrentFrame) {
  LoadOptions o;
  o.rotate_views = true;  // headings differ: offsets and turns must follow them
  const Dataset ds = loadDataset(test::sourceRoot() / "datasets/room-panorama", o);
  const Snapshot& c = *ds.find("g_4_8");
  const std::vector<TestView> t = gridTestViews(ds, c, "");
  ASSERT_EQ(t.size(), 4u);
  for (const TestView& v : t) {
    EXPECT_NEAR(v.offset.norm(), 0.3, 1e-9);
    EXPECT_FALSE(v.view.image.empty());
  }
  // The first is cell (5, 8), 0.3 m along world x: in the current frame, turned by -heading.
  const double h = c.ground_truth->heading;
  EXPECT_NEAR(t[0].offset.x(), 0.3 * std::cos(h), 1e-9);
  EXPECT_NEAR(t[0].offset.y(), -0.3 * std::sin(h), 1e-9);
  EXPECT_NEAR(wrap(t[0].turn - (ds.find("g_5_8")->ground_truth->heading - h)), 0.0, 1e-9);
  EXPECT_EQ(gridTestViews(ds, *ds.find("g_0_0"), "").size(), 2u);  // a corner
  EXPECT_THROW(gridTestViews(ds, c, "nope"), std::invalid_argument);
}

}  // namespace
}  // namespace hl
