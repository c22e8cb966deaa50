// Playbacks: HSV converging in the lab, RHSV's sonar avoiding a barrier HSV hits, a
// compass method on the bundled grid database, the tracked structure-based method, blocking,
// failure, reproducibility and cancellation.
#include <gtest/gtest.h>

#include <sstream>

#include "dataset/load.h"
#include "eval/playback_output.h"
#include "homing/preset.h"
#include "playback/environment.h"
#include "playback/playback.h"
#include "sim/views.h"
#include "testing.h"

namespace hl {
namespace {

double distance(const Pose& a, const Pose& b) { return std::hypot(a.x - b.x, a.y - b.y); }

WorldEnvironment world(const std::string& name, const ViewSpec& spec, WorldEnvironmentOptions o = {}) {
  o.render.supersample = 1;
  return WorldEnvironment(makeWorld(name, 1), spec, o);
}

PlaybackOptions options(const std::string& method, int max_steps) {
  PlaybackOptions o;
  o.method = method;
  applyNamedPreset("table-4.1", o.homing);
  o.max_steps = max_steps;
  return o;
}

PlaybackRun run(const Environment& env, const Pose& home, const Pose& start, const PlaybackOptions& o,
                const JobContext& ctx = {}) {
  Rng rng(hashCombine(o.seed, 1));
  return runPlayback(env, env.observe(home, rng), home, start, o, nullptr, ctx);
}

// The trajectory CSV without the timing columns (the only ones that may differ).
std::string withoutTiming(const std::string& csv) {
  std::istringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    if (line.back() == ',') f.push_back("");
    for (size_t k = 0; k < f.size(); ++k)
      if (k < 20 || k > 24) out += f[k] + ",";
    out += "\n";
  }
  return out;
}

TEST(Playback, HsvConvergesInTheLab) {
  const WorldEnvironment lab = world("lab", simStripSpec(128, 96));
  const Pose home{.x = 0.0, .y = 0.0, .heading = 0.0};
  const Pose start{.x = -1.2, .y = 0.1, .heading = 0.1};
  const PlaybackRun r = run(lab, home, start, options("hsv", 8));
  EXPECT_EQ(r.collisions, 0);
  EXPECT_LT(r.final_error, 0.255);  // measured 0.232 m from 1.204 m (playback_test, 2026-12-17); margin 10 %
  EXPECT_EQ(r.stop_reason, "stop-rule");
  ASSERT_FALSE(r.steps.empty());
  EXPECT_GT(r.steps[0].matches, 20);
  EXPECT_GT(r.initial_seconds, 0.0);
  // One path pose per move plus the start: every step moved, the last one too
  // (Algorithm 1 is a do-while loop: the last comparison's motion is executed).
  EXPECT_EQ(r.path.size(), r.steps.size() + 1);
  EXPECT_GT(std::abs(r.steps.back().drive) + std::abs(r.steps.back().rotate), 0.0);
  double driven = 0;
  for (const auto& s : r.steps) driven += std::abs(s.drive);
  EXPECT_NEAR(r.path_length, driven, 1e-9);  // no noise, no collision: exactly as commanded
  // Without motion noise the odometry is exact.
  EXPECT_NEAR(r.steps.back().odometry.x, r.steps.back().pose.x, 1e-9);
  EXPECT_NEAR(r.steps.back().odometry.heading, r.steps.back().pose.heading, 1e-9);
  for (const auto& s : r.steps) EXPECT_NEAR(s.error, distance(s.pose, home), 1e-12);
}

TEST(Playback, WholeImageMethodsHomeOnTheirOwnPanoramas) {
  // No features used: MinWarping and warping compare the rendered panoramas themselves.
  const WorldEnvironment room = world("room-grid", simPanoramaSpec(144, 30));
  const Pose home{.x = 0.0, .y = 0.0, .heading = 0.0}, start{.x = 0.9, .y = 1.5, .heading = deg2rad(120.0)};
  for (const char* method : {"minwarping", "warping"}) {
    const PlaybackRun r = run(room, home, start, options(method, 20));
    SCOPED_TRACE(method);
    ASSERT_FALSE(r.steps.empty());
    EXPECT_EQ(r.steps[0].vector.status, HomingStatus::Ok) << r.steps[0].vector.reason;
    EXPECT_LT(r.final_error, 0.5) << r.stop_reason;  // from 1.75 m
  }
  EXPECT_THROW(run(room, home, start, options("ridf", 5)), std::invalid_argument);  // a compass cannot drive
  // DID renders its two test steps at every view; its catchment is smaller, so start nearer.
  const PlaybackRun did = run(room, home, {.x = 0.6, .y = 0.5, .heading = deg2rad(120.0)}, options("did", 20));
  ASSERT_FALSE(did.steps.empty());
  EXPECT_EQ(did.steps[0].vector.status, HomingStatus::Ok) << did.steps[0].vector.reason;
  EXPECT_LT(did.final_error, 0.3) << did.stop_reason;  // from 0.78 m
}

TEST(Playback, DidOnAGridReadsTheShownCellsNeighbours) {
  const Dataset ds = loadDataset(test::sourceRoot() / "datasets/room-panorama");
  const GridEnvironment grid(ds, 0);
  const Snapshot& h = *ds.find("g_4_8");
  const PlaybackRun r =
      runPlayback(grid, grid.observeSnapshot(h), *h.ground_truth, *ds.find("g_6_10")->ground_truth, options("did", 10),
                  nullptr);
  ASSERT_FALSE(r.steps.empty());
  EXPECT_EQ(r.steps[0].vector.status, HomingStatus::Ok) << r.steps[0].vector.reason;
  EXPECT_TRUE(r.reached) << r.stop_reason << " " << r.final_error;
}

TEST(Playback, RhsvSonarAvoidsTheBarrierHsvHits) {
  // Home south of the east barrier's end, start north-east of it: the straight line clips
  // the end of the barrier (Fang & Lyons 2018 Fig. 6 in small).
  const WorldEnvironment clutter = world("clutter", simStripSpec(128, 96));
  const Pose home{.x = 0.0, .y = -1.5, .heading = deg2rad(-135)};
  const Pose start{.x = 1.2, .y = -0.3, .heading = deg2rad(-135)};
  ASSERT_TRUE(clutter.move(start, home).collided);
  const PlaybackRun hsv = run(clutter, home, start, options("hsv", 6));
  const PlaybackRun rhsv = run(clutter, home, start, options("rhsv", 4));
  EXPECT_GE(hsv.collisions, 1);
  EXPECT_EQ(hsv.stop_reason, "collision");
  EXPECT_EQ(rhsv.collisions, 0);
  EXPECT_LT(rhsv.final_error, distance(start, home) - 0.5);
  ASSERT_FALSE(rhsv.steps.empty());
  // The sonar turned it away from the goal HSV drove to (left of the barrier's end).
  ASSERT_TRUE(hsv.steps[0].travel && rhsv.steps[0].travel);
  EXPECT_GT(*rhsv.steps[0].travel, *hsv.steps[0].travel + deg2rad(20));
  EXPECT_GT(rhsv.path.size(), rhsv.steps.size() + 1);  // short steps between sonar readings
  for (const auto& s : rhsv.steps) EXPECT_TRUE(s.sonar.has_value());
}

TEST(Playback, RhsvEnclosedIsBlocked) {
  // A 1.6 m x 1.6 m pen: every sonar reads less than D0 = 1.5 m, no heading is admissible.
  World w;
  w.name = "pen";
  using Eigen::Vector3d;
  w.addRect({-0.8, -0.8, 0}, Vector3d::UnitX(), Vector3d::UnitZ(), 1.6, 2, w.nextProcedural(0.5));
  w.addRect({-0.8, 0.8, 0}, Vector3d::UnitX(), Vector3d::UnitZ(), 1.6, 2, w.nextProcedural(0.5));
  w.addRect({-0.8, -0.8, 0}, Vector3d::UnitY(), Vector3d::UnitZ(), 1.6, 2, w.nextProcedural(0.5));
  w.addRect({0.8, -0.8, 0}, Vector3d::UnitY(), Vector3d::UnitZ(), 1.6, 2, w.nextProcedural(0.5));
  w.addRect({-0.8, -0.8, 0}, Vector3d::UnitX(), Vector3d::UnitY(), 1.6, 1.6, w.nextProcedural(0.5));
  WorldEnvironmentOptions eo;
  eo.render.supersample = 1;
  const WorldEnvironment pen(w, simStripSpec(96, 72), eo);
  PlaybackOptions o = options("rhsv", 3);
  o.homing.rhsv.hsv.dtol = 0.001;  // the stop rule never holds: the vector must be driven
  o.homing.rhsv.hsv.tol = 1e-4;
  o.homing.rhsv.near_start = 0.1;
  const PlaybackRun r = run(pen, Pose{.x = 0.3, .y = 0.0}, Pose{.x = -0.3, .y = 0.05}, o);
  ASSERT_EQ(r.steps.size(), 1u) << r.stop_reason;
  EXPECT_EQ(r.steps[0].vector.status, HomingStatus::Ok) << r.steps[0].vector.reason;
  EXPECT_EQ(r.stop_reason, "blocked");
  EXPECT_EQ(r.path.size(), 1u);
  EXPECT_EQ(r.collisions, 0);
}

TEST(Playback, CompassMethodOnTheGridDatabase) {
  const Dataset ds = loadDataset(test::sourceRoot() / "datasets/room-panorama");
  const GridEnvironment grid(ds, 0);
  const Snapshot& h = *ds.find("g_5_8");
  const Pose start{.x = -1.35, .y = -2.1, .heading = 1.0};  // the heading is the database's on a grid
  const PlaybackRun r = runPlayback(grid, grid.observeSnapshot(h), *h.ground_truth, start, options("alv", 25), nullptr);
  EXPECT_LT(r.final_error, 0.18);  // measured 0.164 m from 2.58 m (playback_test, 2026-12-17); margin 10 %
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.stop_reason, "at-home-view");
  ASSERT_GE(r.steps.size(), 3u);
  EXPECT_EQ(r.steps[0].source, "g_0_1");
  EXPECT_EQ(r.steps.back().source, "g_5_8");  // shown the home snapshot itself
  for (const auto& s : r.steps) {
    EXPECT_DOUBLE_EQ(s.pose.heading, h.ground_truth->heading);
    if (s.step + 1 < static_cast<int>(r.steps.size())) {
      EXPECT_GT(s.drive, 0.0);
      EXPECT_LE(s.drive, 0.3);  // step_length, or halved
    }
  }
  EXPECT_LT(r.steps.back().error, r.steps.front().error);
}

