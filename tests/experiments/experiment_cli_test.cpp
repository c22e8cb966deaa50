// hominglab-cli experiment: dispatch by name, the bon-fields files at a small size, the same
// bytes whole, on any thread count, resumed from a journal and merged from shards, bad input
// and cancellation.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "experiments/bearing_only/bearing_only_fields_report.h"
#include "experiments/experiments.h"
#include "testing.h"
#include "util/csv.h"
#include "util/journal.h"

namespace hl {
namespace {

namespace fs = std::filesystem;

using CliRun = test::CliResult;
CliRun cli(std::vector<std::string> args, const CancelFlag* cancel = nullptr) {
  args.insert(args.begin(), "experiment");
  return test::runCli(std::move(args), cancel);
}

const std::vector<std::string> kSmall = {
    "--trials",      "4",         "--predsearch-trials",        "2",         "--grid-step", "1",      "--sweeps",
    "compass,wrong", "--methods", "alv,predsearch-abs,grad-nw", "--threads", "2",           "--quiet"};

TEST(ExperimentCli, ListsAndRejectsNames) {
  const CliRun help = cli({"--help"});
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("bon-fields"), std::string::npos);
  const CliRun missing = cli({});
  EXPECT_EQ(missing.code, 2);
  const CliRun unknown = cli({"no-such-experiment", "--out", "x"});
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("unknown experiment 'no-such-experiment'"), std::string::npos);
  EXPECT_NE(unknown.err.find("bon-fields"), std::string::npos);  // the valid names are listed
  const CliRun options = cli({"bon-fields", "--help"});
  EXPECT_EQ(options.code, 0);
  for (const char* flag : {"--trials", "--seed", "--threads", "--methods", "--out"})
    EXPECT_NE(options.out.find(flag), std::string::npos) << flag;
}

TEST(ExperimentCli, BearingOnlyFieldsWritesCsvJsonAndFigures) {
  test::TempDir tmp;
  const fs::path dir = tmp.path() / "bon";
  std::vector<std::string> args = {"bon-fields", "--out", dir.string()};
  args.insert(args.end(), kSmall.begin(), kSmall.end());
  const CliRun r = cli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote"), std::string::npos);

  const CsvTable csv = parseCsv(test::readText(dir / "bon-fields.csv"), "bon-fields.csv");
  EXPECT_EQ(csv.header, bearingOnlyFieldsCsvColumns());
  ASSERT_EQ(csv.rows.size(), 3u * (7 + 8));  // methods x (compass values + wrong values)
  const int method = csv.column("method"), trials = csv.column("trials"), ideal = csv.column("ideal_mean_deg");
  const int sweep = csv.column("sweep"), pairs = csv.column("pairs"), target = csv.column("target_median_m");
  for (const auto& row : csv.rows) {
    const bool search = row.fields[static_cast<size_t>(method)] == "predsearch-abs";
    EXPECT_EQ(row.fields[static_cast<size_t>(trials)], search ? "2" : "4");
    EXPECT_EQ(row.fields[static_cast<size_t>(pairs)], search ? "1" : "2");
    const double d = csvNumber(csv, row, ideal, "ideal_mean_deg");
    EXPECT_GE(d, 0.0);
    EXPECT_LE(d, 180.0);
    EXPECT_GE(csvNumber(csv, row, target, "target_median_m"), 0.0);
  }
  EXPECT_EQ(csv.rows.front().fields[static_cast<size_t>(sweep)], "compass");
  EXPECT_EQ(csv.rows.back().fields[static_cast<size_t>(sweep)], "wrong");

  const auto json = nlohmann::json::parse(test::readText(dir / "bon-fields.json"));
  EXPECT_EQ(json["experiment"], "bon-fields");
  EXPECT_FALSE(json["version"].get<std::string>().empty());
  EXPECT_EQ(json["seed"], 2002);
  EXPECT_EQ(json["options"]["trials"], 4);
  EXPECT_EQ(json["results"].size(), csv.rows.size());
  EXPECT_TRUE(json["rankings_at_last_value"].contains("wrong"));

  for (const char* svg :
       {"bon-fields-compass.svg", "bon-fields-wrong.svg", "bon-fields-target.svg", "bon-fields-example.svg"}) {
    ASSERT_TRUE(fs::exists(dir / svg)) << svg;
    const std::string text = test::readText(dir / svg);
    EXPECT_EQ(text.rfind("<?xml", 0), 0u) << svg;
    EXPECT_NE(text.find("</svg>"), std::string::npos) << svg;
  }
  EXPECT_NE(test::readText(dir / "bon-fields-compass.svg").find("grad-nw"), std::string::npos);  // legend
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_NE(e.path().filename().string().front(), '.') << "temporary file left: " << e.path();
    ++files;
  }
  EXPECT_EQ(files, 6u);
}

