// hominglab-cli route: perfect memory on BoB's route sample (leave one out, rotated queries,
// JSON and files), a closed-loop run in a synthetic world, and the usage errors.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "testing.h"

namespace hl {
namespace {

using Result = test::CliResult;
Result cli(std::vector<std::string> args) {
  args.insert(args.begin(), "route");
  return test::runCli(std::move(args));
}

TEST(RouteCommand, PerfectMemoryOnTheBobRouteLeavesEachSnapshotOut) {
  HL_REQUIRE_SHARED(dir, "bob-example_route");
  const Result r = cli({dir.string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["route"], "bob-example_route");
  EXPECT_EQ(j["queries"], "leave-one-out");
  ASSERT_EQ(j["results"].size(), 3u);
  for (const auto& q : j["results"]) {
    EXPECT_NE(q["query"], q["match"]);  // never itself
    EXPECT_LT(std::abs(q["heading_error_deg"].get<double>()), 2.0) << q;
    EXPECT_LT(q["match_distance_m"].get<double>(), 0.02) << q;  // a neighbour, 1 cm away
  }
  // Turned queries: the database's shared heading is no help, the visual compass still is.
  const Result turned = cli({dir.string(), "--json", "--rotate-queries", "--seed", "3"});
  ASSERT_EQ(turned.code, 0) << turned.err;
  const auto t = nlohmann::json::parse(turned.out);
  int rotated = 0;
  for (const auto& q : t["results"]) {
    rotated += std::abs(q["rotation_deg"].get<double>()) > 1 ? 1 : 0;
    EXPECT_LT(std::abs(q["heading_error_deg"].get<double>()), 2.0) << q;
  }
  EXPECT_GE(rotated, 2);
}

TEST(RouteCommand, WritesRecallFilesAndRefusesAnOutputInsideTheDataset) {
  HL_REQUIRE_SHARED(dir, "bob-example_route");
  test::TempDir tmp;
  const Result r = cli({dir.string(), "--out", (tmp.path() / "recall").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("mean |heading error|"), std::string::npos) << r.out;
  const std::string csv = test::readText(tmp.path() / "recall" / "recall.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "query,match,rotation_deg,true_heading_deg,estimated_heading_deg,heading_error_deg,match_distance_m,"
            "difference,rotational_catchment_deg");
  EXPECT_TRUE(std::filesystem::exists(tmp.path() / "recall" / "recall.json"));
  EXPECT_EQ(cli({dir.string(), "--out", (dir / "out").string()}).code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(RouteCommand, ClosedLoopInAWorldWritesTheRun) {
  test::TempDir tmp;
  const auto out = tmp.path() / "run";
  const Result r = cli({"--world", "field", "--waypoints", "-2,-2;1,-2", "--start", "-2,-1.85,-30", "--view-size",
                        "180x40", "--threads", "2", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("end-reached"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(test::readText(out / "run.json"));
  EXPECT_TRUE(j["reached_end"].get<bool>());
  EXPECT_EQ(j["route"].size(), 16u);  // 3 m every 0.2 m, end included
  EXPECT_EQ(j["options"]["all"]["route"]["spacing_m"], 0.2);
  EXPECT_EQ(j["options"]["all"]["ridf"]["metric"], "rms");
  const std::string csv = test::readText(out / "route.csv");
  EXPECT_EQ(
      csv.substr(0, csv.find('\n')),
      "step,x_m,y_m,heading_deg,snapshot,heading_change_deg,difference,route_distance_m,along_m,collided,memory_ms");
  EXPECT_NE(test::readText(out / "track.svg").find("stroke-dasharray"), std::string::npos);  // the route
}

TEST(RouteCommand, UsageErrorsNameTheFlag) {
  const std::string grid = (test::sourceRoot() / "datasets/room-panorama").string();
  const std::string strips = (test::sourceRoot() / "datasets/lab-stereo").string();
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{}, "--world or DATASET"},
      {{grid}, "no route set"},
      {{grid, "--route", "nothing"}, "no snapshot in set 'nothing'"},
      {{strips, "--route", "current"}, "panorama"},
      {{grid, "--waypoints", "0,0;1,1"}, "apply to --world only"},
      {{"--world", "field", "--out", "/tmp/x"}, "--waypoints"},
      {{"--world", "field", "--waypoints", "0,0;1,1"}, "--out"},
      {{"--world", "field", "--waypoints", "0,0", "--out", "/tmp/x"}, "at least two points"},
      {{"--world", "field", "--waypoints", "0,0;a,1", "--out", "/tmp/x"}, "--waypoints"},
      {{"--world", "field", "--waypoints", "0,0;1,0", "--queries", "q", "--out", "/tmp/x"}, "apply to a DATASET"},
      {{"--world", "field", "--waypoints", "0,0;1,0", "--step-length", "0", "--out", "/tmp/x"}, "--step-length"},
  };
  for (const Case& c : cases) {
    const Result r = cli(c.args);
    EXPECT_EQ(r.code, 2) << c.says << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace hl
