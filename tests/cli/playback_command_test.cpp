// hominglab-cli playback: a short run in a synthetic world and on the bundled grid database,
// its three output files, and the usage errors and interruption.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "util/csv.h"
#include "testing.h"

namespace hl {
namespace {

using Result = test::CliResult;
Result cli(std::vector<std::string> args, const CancelFlag* cancel = nullptr) {
  args.insert(args.begin(), "playback");
  return test::runCli(std::move(args), cancel);
}

std::string roomPanorama() { return (test::sourceRoot() / "datasets/room-panorama").string(); }

TEST(PlaybackCommand, WorldRunWritesTrajectoryJsonAndPlot) {
  test::TempDir tmp;
  const auto dir = tmp.path() / "run";
  const auto r = cli({"--world", "lab", "--home", "0,0,0", "--start", "-0.9,0.1,5", "--method", "hsv", "--preset",
                      "table-4.1", "--max-steps", "3", "--out", dir.string(), "--no-cache"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("final error"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("collisions 0"), std::string::npos) << r.out;
  EXPECT_TRUE(r.out.find(", reached home (") != std::string::npos || r.out.find(", not home (") != std::string::npos)
      << r.out;

  const std::string csv = test::readText(dir / "trajectory.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "step,x_m,y_m,heading_deg,odom_x_m,odom_y_m,odom_heading_deg,source,status,used,matches,direction_deg,"
            "distance_m,relative_distance,heading_change_deg,rotate_deg,drive_m,travel_deg,collided,error_m,extract_ms,"
            "match_ms,track_ms,method_ms,step_ms,sonar_m");
  const CsvTable t = parseCsv(csv, dir / "trajectory.csv");
  const auto j = nlohmann::json::parse(test::readText(dir / "run.json"));
  ASSERT_GE(t.rows.size(), 1u);
  EXPECT_EQ(t.rows.size(), j["steps"].get<size_t>());
  EXPECT_NEAR(csvNumber(t, t.rows[0], 1, "x_m"), -0.9, 1e-9);
  EXPECT_EQ(csvText(t.rows[0], 8), "ok");
  EXPECT_GT(csvNumber(t, t.rows[0], 10, "matches"), 240);  // measured (this command): 259
  // 16 sonar ranges.
  const std::string sonar = csvText(t.rows[0], 25);
  EXPECT_EQ(std::count(sonar.begin(), sonar.end(), ';'), 15);

  EXPECT_EQ(j["method"], "hsv");
  EXPECT_EQ(j["environment"], "world lab (seed 1)");
  // Measured (this command): from 0.906 m to 0.310 m in 2 steps, then the stop rule.
  EXPECT_NEAR(j["start_error_m"].get<double>(), std::hypot(0.9, 0.1), 1e-9);
  EXPECT_LT(j["final_error_m"].get<double>(), 0.35);
  EXPECT_EQ(j["collisions"], 0);
  EXPECT_EQ(j["options"]["world"], "lab");
  EXPECT_EQ(j["options"]["view_size"], "160x120");
  EXPECT_TRUE(j["stop_reason"] == "stop-rule" || j["stop_reason"] == "max-steps") << j["stop_reason"];
  // Whether it got home is ground truth, apart from why it stopped, in the same words as the CLI.
  EXPECT_EQ(j["reached_home"].get<bool>(), j["final_error_m"].get<double>() <= j["reach_radius_m"].get<double>());
  EXPECT_EQ(j["reach_radius_m"], 0.5);
  EXPECT_NE(j["outcome"].get<std::string>().find(j["stop_reason"].get<std::string>()), std::string::npos);
  const std::string svg = test::readText(dir / "track.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
}

TEST(PlaybackCommand, GridDatabaseRunFromASnapshotId) {
  test::TempDir tmp;
  const auto dir = tmp.path() / "grid";
  const auto r = cli({roomPanorama(), "--home", "g_5_8", "--start", "g_1_3", "--method", "alv", "--max-steps", "6",
                      "--json", "--out", dir.string(), "--no-cache"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["environment"], "dataset room-panorama");
  // Measured (this command): from 1.921 m to 0.147 m in 6 steps.
  EXPECT_LT(j["final_error_m"].get<double>(), 0.17);
  const CsvTable t = parseCsv(test::readText(dir / "trajectory.csv"), "trajectory.csv");
  ASSERT_FALSE(t.rows.empty());
  EXPECT_EQ(csvText(t.rows[0], 7), "g_1_3");  // the image shown at the start
  // A start pose between cells works too.
  const auto p = cli({"--dataset", roomPanorama(), "--home", "g_5_8", "--start", "-1.2,-1.4", "--method", "alv",
                      "--max-steps", "2", "--out", (tmp.path() / "pose").string(), "--no-cache"});
  EXPECT_EQ(p.code, 0) << p.err;
}

TEST(PlaybackCommand, UsageErrorsNameTheOption) {
  test::TempDir tmp;
  const std::string out = (tmp.path() / "x").string();
  auto r = cli({"--world", "lab", "--home", "0,0", "--start", "1,abc", "--out", out, "--no-cache"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--start"), std::string::npos) << r.err;
  r = cli({"--world", "lab", "--home", "0,0", "--start", "4.4,0", "--out", out, "--no-cache"});  // in the wall
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--start"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("obstacle"), std::string::npos) << r.err;
  r = cli({"--world", "moon", "--home", "0,0", "--start", "1,0", "--out", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--world"), std::string::npos) << r.err;
  r = cli({"--world", "lab", "--home", "0,0", "--start", "1,0", "--method", "teleport", "--out", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--method"), std::string::npos) << r.err;
  r = cli({roomPanorama(), "--home", "nowhere", "--start", "g_1_3", "--out", out, "--no-cache"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--home"), std::string::npos) << r.err;
  r = cli({roomPanorama(), "--home", "g_5_8", "--start", "g_99", "--out", out, "--no-cache"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--start"), std::string::npos) << r.err;
  r = cli({roomPanorama(), "--home", "g_5_8", "--start", "5,5", "--out", out, "--no-cache"});  // off the grid
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--start"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("outside"), std::string::npos) << r.err;
  r = cli({"--home", "0,0", "--start", "1,0", "--out", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--world"), std::string::npos) << r.err;
  r = cli({"--world", "lab", "--home", "0,0", "--start", "1,0", "--view", "fisheye", "--out", out, "--no-cache"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--view"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(PlaybackCommand, InterruptedRunWritesNothing) {
  test::TempDir tmp;
  const auto dir = tmp.path() / "cancelled";
  CancelFlag cancel{true};
  const auto r =
      cli({"--world", "lab", "--home", "0,0", "--start", "-0.9,0", "--out", dir.string(), "--no-cache"}, &cancel);
  EXPECT_EQ(r.code, 130);
  EXPECT_FALSE(std::filesystem::exists(dir));
}

}  // namespace
}  // namespace hl