TEST(Playback, DepthMethodWithoutDepthFails) {
  const Dataset ds = loadDataset(test::sourceRoot() / "datasets/room-panorama");
  const GridEnvironment grid(ds, 0);
  const Snapshot& h = *ds.find("g_5_8");
  PlaybackOptions o = options("hsv", 10);
  o.max_failures = 2;
  const PlaybackRun r = runPlayback(grid, grid.observeSnapshot(h), *h.ground_truth, Pose{.x = 0, .y = -1}, o, nullptr);
  EXPECT_EQ(r.stop_reason, "method-failed");  // matches there are, without depth
  ASSERT_EQ(r.steps.size(), 2u);
  EXPECT_FALSE(r.steps[0].vector.ok());
  EXPECT_EQ(r.path.size(), 1u);
  EXPECT_DOUBLE_EQ(r.final_pose.y, -1.0);
}

TEST(Playback, GoedemeEkfTrackedInTheLab) {
  const WorldEnvironment lab = world("lab", simPanoramaSpec(360, 75));
  const Pose home{.x = 0.0, .y = 0.0, .heading = 0.0};
  const Pose start{.x = -1.2, .y = 0.4, .heading = -0.2};
  PlaybackOptions o = options("goedeme-ekf", 10);
  o.keep_tracks = true;
  const PlaybackRun r = run(lab, home, start, o);
  EXPECT_LT(r.final_error, 0.075);  // measured 0.067 m from 1.26 m (playback_test, 2026-12-17); margin 12 %
  EXPECT_TRUE(r.steps[0].tracks.empty()) << "the start is matched, not tracked";
  EXPECT_EQ(r.collisions, 0);
  ASSERT_GE(r.steps.size(), 3u);
  // Matched once: later steps only track (no extraction), and the EKF's remaining share of
  // the first estimate shrinks as the robot drives towards home.
  EXPECT_GT(r.steps[0].extract_seconds, 0.0);
  for (size_t k = 1; k < r.steps.size(); ++k) {
    const PlaybackStep& s = r.steps[k];
    EXPECT_EQ(s.extract_seconds, 0.0);
    EXPECT_GT(s.track_seconds, 0.0);
    EXPECT_GT(s.matches, 10);
    EXPECT_EQ(static_cast<int>(s.tracks.size()), s.matches) << "kept tracks are what the method saw";
    ASSERT_TRUE(s.vector.relative_distance && r.steps[k - 1].vector.relative_distance);
    EXPECT_LT(*s.vector.relative_distance, *r.steps[k - 1].vector.relative_distance);
  }
  ASSERT_TRUE(r.steps[0].vector.relative_distance);
  EXPECT_NEAR(*r.steps[0].vector.relative_distance, 1.0, 1e-9);
}

