// Reading a playback run back: a real run on the bundled grid database and a hand-made run
// with every optional field set, written by writePlaybackRun and read by readPlaybackRun, and
// the errors for malformed or missing files.
#include <gtest/gtest.h>

#include <filesystem>

#include "dataset/load.h"
#include "eval/playback_output.h"
#include "eval/playback_read.h"
#include "homing/preset.h"
#include "playback/environment.h"
#include "playback/playback.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

// Half a unit of the last printed digit, plus rounding slack.
constexpr double kMetres = 0.6e-4;
constexpr double kRad = 0.6e-3 * (kPi / 180.0);
constexpr double kSeconds = 0.6e-6;

struct Grid {
  Dataset ds = loadDataset(test::sourceRoot() / "datasets/room-panorama");
  GridEnvironment env{ds, 0};
};

const Grid& grid() {
  static const Grid g;
  return g;
}

void expectPose(const Pose& a, const Pose& b, double metres, double rad, const std::string& what) {
  EXPECT_NEAR(a.x, b.x, metres) << what;
  EXPECT_NEAR(a.y, b.y, metres) << what;
  EXPECT_NEAR(wrap(a.heading - b.heading), 0.0, rad) << what;
  EXPECT_NEAR(a.tilt.roll, b.tilt.roll, rad) << what;
  EXPECT_NEAR(a.tilt.pitch, b.tilt.pitch, rad) << what;
}

void expectOptional(const std::optional<double>& a, const std::optional<double>& b, double tol,
                    const std::string& what) {
  ASSERT_EQ(a.has_value(), b.has_value()) << what;
  if (a) {
    EXPECT_NEAR(*a, *b, tol) << what;
  }
}

void expectSameRun(const PlaybackRun& r, const PlaybackRun& w) {
  EXPECT_EQ(r.method, w.method);
  EXPECT_EQ(r.environment, w.environment);
  expectPose(r.home, w.home, 1e-12, 1e-12, "home");
  expectPose(r.start, w.start, 1e-12, 1e-12, "start");
  expectPose(r.final_pose, w.final_pose, 1e-12, 1e-12, "final");
  EXPECT_DOUBLE_EQ(r.final_error, w.final_error);
  EXPECT_DOUBLE_EQ(r.path_length, w.path_length);
  EXPECT_EQ(r.collisions, w.collisions);
  EXPECT_EQ(r.stop_reason, w.stop_reason);
  EXPECT_EQ(r.reached, w.reached);
  EXPECT_DOUBLE_EQ(r.reach_radius, w.reach_radius);
  EXPECT_NEAR(r.initial_seconds, w.initial_seconds, 1e-12);
  ASSERT_EQ(r.steps.size(), w.steps.size());
  for (size_t k = 0; k < r.steps.size(); ++k) {
    const PlaybackStep &a = r.steps[k], &b = w.steps[k];
    const std::string at = "step " + std::to_string(k);
    EXPECT_EQ(a.step, b.step) << at;
    expectPose(a.pose, b.pose, kMetres, kRad, at + " pose");
    expectPose(a.odometry, b.odometry, kMetres, kRad, at + " odometry");
    EXPECT_EQ(a.source, b.source) << at;
    EXPECT_EQ(a.vector.status, b.vector.status) << at;
    EXPECT_EQ(a.vector.used, b.vector.used) << at;
    if (b.vector.ok()) {
      EXPECT_NEAR(wrap(a.vector.direction - b.vector.direction), 0.0, kRad) << at;
    }
    expectOptional(a.vector.distance, b.vector.distance, kMetres, at + " distance");
    expectOptional(a.vector.relative_distance, b.vector.relative_distance, 0.6e-4, at + " relative");
    expectOptional(a.vector.heading_change, b.vector.heading_change, kRad, at + " heading_change");
    EXPECT_EQ(a.matches, b.matches) << at;
    ASSERT_EQ(a.sonar.has_value(), b.sonar.has_value()) << at;
    for (size_t i = 0; a.sonar && i < a.sonar->size(); ++i) EXPECT_NEAR((*a.sonar)[i], (*b.sonar)[i], 0.6e-3) << at;
    expectOptional(a.travel, b.travel, kRad, at + " travel");
    EXPECT_NEAR(a.rotate, b.rotate, kRad) << at;
    EXPECT_NEAR(a.drive, b.drive, kMetres) << at;
    EXPECT_EQ(a.collided, b.collided) << at;
    EXPECT_NEAR(a.error, b.error, kMetres) << at;
    EXPECT_NEAR(a.extract_seconds, b.extract_seconds, kSeconds) << at;
    EXPECT_NEAR(a.match_seconds, b.match_seconds, kSeconds) << at;
    EXPECT_NEAR(a.track_seconds, b.track_seconds, kSeconds) << at;
    EXPECT_NEAR(a.method_seconds, b.method_seconds, kSeconds) << at;
    EXPECT_NEAR(a.vector.seconds, b.method_seconds, kSeconds) << at;
    EXPECT_NEAR(a.seconds, b.seconds, kSeconds) << at;
  }
  ASSERT_EQ(r.path.size(), r.steps.size() + 1);
  for (size_t k = 0; k < r.steps.size(); ++k) EXPECT_DOUBLE_EQ(r.path[k].x, r.steps[k].pose.x);
  EXPECT_DOUBLE_EQ(r.path.back().x, r.final_pose.x);
}

