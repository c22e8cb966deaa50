// hominglab-cli experiment: dispatch by name, the bon-fields files at a small size, bad
// input and cancellation.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "dataset/csv.h"
#include "eval/bon_fields_report.h"
#include "testing.h"

namespace hl {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = 0;
  std::string out, err;
};

CliRun cli(std::vector<std::string> args, const CancelFlag* cancel = nullptr) {
  args.insert(args.begin(), {"hominglab-cli", "experiment"});
  std::ostringstream out, err;
  CliRun r;
  r.code = cli::run(args, {out, err, cancel});
  r.out = out.str();
  r.err = err.str();
  return r;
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

TEST(ExperimentCli, BonFieldsWritesCsvJsonAndFigures) {
  test::TempDir tmp;
  const fs::path dir = tmp.path() / "bon";
  std::vector<std::string> args = {"bon-fields", "--out", dir.string()};
  args.insert(args.end(), kSmall.begin(), kSmall.end());
  const CliRun r = cli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote"), std::string::npos);

  const CsvTable csv = parseCsv(test::readText(dir / "bon-fields.csv"), "bon-fields.csv");
  EXPECT_EQ(csv.header, bonFieldsCsvColumns());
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
  const std::string out = (tmp.path() / "x").string();
  const CliRun method = cli({"bon-fields", "--out", out, "--methods", "alv,hsv", "--quiet"});
  EXPECT_EQ(method.code, 2);
  EXPECT_NE(method.err.find("hsv"), std::string::npos);
  const CliRun trials = cli({"bon-fields", "--out", out, "--trials", "0", "--quiet"});
  EXPECT_EQ(trials.code, 2);
  EXPECT_NE(trials.err.find("--trials"), std::string::npos);
  const CliRun sweep = cli({"bon-fields", "--out", out, "--sweeps", "tilt", "--quiet"});
  EXPECT_EQ(sweep.code, 2);
  EXPECT_EQ(cli({"bon-fields", "--trials", "3"}).code, 2);  // --out is required
  EXPECT_FALSE(fs::exists(out));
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
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace hl
