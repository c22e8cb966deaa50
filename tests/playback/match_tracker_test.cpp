// MatchTracker: a turn between two panoramas is taken out before KLT, so the start's matches
// survive it and their bearings follow the turn; without the turn they are mostly lost.
#include <gtest/gtest.h>

#include "pipeline/pair_matching.h"
#include "geometry/angles.h"
#include "playback/match_tracker.h"
#include "sim/render.h"
#include "sim/views.h"
#include "sim/world.h"

namespace hl {
namespace {

TEST(MatchTracker, PanoramaTurnIsCompensated) {
  const World lab = makeWorld("lab", 1);
  const ViewSpec spec = simPanoramaSpec(720, 150);
  const RenderOptions ro{.supersample = 1, .threads = 0};
  const Pose home{.x = 0.0, .y = 0.0, .heading = 0.0};
  const Pose start{.x = 0.8, .y = 0.4, .heading = 0.3};
  const double turn = deg2rad(50.0);
  Pose turned = start;
  turned.heading += turn;
  const View home_view = render(lab, spec, home, ro), start_view = render(lab, spec, start, ro);
  const View turned_view = render(lab, spec, turned, ro);
  const PairMatches m = matchViews(home_view, start_view, FeatureOptions{}, nullptr);
  ASSERT_GT(m.correspondences.size(), 50u);

  auto alive = [&](double told, MatchTracker::Frame* out) {
    MatchTracker t(spec);
    t.start(start_view, m.correspondences);
    MatchTracker::Frame f = t.step(turned_view, told);
    if (out) *out = f;
    return f.correspondences.size();
  };
  MatchTracker::Frame f;
  const size_t compensated = alive(turn, &f), blind = alive(0.0, nullptr);
  EXPECT_GT(compensated, m.correspondences.size() * 7 / 10) << "blind " << blind;
  EXPECT_GT(compensated, 2 * blind);
  // Each surviving track's bearing moved by the turn (a pure rotation).
  int near = 0;
  for (const auto& c : f.correspondences) {
    const auto before = m.correspondences[static_cast<size_t>(c.index)].current.bearing;
    ASSERT_TRUE(before && c.current.bearing);
    near += std::abs(wrap(*c.current.bearing - (*before - turn))) < deg2rad(1.0);
  }
  EXPECT_GT(near, static_cast<int>(f.correspondences.size()) * 9 / 10);
}

}  // namespace
}  // namespace hl
