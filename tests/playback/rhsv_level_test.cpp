// Fang & Lyons section 4.1: "in level terrain with no obstacles, HSV and RHSV are the same
// algorithm". Playback in the open lab from starts all round home (ahead, behind, beside,
// headings up to nearly 180 degrees off home's): RHSV must end no farther from home than HSV (plus a small margin), and
// it must not turn round at every step when home is behind it.
#include <gtest/gtest.h>

#include <cstdio>

#include "homing/preset.h"
#include "playback/environment.h"
#include "playback/playback.h"
#include "sim/views.h"

namespace hl {
namespace {

PlaybackRun runFrom(const WorldEnvironment& lab, const Pose& home, const Pose& start, const std::string& method) {
  PlaybackOptions o;
  o.method = method;
  applyNamedPreset("table-4.1", o.homing);
  o.max_steps = 12;
  Rng rng(hashCombine(o.seed, 1));
  return runPlayback(lab, lab.observe(home, rng), home, start, o, nullptr);
}

WorldEnvironment openLab() {
  WorldEnvironmentOptions eo;
  eo.render.supersample = 1;
  return WorldEnvironment(makeWorld("lab", 1), simStripSpec(128, 96), eo);
}

TEST(RhsvLevel, HomeStraightBehindIsReachedWithoutTurningRound) {
  // The reviewer's case: home 1.5 m straight behind. HSV reverses onto it; RHSV used to turn
  // by a + 180 degrees, then eq. 3's arithmetic mean sent it back (headings 0, 178, 10, ...).
  const WorldEnvironment lab = openLab();
  const Pose home{};
  const Pose start{.x = 1.5, .y = 0.0, .heading = 0.0};
  const PlaybackRun hsv = runFrom(lab, home, start, "hsv");
  const PlaybackRun rhsv = runFrom(lab, home, start, "rhsv");
  std::printf("[ measured ] home behind: hsv %.3f m in %zu steps (%s), rhsv %.3f m in %zu steps (%s)\n",
              hsv.final_error, hsv.steps.size(), hsv.stop_reason.c_str(), rhsv.final_error, rhsv.steps.size(),
              rhsv.stop_reason.c_str());
  EXPECT_LT(hsv.final_error, 0.3);
  EXPECT_LT(rhsv.final_error, 0.3);
  EXPECT_TRUE(rhsv.reached);
  EXPECT_EQ(rhsv.stop_reason, "stop-rule");
  EXPECT_LE(rhsv.steps.size(), hsv.steps.size() + 1);
  ASSERT_FALSE(rhsv.steps.empty());
  EXPECT_LT(rhsv.steps[0].drive, 0.0);  // it reverses, as HSV does
  for (const auto& s : rhsv.steps) EXPECT_LT(std::abs(s.pose.heading), deg2rad(30)) << "step " << s.step;
}

TEST(RhsvLevel, NeverWorseThanHsvFromStartsAllRound) {
  const WorldEnvironment lab = openLab();
  const Pose home{.x = 0.1, .y = -0.2, .heading = deg2rad(20)};
  struct Start {
    double bearing_deg, range, heading_offset_deg;  // start position relative to home's heading
  };
  const Start starts[] = {
      {0, 1.4, 0},    {0, 1.0, 25},   {180, 1.4, 0},  {180, 1.0, -25}, {90, 0.8, 0},
      {-90, 0.8, 10}, {45, 1.2, -15}, {135, 1.2, 15}, {-45, 1.2, 30},  {-135, 1.2, -30},
      {170, 1.6, 40}, {10, 1.6, -40}, {0, 1.2, 160},  {180, 1.2, -170}};  // turned nearly round: a near 180 degrees
  int n = 0;
  double hsv_sum = 0, rhsv_sum = 0;
  for (const Start& s : starts) {
    const double b = home.heading + deg2rad(s.bearing_deg);
    const Pose start{.x = home.x + s.range * std::cos(b),
                     .y = home.y + s.range * std::sin(b),
                     .heading = wrap(home.heading + deg2rad(s.heading_offset_deg))};
    const PlaybackRun hsv = runFrom(lab, home, start, "hsv");
    const PlaybackRun rhsv = runFrom(lab, home, start, "rhsv");
    std::printf("[ measured ] start %+5.0f deg %.1f m heading %+4.0f: hsv %.3f m (%s), rhsv %.3f m (%s)\n",
                s.bearing_deg, s.range, s.heading_offset_deg, hsv.final_error, hsv.stop_reason.c_str(),
                rhsv.final_error, rhsv.stop_reason.c_str());
    EXPECT_EQ(rhsv.collisions, 0);
    EXPECT_LE(rhsv.final_error, hsv.final_error + 0.1)
        << "start bearing " << s.bearing_deg << " range " << s.range << " heading " << s.heading_offset_deg;
    hsv_sum += hsv.final_error;
    rhsv_sum += rhsv.final_error;
    ++n;
  }
  std::printf("[ measured ] mean final error over %d starts: hsv %.3f m, rhsv %.3f m\n", n, hsv_sum / n, rhsv_sum / n);
  EXPECT_LE(rhsv_sum, hsv_sum + 0.02 * n);
}

}  // namespace
}  // namespace hl