// Every optional field set on one step and absent on the other; awkward text in source.
PlaybackRun handMade() {
  PlaybackRun run;
  run.method = "rhsv";
  run.environment = "world lab (seed 1)";
  run.home = Pose{.x = 0.5, .y = -0.25, .heading = 0.3, .tilt = {0.02, -0.01}};
  run.start = Pose{.x = -1.23456789, .y = 2.5, .heading = -2.9, .tilt = {0.05, 0.03}};
  run.final_pose = Pose{.x = 0.4, .y = -0.2, .heading = 0.31, .tilt = run.start.tilt};
  run.final_error = 0.1118033988749895;
  run.path_length = 4.123456789;
  run.collisions = 1;
  run.stop_reason = "stop-rule";
  run.reached = true;
  run.reach_radius = 0.3;
  run.initial_seconds = 0.8581234;
  PlaybackStep a;
  a.step = 0;
  a.pose = run.start;
  a.odometry = Pose{.x = -1.2, .y = 2.49, .heading = -2.91, .tilt = run.start.tilt};
  a.source = "cell, \"quoted\"";
  a.vector.direction = deg2rad(-123.4567);
  a.vector.distance = 2.71828;
  a.vector.relative_distance = 0.75;
  a.vector.heading_change = deg2rad(33.3);
  a.vector.used = 42;
  a.matches = 57;
  SonarRanges sonar{};
  for (size_t i = 0; i < sonar.size(); ++i) sonar[i] = 0.5 + 0.123 * static_cast<double>(i);
  a.sonar = sonar;
  a.travel = deg2rad(-100.25);
  a.rotate = deg2rad(170.0);
  a.drive = 0.8765;
  a.extract_seconds = 0.1234567;
  a.match_seconds = 0.0421;
  a.track_seconds = 0.0;
  a.method_seconds = 0.00123;
  a.vector.seconds = a.method_seconds;
  a.seconds = 0.2;
  a.collided = true;
  a.error = 3.1;
  PlaybackStep b;
  b.step = 1;
  b.pose = Pose{.x = 0.1, .y = 0.0, .heading = 3.0, .tilt = run.start.tilt};
  b.odometry = b.pose;
  b.vector.status = HomingStatus::TooFewMatches;
  b.matches = 2;
  b.error = 0.5;
  run.steps = {a, b};
  return run;
}

TEST(PlaybackRead, HandMadeRunRoundTrips) {
  test::TempDir tmp;
  const PlaybackRun w = handMade();
  const std::string options = R"({"method":"rhsv","max_steps":3,"homing":{"rhsv":{"g_c":0.5}}})";
  writePlaybackRun(tmp.path() / "run", w, grid().env, options);
  const PlaybackRun r = readPlaybackRun(tmp.path() / "run");
  expectSameRun(r, w);
  EXPECT_TRUE(r.steps[0].collided);
  EXPECT_FALSE(r.steps[1].vector.distance.has_value());
  EXPECT_EQ(r.steps[1].vector.direction, 0.0);
  EXPECT_EQ(readPlaybackOptionsJson(tmp.path() / "run"), options);
  writePlaybackRun(tmp.path() / "bare", w, grid().env, "");
  EXPECT_EQ(readPlaybackOptionsJson(tmp.path() / "bare"), "");
}

TEST(PlaybackRead, RealGridRunRoundTrips) {
  const Grid& g = grid();
  const Snapshot& h = *g.ds.find("g_5_8");
  PlaybackOptions o;
  o.method = "alv";
  applyNamedPreset("table-4.1", o.homing);
  o.max_steps = 3;
  const Pose start{.x = -1.35, .y = -2.1, .heading = 1.0};
  const PlaybackRun w = runPlayback(g.env, g.env.observeSnapshot(h), *h.ground_truth, start, o, nullptr);
  ASSERT_EQ(w.steps.size(), 3u);
  test::TempDir tmp;
  writePlaybackRun(tmp.path(), w, g.env, "");
  const PlaybackRun r = readPlaybackRun(tmp.path());
  expectSameRun(r, w);
  EXPECT_EQ(r.steps[0].source, "g_0_1");
  // Writing what was read gives the same trajectory file (the printed precision is stable).
  EXPECT_EQ(trajectoryCsv(r), trajectoryCsv(w));
}

void replaceInFile(const std::filesystem::path& p, const std::string& from, const std::string& to) {
  std::string text = test::readText(p);
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  test::writeText(p, text);
}

