// The commands between images and homing vectors: match, home (one pair and all pairs) and
// the feature-quality sweep of `bench features`.
#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli_runner.h"
#include "feature_quality.h"
#include "homing/registry.h"
#include "testing.h"

namespace hl {
namespace {

using Result = test::CliResult;
Result cli(std::vector<std::string> args) { return test::runCli(std::move(args)); }

std::string lab() { return (test::sourceRoot() / "datasets/lab-stereo").string(); }

TEST(HomeCommand, EveryMethodWithErrorsAgainstTruth) {
  const auto r = cli({"home", lab(), "--home", "home", "--current", "g_0_1", "--method", "all", "--preset", "table-4.1",
                      "--json", "--no-cache"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["methods"].size(), methodNames().size());
  EXPECT_GT(j["matches"]["kept"].get<int>(), 20);
  EXPECT_NEAR(j["truth"]["direction_deg"].get<double>(), 0.0, 1e-9);  // home lies straight ahead (+x)
  EXPECT_NEAR(j["truth"]["distance_m"].get<double>(), 1.0, 1e-9);
  // Errors against the truth measured (cli_homing_test, 362 kept matches, 2026-12-17): direction
  // and heading change in degrees, distance in m, -1 where the method reports none. Margins
  // 0.2 deg, 0.1 deg and 0.02 m, so that a bias of a few tenths of a degree fails.
  struct Measured {
    double direction, heading, distance;
  };
  const std::map<std::string, Measured> measured = {
      {"hsv", {0.746, 0.746, 0.510}},      {"rhsv", {0.746, 0.746, 0.510}},
      {"argyros", {2.185, -1, -1}},        {"goedeme-ransac", {0.218, 0.012, -1}},
      {"goedeme-ekf", {0.218, 0.012, -1}}, {"alv", {0.956, 0, -1}},
      {"predsearch", {1.0, 0, -1}},        {"grad-aw", {0.492, 0, -1}},
      {"grad-nw", {0.303, 0, -1}},         {"grad-kw", {0.489, 0, -1}},
      {"rigid", {0.075, 0.003, 0.0003}},
  };
  for (const auto& m : j["methods"]) {
    const std::string name = m["method"].get<std::string>();
    SCOPED_TRACE(name);
    if (methodInfo(name).whole_image) {  // a stereo strip is no panorama: said, not computed
      EXPECT_EQ(m["status"], "degenerate");
      EXPECT_NE(m["reason"].get<std::string>().find("panorama"), std::string::npos);
      continue;
    }
    EXPECT_GE(m["seconds"].get<double>(), 0.0);
    EXPECT_EQ(m["status"], "ok") << m["reason"];
    ASSERT_TRUE(m.contains("error"));
    ASSERT_TRUE(measured.contains(name)) << "no measured errors for this method";
    const Measured& e = measured.at(name);
    const auto& err = m["error"];
    EXPECT_LT(err["direction_deg"].get<double>(), e.direction + 0.2);
    for (const auto& [key, value, margin] :
         {std::tuple{"heading_change_deg", e.heading, 0.1}, std::tuple{"distance_m", e.distance, 0.02}}) {
      if (value < 0) {
        EXPECT_TRUE(err[key].is_null()) << key;
      } else {
        ASSERT_TRUE(err[key].is_number()) << key;
        EXPECT_LT(err[key].get<double>(), value + margin) << key;
      }
    }
  }
}

TEST(HomeCommand, TableAndAllPairs) {
  auto r = cli({"home", lab(), "--home", "home", "--current", "g_2_2", "--method", "hsv,rigid", "--no-cache"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("err_dir_deg"), std::string::npos);
  EXPECT_NE(r.out.find("rigid"), std::string::npos);
  EXPECT_EQ(r.out.find("goedeme"), std::string::npos);
  test::TempDir tmp;  // each snapshot extracted once, then read from the cache
  r = cli({"home", lab(), "--all-pairs", "--method", "rigid", "--features", "orb", "--json", "--cache",
           (tmp.path() / "c.sqlite").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["pairs"].get<int>(), 11 * 10);
  EXPECT_EQ(j["rows"].size(), 110u);
}

TEST(HomeCommand, BadInputIsExitTwoNamingTheProblem) {
  auto r = cli({"home", lab(), "--home", "nope", "--current", "g_0_1", "--no-cache"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nope"), std::string::npos) << r.err;
  r = cli({"home", lab(), "--home", "home", "--current", "g_0_1", "--method", "hsvv", "--no-cache"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("hsvv"), std::string::npos) << r.err;
  r = cli({"home", lab(), "--home", "home", "--current", "g_0_1", "--preset", "table-9", "--no-cache"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("table-4.1"), std::string::npos) << r.err;
  r = cli({"home", lab(), "--current", "g_0_1", "--no-cache"});
  EXPECT_EQ(r.code, 2);
}

TEST(MethodsCommand, PrintsTheMethodTable) {
  auto r = cli({"methods", "--markdown"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, methodTableMarkdown());
  r = cli({"methods"});
  EXPECT_EQ(r.code, 0) << r.err;
  for (const auto& m : methodTable()) {
    EXPECT_NE(r.out.find(m.name + " "), std::string::npos) << m.name;
    EXPECT_NE(r.out.find(m.citation), std::string::npos) << m.name;
  }
  // Every --method reads the table: a name it lacks is refused before any work, naming the
  // known ones; so is a list that names nothing.
  const std::vector<std::vector<std::string>> unknown = {
      {"home", lab(), "--home", "home", "--current", "g_0_1", "--method", "hsv,sonar-only", "--no-cache"},
      {"field", lab(), "--home", "home", "--method", "hsv,sonar-only", "--no-cache", "--out", "f.csv"}};
  for (const auto& args : unknown) {
    r = cli(args);
    EXPECT_EQ(r.code, 2) << args[0];
    EXPECT_NE(r.err.find("unknown homing method 'sonar-only'"), std::string::npos) << args[0] << ": " << r.err;
    EXPECT_NE(r.err.find("grad-kw"), std::string::npos) << args[0] << ": " << r.err;
  }
  r = cli({"home", lab(), "--home", "home", "--current", "g_0_1", "--method", ",", "--no-cache"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("names no method"), std::string::npos) << r.err;
}

TEST(MatchCommand, WritesJsonAndTheFig2Drawing) {
  test::TempDir tmp;
  const auto json = tmp.path() / "m.json", png = tmp.path() / "m.png";
  const auto r = cli({"match", lab(), "--home", "home", "--current", "g_0_0", "--out", json.string(), "--draw",
                      png.string(), "--no-cache"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("correct by ground truth"), std::string::npos);
  const auto j = nlohmann::json::parse(test::readText(json));
  int kept = 0, graded_ok = 0;
  for (const auto& m : j["matches"]) {
    if (m["status"] != "kept") continue;
    ++kept;
    ASSERT_TRUE(m["home_feature"].contains("bearing_deg"));
    if (m.contains("truth_error_deg") && m["truth_error_deg"].get<double>() < 1.0) ++graded_ok;
  }
  EXPECT_EQ(kept, j["kept"].get<int>());
  EXPECT_GT(graded_ok, kept / 2);
  const cv::Mat img = cv::imread(png.string());
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 800);
  EXPECT_EQ(img.rows, 120 + 8 + 120);  // home above current with a gap
}

// Issue floor: at least 90 % correct upright-SIFT matches on lab pairs 0.5 m apart.
TEST(FeatureQuality, UprightSiftFloorOnLabPairs) {
  cli::QualitySweep s;
  s.extractors = {"sift-upright"};
  s.distances = {0.5};
  s.rolls_deg = {0.0, 20.0};
  s.pairs = 2;
  s.sub_width = 160;
  s.sub_height = 120;
  const auto rows = cli::featureQuality(s);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_GE(rows[0].correct_share, 0.9);
  EXPECT_GE(rows[0].kept, 20.0);
  EXPECT_GE(rows[1].correct_share, 0.7);  // 20 degrees of roll: fewer, still mostly right
  EXPECT_EQ(rows[1].roll_deg, 20.0);
}

}  // namespace
}  // namespace hl