TEST(Playback, TrackedHsvAndNoiseAreReproducible) {
  // Motion, compass and sonar noise, tracked matches; two render thread counts.
  WorldEnvironmentOptions e1, e2;
  e1.noise = e2.noise = SensorNoise{.imu_sigma = deg2rad(0.5), .compass_sigma = deg2rad(2), .sonar_sigma = 0.02};
  e1.render.threads = 1;
  e2.render.threads = 2;
  const WorldEnvironment a = world("lab", simStripSpec(96, 72), e1), b = world("lab", simStripSpec(96, 72), e2);
  PlaybackOptions o = options("hsv", 4);
  o.track = true;
  o.motion = MotionNoise{.turn_sigma = 0.05, .turn_bias_sigma = deg2rad(1), .drive_sigma = 0.05};
  o.seed = 7;
  const Pose home{}, start{.x = -1.0, .y = 0.2, .heading = 0.2};
  const PlaybackRun ra = run(a, home, start, o), rb = run(b, home, start, o);
  EXPECT_EQ(withoutTiming(trajectoryCsv(ra)), withoutTiming(trajectoryCsv(rb)));
  EXPECT_LT(ra.final_error, 0.335);  // measured 0.304 m from 1.02 m (playback_test, 2026-12-17); margin 10 %
  ASSERT_GE(ra.steps.size(), 2u);
  EXPECT_GT(ra.steps[1].track_seconds, 0.0);
  EXPECT_NE(ra.steps[1].odometry.x, ra.steps[1].pose.x);  // noise: odometry drifts from truth
  o.seed = 8;
  const PlaybackRun rc = run(a, home, start, o);
  EXPECT_NE(withoutTiming(trajectoryCsv(ra)), withoutTiming(trajectoryCsv(rc)));
}

