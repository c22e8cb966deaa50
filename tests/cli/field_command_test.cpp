// hominglab-cli field on the bundled grid samples: the files it writes, the table and JSON,
// plots, shards, resuming an interrupted run from its journal, and exit codes for bad input.
// One feature cache (in a temporary folder) serves the whole program.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <regex>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli_runner.h"
#include "eval/field_report.h"
#include "testing.h"

namespace hl {
namespace {

namespace fs = std::filesystem;

using Result = test::CliResult;

class FieldCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { cache_dir_ = new test::TempDir(); }
  static void TearDownTestSuite() { delete cache_dir_; }

  // Runs the command with the program's cache; `cancel` may interrupt it.
  static Result cli(std::vector<std::string> args, const CancelFlag* cancel = nullptr) {
    args.insert(args.begin(), "field");
    args.push_back("--cache");
    args.push_back((cache_dir_->path() / "features.sqlite").string());
    return test::runCli(std::move(args), cancel);
  }
  static std::string lab() { return (test::sourceRoot() / "datasets/lab-stereo").string(); }
  static std::string room() { return (test::sourceRoot() / "datasets/room-panorama").string(); }

  test::TempDir tmp_;
  static inline test::TempDir* cache_dir_ = nullptr;
};

std::vector<FieldRow> readRows(const fs::path& p) { return parseFieldRowsCsv(test::readText(p), p.string()); }

// The rows as CSV without the measured times, which differ between runs.
std::string withoutTimes(std::vector<FieldRow> rows) {
  std::stable_sort(rows.begin(), rows.end(), [](const FieldRow& a, const FieldRow& b) { return a.pair < b.pair; });
  for (auto& r : rows) r.method_seconds = r.match_seconds = 0;
  return fieldRowsCsv(rows);
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

TEST_F(FieldCommand, WritesCsvJsonAndPlotsPerHomeAndMethod) {
  const fs::path out = tmp_.path() / "res" / "lab.csv", plot = tmp_.path() / "plots" / "q.svg";
  const auto r = cli(
      {lab(), "--home", "home", "--method", "hsv,rigid", "--out", out.string(), "--plot", plot.string(), "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // --quiet
  const auto rows = readRows(out);
  EXPECT_EQ(rows.size(), 8u * 2u);  // 9 cells, one of them at home's position
  const auto j = nlohmann::json::parse(test::readText(tmp_.path() / "res" / "lab.json"));
  ASSERT_EQ(j["summaries"].size(), 2u);
  EXPECT_EQ(j["summaries"][1]["method"], "rigid");
  EXPECT_LT(j["summaries"][1]["aae_mean_deg"].get<double>(), 0.1);  // measured (eval_field_test): 0.07
  EXPECT_EQ(j["options"]["homes"], nlohmann::json::array({"home"}));
  EXPECT_EQ(j["options"]["view"], "strip");
  EXPECT_FALSE(j["options"].contains("shard"));
  EXPECT_EQ(j["options"]["return_ratio"]["step_m"], 1.0);  // the grid spacing
  for (const std::string m : {"hsv", "rigid"}) {
    const fs::path svg = tmp_.path() / "plots" / ("q-home-" + m + ".svg");
    ASSERT_TRUE(fs::exists(svg)) << svg;
    EXPECT_EQ(count(test::readText(svg), "<polygon"), 8u);  // one arrow per cell
    const cv::Mat png = cv::imread((tmp_.path() / "plots" / ("q-home-" + m + ".png")).string());
    EXPECT_FALSE(png.empty());
  }
  EXPECT_FALSE(fs::exists(out.string() + ".journal"));  // removed once the outputs are written
  // The table on stdout.
  EXPECT_NE(r.out.find("return_ratio"), std::string::npos);
  EXPECT_NE(r.out.find("rigid"), std::string::npos);
  EXPECT_NE(r.out.find("wrote"), std::string::npos);
}

TEST_F(FieldCommand, RoomPanoramaOneHomeOneMethodJson) {
  const fs::path out = tmp_.path() / "room.csv", plot = tmp_.path() / "room.svg";
  const auto r = cli({room(), "--home", "g_4_8", "--method", "argyros", "--out", out.string(), "--plot", plot.string(),
                      "--threads", "2", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("features extracted"), std::string::npos) << r.err;  // progress and cache use
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j, nlohmann::json::parse(test::readText(tmp_.path() / "room.json")));
  ASSERT_EQ(j["summaries"].size(), 1u);
  const auto& s = j["summaries"][0];
  EXPECT_EQ(s["cells"], 169);
  // Measured (eval_field_test, the same field): AAE 5.13 deg, return ratio 1.
  EXPECT_LT(s["aae_mean_deg"].get<double>(), 5.65);
  EXPECT_EQ(s["return_ratio"].get<double>(), 1.0);
  const auto rows = readRows(out);
  ASSERT_EQ(rows.size(), 169u);
  const size_t with_direction =
      static_cast<size_t>(std::count_if(rows.begin(), rows.end(), [](const FieldRow& f) { return f.direction; }));
  // One plot with exactly the given names.
  EXPECT_EQ(count(test::readText(plot), "<polygon"), with_direction);
  EXPECT_NE(test::readText(plot).find("argyros, home g_4_8"), std::string::npos);
  EXPECT_FALSE(cv::imread((tmp_.path() / "room.png").string()).empty());
}

TEST_F(FieldCommand, ShardsHoldTheWholeRunBetweenThem) {
  const std::vector<std::string> base = {lab(), "--home", "home,g_0_0", "--method", "hsv,rigid", "--quiet"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const fs::path full = tmp_.path() / "full.csv", s1 = tmp_.path() / "s1.csv", s2 = tmp_.path() / "s2.csv";
  ASSERT_EQ(cli(with({"--out", full.string()})).code, 0);
  const auto r1 = cli(with({"--out", s1.string(), "--shard", "1/2"}));
  ASSERT_EQ(r1.code, 0) << r1.err;
  EXPECT_NE(r1.out.find("merge"), std::string::npos);  // says how to get the summaries
  ASSERT_EQ(cli(with({"--out", s2.string(), "--shard", "2/2"})).code, 0);
  const auto a = readRows(s1), b = readRows(s2);
  EXPECT_EQ(a.size(), b.size());
  for (const auto& r : a) EXPECT_EQ(r.pair % 2, 0);
  std::vector<FieldRow> joined = b;  // any order
  joined.insert(joined.end(), a.begin(), a.end());
  EXPECT_EQ(withoutTimes(joined), withoutTimes(readRows(full)));
  // The shards' JSON: which shard, the run's fingerprint (the same for all), no summaries.
  const auto jf = nlohmann::json::parse(test::readText(tmp_.path() / "full.json"));
  const auto j1 = nlohmann::json::parse(test::readText(tmp_.path() / "s1.json"));
  const auto j2 = nlohmann::json::parse(test::readText(tmp_.path() / "s2.json"));
  EXPECT_EQ(j1["options"]["shard"], "1/2");
  EXPECT_EQ(j2["options"]["shard"], "2/2");
  EXPECT_EQ(j1["options"]["fingerprint"], jf["options"]["fingerprint"]);
  EXPECT_EQ(j2["options"]["fingerprint"], jf["options"]["fingerprint"]);
  EXPECT_TRUE(j1["summaries"].empty());
  EXPECT_EQ(jf["summaries"].size(), 4u);
  // Plots need every row.
  const auto p = cli(with({"--out", s1.string(), "--shard", "1/2", "--plot", (tmp_.path() / "p.svg").string()}));
  EXPECT_EQ(p.code, 2);
  EXPECT_NE(p.err.find("--plot"), std::string::npos) << p.err;
}

// Lines "unit ..." in a journal: its finished pairs.
size_t journalledUnits(const fs::path& p) {
  if (!fs::exists(p)) return 0;
  const std::string text = "\n" + test::readText(p);
  return count(text, "\nunit ");
}

TEST_F(FieldCommand, InterruptedRunResumesWhereItStopped) {
  const fs::path out = tmp_.path() / "f.csv", journal = tmp_.path() / "f.csv.journal";
  const std::vector<std::string> args = {room(),      "--home", "g_4_8", "--method",  "argyros,alv",
                                         "--threads", "1",      "--out", out.string()};
  // "Ctrl-C" once three pairs are journalled.
  CancelFlag stop{false};
  std::atomic<bool> running{true};
  std::thread watcher([&] {
    while (running && journalledUnits(journal) < 3) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    stop = true;
  });
  const auto first = cli(args, &stop);
  running = false;
  watcher.join();
  ASSERT_EQ(first.code, 130) << first.err;
  EXPECT_NE(first.err.find("rerun the same command to resume"), std::string::npos) << first.err;
  EXPECT_FALSE(fs::exists(out));  // no results from an interrupted run
  const size_t done = journalledUnits(journal);
  ASSERT_GE(done, 3u);
  ASSERT_LT(done, 169u);

  // Other options: refused, naming the journal.
  std::vector<std::string> other = args;
  other[4] = "argyros";
  const auto refused = cli(other);
  EXPECT_NE(refused.code, 0);
  EXPECT_NE(refused.err.find("delete it"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("f.csv.journal"), std::string::npos) << refused.err;
  EXPECT_EQ(journalledUnits(journal), done);  // left as it was

  const auto second = cli(args);
  ASSERT_EQ(second.code, 0) << second.err;
  EXPECT_NE(second.err.find("resuming, " + std::to_string(done) + " pairs already done"), std::string::npos)
      << second.err;
  EXPECT_FALSE(fs::exists(journal));
  // The resumed result is the uninterrupted one.
  const fs::path fresh = tmp_.path() / "fresh.csv";
  std::vector<std::string> again = args;
  again.back() = fresh.string();
  ASSERT_EQ(cli(again).code, 0);
  EXPECT_EQ(withoutTimes(readRows(out)), withoutTimes(readRows(fresh)));
  EXPECT_EQ(readRows(out).size(), 169u * 2u);
}

TEST_F(FieldCommand, RestartDiscardsTheJournal) {
  const fs::path out = tmp_.path() / "f.csv";
  test::writeText(out.string() + ".journal", "hominglab-journal 1 0000000000000000\n");  // another run's
  const std::vector<std::string> args = {lab(), "--home", "home", "--method", "rigid", "--out", out.string()};
  EXPECT_NE(cli(args).code, 0);
  std::vector<std::string> restart = args;
  restart.push_back("--restart");
  const auto r = cli(restart);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("resuming"), std::string::npos);
  EXPECT_EQ(readRows(out).size(), 8u);
}

TEST_F(FieldCommand, BadInputExitsWithTwoNamingTheOption) {
  const std::string out = (tmp_.path() / "x.csv").string();
  auto run = [&](std::vector<std::string> a) {
    a.push_back("--out");
    a.push_back(out);
    return cli(a);
  };
  auto r = run({lab(), "--home", "nowhere", "--method", "rigid"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--home"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nowhere"), std::string::npos) << r.err;
  r = run({lab(), "--home", "home", "--method", "teleport"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("teleport"), std::string::npos) << r.err;
  for (const std::string shard : {"3/2", "0/2", "x", "1/"}) {
    r = run({lab(), "--home", "home", "--method", "rigid", "--shard", shard});
    EXPECT_EQ(r.code, 2) << shard;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
  }
  r = cli({lab(), "--home", "home", "--out", (tmp_.path() / "x.json").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  r = run({lab(), "--home", "home", "--plot", (tmp_.path() / "x.png").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--plot"), std::string::npos) << r.err;
  r = run({lab(), "--method", "rigid"});  // --home is required
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--home"), std::string::npos) << r.err;

  // A dataset without a grid layout: lab-stereo's files with the layout taken out.
  const fs::path nogrid = tmp_.path() / "nogrid";
  fs::copy(lab(), nogrid);
  const std::string yaml = test::readText(nogrid / "dataset.yaml");
  test::writeText(nogrid / "dataset.yaml", std::regex_replace(yaml, std::regex("layout:\\n(  .*\\n)+"), ""));
  r = run({nogrid.string(), "--home", "home", "--method", "rigid"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no grid layout"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("snapshots.csv"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(FieldCommand, HelpDescribesTheOutputs) {
  const auto r = cli({"--help"});
  EXPECT_EQ(r.code, 0);
  for (const std::string s : {"--home", "--out", "field.csv", "--plot", "--shard", "--threads", "journal", "--rr-step"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

}  // namespace
}  // namespace hl
