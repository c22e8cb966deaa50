#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "cli_runner.h"
#include "dataset/load.h"
#include "dataset_fixtures.h"
#include "testing.h"

namespace hl {
namespace {

namespace fs = std::filesystem;

using Result = test::CliResult;
Result cli(std::vector<std::string> args, const CancelFlag* cancel = nullptr) {
  return test::runCli(std::move(args), cancel);
}

// Names of the files that differ between two folders (or exist in one only).
std::vector<std::string> differingFiles(const fs::path& a, const fs::path& b) {
  std::set<std::string> names;
  for (const auto& d : {a, b})
    for (const auto& e : fs::directory_iterator(d)) names.insert(e.path().filename().string());
  std::vector<std::string> out;
  for (const auto& n : names)
    if (!fs::exists(a / n) || !fs::exists(b / n) || test::readText(a / n) != test::readText(b / n)) out.push_back(n);
  return out;
}

TEST(Cli, HelpAndUnknownCommand) {
  auto r = cli({"--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("simulate"), std::string::npos);
  EXPECT_NE(r.out.find("exit codes"), std::string::npos);
  r = cli({"frobnicate"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown command"), std::string::npos);
  EXPECT_EQ(cli({}).code, 2);
  r = cli({"info", "--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--quick"), std::string::npos);
}

TEST(Cli, InfoDescribesAndValidates) {
  test::TempDir tmp;
  const auto dir = test::writeSmallDataset(tmp.path());
  const auto r = cli({"info", dir.string(), "--table"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("dataset   small"), std::string::npos);
  EXPECT_NE(r.out.find("stereo-strip"), std::string::npos);
  EXPECT_NE(r.out.find("set home"), std::string::npos);
  EXPECT_NE(r.out.find("valid     "), std::string::npos);
  EXPECT_NE(r.out.find("route-a"), std::string::npos);  // the table
}

TEST(Cli, InfoExitsTwoWithReasonsOnBadInput) {
  test::TempDir tmp;
  const auto dir = test::writeSmallDataset(tmp.path());
  // A corrupt image is found only by decoding: info lists it and exits 2.
  std::string png = test::readText(dir / "s1_cam.png");
  for (size_t i = 40; i < png.size() - 20; ++i) png[i] = static_cast<char>(png[i] ^ 0x33);
  test::writeText(dir / "s1_cam.png", png);
  auto r = cli({"info", dir.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("s1_cam.png"), std::string::npos) << r.out;
  // A metadata error stops loading: exit 2 with file and line.
  test::writeText(dir / "snapshots.csv", "id,set\n");
  r = cli({"info", dir.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("snapshots.csv"), std::string::npos) << r.err;
  EXPECT_EQ(cli({"info", (tmp.path() / "absent").string()}).code, 2);
  EXPECT_EQ(cli({"info"}).code, 2);  // usage
}

// Dataset::warnings: info lists them in its summary, every other command repeats them on stderr
// (the run goes on: a real recording may do this).
TEST(Cli, WarningsAreShownByInfoAndRepeatedByTheOtherCommands) {
  test::TempDir tmp;
  const auto dir = tmp.path() / "lab";
  fs::copy(test::sourceRoot() / "datasets" / "lab-stereo", dir, fs::copy_options::recursive);
  std::string csv = test::readText(dir / "snapshots.csv");
  const auto row = csv.find("\ng_2_0,");
  ASSERT_NE(row, std::string::npos);
  const auto x = csv.find(",1,", row);  // g_2_0 stands at x = 1 m, its cell's position
  ASSERT_NE(x, std::string::npos);
  test::writeText(dir / "snapshots.csv", csv.replace(x, 3, ",1.8,"));
  auto r = cli({"info", "--quick", dir.string()});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("warnings  1\n  " + (dir / "snapshots.csv").string() +
                       ": 1 snapshot(s) lie more than half a grid spacing"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("'g_2_0' (line 6): cell (2, 0) is at (1, -1) m, its pose at (1.8, -1) m"), std::string::npos);
  r = cli({"home", dir.string(), "--home", "home", "--current", "g_0_0", "--method", "alv"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.rfind("warning: " + (dir / "snapshots.csv").string() + ": 1 snapshot(s) lie", 0), 0u) << r.err;
  r = cli({"info", "--quick", (test::sourceRoot() / "datasets" / "lab-stereo").string()});
  EXPECT_EQ(r.out.find("warnings"), std::string::npos) << r.out;  // the sample itself is consistent
}

// Every --threads refuses -1 the same way with a short message (simulate accepted -1 while
// extract refused it; range messages printed 300-digit limits), before any work.
TEST(Cli, ThreadCountsAreCheckedAlikeWithShortMessages) {
  const std::string ds = (test::sourceRoot() / "datasets" / "lab-stereo").string();
  test::TempDir tmp;
  const std::vector<std::vector<std::string>> runs = {
      {"simulate", (tmp.path() / "out").string()},
      {"extract", ds},
      {"experiment", "rhsv-tilt", "--out", (tmp.path() / "exp").string()},
      {"field", ds, "--home", "home", "--out", (tmp.path() / "f.csv").string()},
      {"playback", ds, "--home", "home", "--start", "g_0_0", "--out", (tmp.path() / "run").string()}};
  for (auto args : runs) {
    for (const std::string bad : {"-1", "99999999999999999999"}) {
      auto a = args;
      a.insert(a.end(), {"--threads", bad});
      const auto r = cli(a);
      EXPECT_EQ(r.code, 2) << args[0] << " --threads " << bad << ": " << r.err;
      EXPECT_NE(r.err.find("--threads"), std::string::npos) << r.err;
      EXPECT_LT(r.err.size(), 200u) << r.err;
    }
  }
  EXPECT_FALSE(fs::exists(tmp.path() / "out"));
  EXPECT_FALSE(fs::exists(tmp.path() / "f.csv"));
}

// bench field prints every floor, stage and whole-field time with its ratio (what it measures
// is speed, so only the form and the signs are checked here).
TEST(Cli, BenchFieldTimesEachStageAgainstItsFloor) {
  const auto r = cli({"bench", "field", (test::sourceRoot() / "datasets" / "lab-stereo").string(), "--home", "home",
                      "--method", "alv", "--threads", "2"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* line : {"decode every view", "cv::SIFT::detectAndCompute per view",
                           "BFMatcher::knnMatch (k = 2) per pair", "the script's floor", "extractFeatures per view",
                           "matchFeatures per pair", "field --no-cache", "field, empty cache", "field, warm cache"}) {
    const auto at = r.out.find(line);
    ASSERT_NE(at, std::string::npos) << line << " missing from:\n" << r.out;
    const auto ratio = r.out.find("ratio ", at);
    ASSERT_NE(ratio, std::string::npos);
    EXPECT_GT(std::stod(r.out.substr(ratio + 6)), 0.0) << line;
  }
  EXPECT_NE(r.out.find("8 pairs"), std::string::npos) << r.out;
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path()))  // its cache folder is gone
    EXPECT_EQ(e.path().filename().string().rfind("hominglab-bench-field-", 0), std::string::npos) << e.path();
  EXPECT_EQ(cli({"bench", "field", "--home", "home"}).code, 2);  // no dataset
  const auto unknown =
      cli({"bench", "field", (test::sourceRoot() / "datasets" / "lab-stereo").string(), "--home", "nowhere"});
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("nowhere"), std::string::npos) << unknown.err;
}

TEST(Cli, SimulateWritesAValidDatasetDeterministically) {
  test::TempDir tmp;
  const std::vector<std::string> base = {"simulate",
                                         "--world",
                                         "lab",
                                         "--grid",
                                         "2x1",
                                         "--spacing",
                                         "0.5",
                                         "--views",
                                         "strip,pano,rgbd,omni",
                                         "--strip-size",
                                         "40x30",
                                         "--pano-size",
                                         "90x20",
                                         "--rgbd-size",
                                         "32x24",
                                         "--omni-size",
                                         "48",
                                         "--home",
                                         "0,0,0",
                                         "--home",
                                         "rolled=0,0,0,20,0",
                                         "--imu-noise",
                                         "0.5",
                                         "--quiet",
                                         "--name",
                                         "t"};
  auto a = base, b = base;
  a.insert(a.end(), {"--out", (tmp.path() / "a").string(), "--threads", "1"});
  b.insert(b.end(), {"--out", (tmp.path() / "b").string(), "--threads", "2"});
  auto r = cli(a);
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(cli(b).code, 0);
  // Same seed, same bytes, at any thread count.
  EXPECT_EQ(differingFiles(tmp.path() / "a", tmp.path() / "b"), std::vector<std::string>{});

  const Dataset ds = loadDataset(tmp.path() / "a");
  ASSERT_EQ(ds.snapshots.size(), 4u);
  EXPECT_EQ(ds.views.size(), 4u);
  EXPECT_TRUE(validateDataset(ds).ok());
  const Snapshot* rolled = ds.find("rolled");
  ASSERT_NE(rolled, nullptr);
  EXPECT_EQ(rolled->set, "home");
  EXPECT_NEAR(rolled->ground_truth->tilt.roll, 20.0 * 3.14159265358979 / 180, 1e-9);
  EXPECT_TRUE(rolled->sonar.has_value());
  ASSERT_TRUE(ds.grid);
  EXPECT_EQ(ds.grid->nx, 2);
  EXPECT_EQ(cli({"info", (tmp.path() / "a").string()}).code, 0);
  // Existing output is refused without --force.
  r = cli(a);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("already exists"), std::string::npos);
}

TEST(Cli, SimulateRejectsBadOptions) {
  test::TempDir tmp;
  const auto out = (tmp.path() / "x").string();
  EXPECT_EQ(cli({"simulate", "--world", "moon", "--pose", "0,0,0", "--out", out}).code, 2);
  EXPECT_EQ(cli({"simulate", "--pose", "0,zero,0", "--out", out}).code, 2);
  EXPECT_EQ(cli({"simulate", "--grid", "3by3", "--out", out}).code, 2);
  EXPECT_EQ(cli({"simulate", "--views", "lidar", "--pose", "0,0,0", "--out", out}).code, 2);
  EXPECT_EQ(cli({"simulate", "--world", "lab", "--out", out}).code, 2);  // nothing to render
  EXPECT_EQ(cli({"simulate", "--pose", "0,0,0"}).code, 2);               // --out missing
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, SimulateCancelledLeavesNothing) {
  test::TempDir tmp;
  CancelFlag cancel{true};
  const auto out = tmp.path() / "c";
  const auto r =
      cli({"simulate", "--pose", "0,0,0", "--views", "pano", "--pano-size", "36x8", "--out", out.string()}, &cancel);
  EXPECT_EQ(r.code, 130);
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(tmp.path())) ADD_FAILURE() << "left behind: " << e.path();
}

}  // namespace
}  // namespace hl