TEST(Playback, CancelledBetweenSteps) {
  const WorldEnvironment lab = world("lab", simPanoramaSpec(180, 40));
  CancelFlag flag{false};
  int reports = 0;
  const JobContext ctx(&flag, [&](double, std::string_view) {
    if (++reports == 2) flag = true;
  });
  EXPECT_THROW(run(lab, Pose{}, Pose{.x = -1.0}, options("alv", 10), ctx), Cancelled);
  EXPECT_EQ(reports, 2);
}

TEST(Playback, InvalidOptionsNameTheField) {
  PlaybackOptions o;
  o.method = "teleport";
  EXPECT_NE(o.check().find("teleport"), std::string::npos);
  o = PlaybackOptions{};
  o.sonar_step = 0;
  EXPECT_NE(o.check().find("sonar_step"), std::string::npos);
  o = PlaybackOptions{};
  o.motion.drive_sigma = -1;
  EXPECT_NE(o.check().find("motion.drive_sigma"), std::string::npos);
  o = PlaybackOptions{};
  o.homing.hsv.g_a = 2;
  EXPECT_NE(o.check().find("hsv"), std::string::npos);
  const WorldEnvironment lab = world("lab", simPanoramaSpec(180, 40));
  o.max_steps = 0;
  EXPECT_THROW(run(lab, Pose{}, Pose{.x = -1.0}, o), std::invalid_argument);
}

TEST(PlaybackOutput, CsvJsonAndSvg) {
  const WorldEnvironment lab = world("lab", simPanoramaSpec(180, 40));
  const PlaybackRun r = run(lab, Pose{}, Pose{.x = -0.8, .y = 0.3}, options("alv", 3));
  const std::string csv = trajectoryCsv(r);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), static_cast<long>(r.steps.size() + 1));
  EXPECT_EQ(csv.rfind("step,x_m,y_m,heading_deg,", 0), 0u);
  EXPECT_NE(csv.find("\n0,-0.8000,0.3000,0.000,"), std::string::npos);
  const std::string json = playbackJson(r, R"({"note": "x"})");
  EXPECT_NE(json.find("\"final_error_m\""), std::string::npos);
  EXPECT_NE(json.find("\"note\": \"x\""), std::string::npos);
  EXPECT_THROW(playbackJson(r, "[1, 2]"), std::invalid_argument);
  const std::string svg = trackSvg({&r, &r}, lab, "two <runs>");
  EXPECT_NE(svg.find("two &lt;runs&gt;"), std::string::npos);
  size_t polylines = 0;
  for (size_t p = svg.find("<polyline"); p != std::string::npos; p = svg.find("<polyline", p + 1)) ++polylines;
  EXPECT_EQ(polylines, 2u);
  test::TempDir tmp;
  writePlaybackRun(tmp.path() / "out", r, lab, "");
  for (const char* f : {"trajectory.csv", "run.json", "track.svg"})
    EXPECT_TRUE(std::filesystem::exists(tmp.path() / "out" / f)) << f;
  EXPECT_EQ(test::readText(tmp.path() / "out" / "trajectory.csv"), csv);
}

}  // namespace
}  // namespace hl