TEST(ExperimentCli, BadOptionsExitTwo) {
  test::TempDir tmp;
  // One folder per case: the CLI opens the journal (named by the options) before the options
  // are read, so a bad run leaves one there, which a run with other options refuses.
  auto bad = [&](const std::string& dir, std::vector<std::string> options) {
    const std::string out = (tmp.path() / dir).string();
    std::vector<std::string> args = {"bon-fields", "--out", out, "--quiet"};
    args.insert(args.end(), options.begin(), options.end());
    const CliRun r = cli(args);
    EXPECT_FALSE(fs::exists(fs::path(out) / "bon-fields.csv")) << dir;  // no results
    return r;
  };
  const CliRun method = bad("method", {"--methods", "alv,hsv"});
  EXPECT_EQ(method.code, 2);
  EXPECT_NE(method.err.find("hsv"), std::string::npos);
  const CliRun trials = bad("trials", {"--trials", "0"});
  EXPECT_EQ(trials.code, 2);
  EXPECT_NE(trials.err.find("--trials"), std::string::npos);
  const CliRun sweep = bad("sweep", {"--sweeps", "tilt"});
  EXPECT_EQ(sweep.code, 2);
  EXPECT_NE(sweep.err.find("tilt"), std::string::npos);
  EXPECT_EQ(cli({"bon-fields", "--trials", "3"}).code, 2);  // --out is required
}

TEST(ExperimentCli, CancelledRunExits130AndWritesNothing) {
  test::TempDir tmp;
  const fs::path dir = tmp.path() / "bon";
  CancelFlag stop{true};
  std::vector<std::string> args = {"bon-fields", "--out", dir.string()};
  args.insert(args.end(), kSmall.begin(), kSmall.end());
  const CliRun r = cli(args, &stop);
  EXPECT_EQ(r.code, 130);
  EXPECT_NE(r.err.find("interrupted"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "bon-fields.csv"));  // no results; finished units would be journalled
}

// Every file of a folder by name (the journal and shard files included, to see leftovers).
std::map<std::string, std::string> folder(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) files[e.path().filename().string()] = test::readText(e.path());
  return files;
}

TEST(ExperimentCli, BearingOnlyFieldsSameFilesWholeResumedAndMergedFromShards) {
  test::TempDir tmp;
  const std::vector<std::string> opts = {
      "--trials", "4",         "--predsearch-trials",        "2",           "--sweeps", "compass", "--grid-step",
      "1",        "--methods", "alv,predsearch-abs,grad-nw", "--no-timings"};
  auto run = [&](const fs::path& dir, std::vector<std::string> extra) {
    std::vector<std::string> args = {"bon-fields", "--out", dir.string()};
    args.insert(args.end(), opts.begin(), opts.end());
    args.insert(args.end(), extra.begin(), extra.end());
    return cli(args);
  };
  const CliRun one = run(tmp.path() / "one", {"--threads", "1", "--quiet"});
  ASSERT_EQ(one.code, 0) << one.err;
  const auto whole = folder(tmp.path() / "one");
  ASSERT_EQ(whole.size(), 5u);  // csv, json, compass, target and example figures; no journal left
  EXPECT_EQ(whole.count("bon-fields.csv"), 1u);
  ASSERT_EQ(run(tmp.path() / "two", {"--threads", "2", "--quiet"}).code, 0);
  EXPECT_EQ(folder(tmp.path() / "two"), whole);

  // Three shards (units 0,3,6 / 1,4 / 2,5 of the 7 compass settings), merged.
  const fs::path shards = tmp.path() / "shards";
  std::vector<std::string> merge = {"merge", "--out", (tmp.path() / "merged").string()};
  for (const char* k : {"1/3", "2/3", "3/3"}) {
    const CliRun s = run(shards, {"--shard", k, "--threads", "2", "--quiet"});
    ASSERT_EQ(s.code, 0) << k << ": " << s.err;
  }
  const auto shard_files = folder(shards);
  ASSERT_EQ(shard_files.size(), 3u);  // the shard files only
  for (const auto& [name, text] : shard_files) merge.push_back((shards / name).string());
  const CliRun merged = test::runCli(merge);
  ASSERT_EQ(merged.code, 0) << merged.err;
  EXPECT_EQ(folder(tmp.path() / "merged"), whole);

  // Resumed: a journal holding shard 1's units (as a killed run leaves it), then the command again.
  const Experiment* e = findExperiment("bon-fields");
  ASSERT_NE(e, nullptr);
  ASSERT_TRUE(e->byUnits());
  ExperimentArgs a = defaultArgs(*e);  // the values the CLI gives
  for (size_t k = 0; k + 1 < opts.size(); k += 2) a.values[opts[k].substr(2)] = opts[k + 1];
  a.values["no-timings"] = "true";
  const fs::path resumed = tmp.path() / "resumed";
  {
    Journal j(resumed / ".bon-fields.journal", e->name + " " + argsJson(a));
    const auto shard1 = nlohmann::json::parse(shard_files.at("bon-fields-shard-1-of-3.json"));
    ASSERT_EQ(shard1["units"].size(), 3u);
    for (const auto& [unit, text] : shard1["units"].items()) j.record(std::stoll(unit), text.get<std::string>());
  }
  const CliRun r = run(resumed, {"--threads", "2"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("resuming, 3 of 7 units already done"), std::string::npos) << r.err;
  EXPECT_EQ(folder(resumed), whole);  // the journal is gone too
}

}  // namespace
}  // namespace hl