TEST(PlaybackRead, BadNumberNamesFileLineAndColumn) {
  test::TempDir tmp;
  PlaybackRun w = handMade();
  w.steps[1].pose.x = 0.1;  // printed "0.1000" on line 3 (header, step 0, step 1)
  writePlaybackRun(tmp.path(), w, grid().env, "");
  replaceInFile(tmp.path() / "trajectory.csv", "\n1,0.1000,", "\n1,0.1x00,");
  try {
    readPlaybackRun(tmp.path());
    FAIL() << "accepted a bad number";
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.file(), tmp.path() / "trajectory.csv");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "x_m");
    EXPECT_NE(e.message().find("0.1x00"), std::string::npos) << e.what();
  }
}

TEST(PlaybackRead, BadSonarAndStatusAreNamed) {
  test::TempDir tmp;
  writePlaybackRun(tmp.path(), handMade(), grid().env, "");
  replaceInFile(tmp.path() / "trajectory.csv", ";0.623;", ";0.623;;");
  try {
    readPlaybackRun(tmp.path());
    FAIL() << "accepted 17 sonar values";
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "sonar_m");
  }
  writePlaybackRun(tmp.path(), handMade(), grid().env, "");
  replaceInFile(tmp.path() / "trajectory.csv", "too-few-matches", "tired");
  try {
    readPlaybackRun(tmp.path());
    FAIL() << "accepted an unknown status";
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "status");
  }
}

TEST(PlaybackRead, JsonErrorsNameTheKey) {
  test::TempDir tmp;
  writePlaybackRun(tmp.path(), handMade(), grid().env, "");
  const std::string good = test::readText(tmp.path() / "run.json");
  replaceInFile(tmp.path() / "run.json", "\"path_length_m\": 4.123456789", "\"path_length_m\": \"long\"");
  try {
    readPlaybackRun(tmp.path());
    FAIL() << "accepted a string length";
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.file(), tmp.path() / "run.json");
    EXPECT_EQ(e.field(), "path_length_m");
    EXPECT_GT(e.line(), 1);
  }
  test::writeText(tmp.path() / "run.json", good);
  replaceInFile(tmp.path() / "run.json", "\"steps\": 2", "\"steps\": 5");
  EXPECT_THROW(readPlaybackRun(tmp.path()), DatasetError);
  test::writeText(tmp.path() / "run.json", good);
  replaceInFile(tmp.path() / "run.json", "\"final\": {", "\"final\": {,");
  try {
    readPlaybackRun(tmp.path());
    FAIL() << "accepted a syntax error";
  } catch (const DatasetError& e) {
    EXPECT_NE(e.message().find("JSON"), std::string::npos);
    EXPECT_EQ(e.line(), 1 + static_cast<int>(std::count(good.begin(), good.begin() + good.find("\"final\""), '\n')));
  }
}

// run.json from before reached_home / reach_radius_m: still read, reached from the error and
// the options' radius (else the default); a reached_home against the numbers is refused.
TEST(PlaybackRead, RunsWithoutReachKeysAndContradictionsAreHandled) {
  test::TempDir tmp;
  writePlaybackRun(tmp.path(), handMade(), grid().env, R"({"reach_radius":0.05})");
  const std::string good = test::readText(tmp.path() / "run.json");
  replaceInFile(tmp.path() / "run.json", "\"reached_home\": true,", "");
  replaceInFile(tmp.path() / "run.json", "\"reach_radius_m\": 0.3,", "");
  const PlaybackRun old = readPlaybackRun(tmp.path());
  EXPECT_DOUBLE_EQ(old.reach_radius, 0.05);  // the options' radius
  EXPECT_FALSE(old.reached);                 // 0.11 m from home
  test::writeText(tmp.path() / "run.json", good);
  replaceInFile(tmp.path() / "run.json", "\"reach_radius_m\": 0.3,", "\"reach_radius_m\": 0.1,");
  try {
    readPlaybackRun(tmp.path());
    FAIL() << "accepted reached_home true at 0.11 m with a 0.1 m radius";
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.field(), "reached_home");
    EXPECT_NE(e.message().find("contradicts"), std::string::npos) << e.message();
  }
}

TEST(PlaybackRead, MissingFilesAreNamed) {
  test::TempDir tmp;
  writePlaybackRun(tmp.path(), handMade(), grid().env, "");
  std::filesystem::remove(tmp.path() / "run.json");
  try {
    readPlaybackRun(tmp.path());
    FAIL() << "no run.json accepted";
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.file(), tmp.path() / "run.json");
    EXPECT_NE(std::string(e.what()).find("run.json"), std::string::npos);
  }
  EXPECT_THROW(readPlaybackOptionsJson(tmp.path()), DatasetError);
  writePlaybackRun(tmp.path(), handMade(), grid().env, "");
  std::filesystem::remove(tmp.path() / "trajectory.csv");
  try {
    readPlaybackRun(tmp.path());
    FAIL() << "no trajectory.csv accepted";
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.file(), tmp.path() / "trajectory.csv");
  }
  // A missing column is named too.
  writePlaybackRun(tmp.path(), handMade(), grid().env, "");
  replaceInFile(tmp.path() / "trajectory.csv", ",travel_deg,", ",travel,");
  try {
    readPlaybackRun(tmp.path());
    FAIL() << "renamed column accepted";
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.field(), "travel_deg");
  }
}

}  // namespace
}  // namespace hl
