// The conventions every command follows (README "hominglab-cli"): help COMMAND, --json where a
// command prints results, progress fit for a terminal and for a log, --out where results are
// written, cancellation before anything is written, and manual pages and completion generated
// from the command table.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "cli_runner.h"
#include "commands.h"
#include "testing.h"

namespace hl {
namespace {

namespace fs = std::filesystem;
using test::CliResult;
using test::runCli;

std::string lab() { return (test::sourceRoot() / "datasets" / "lab-stereo").string(); }

// Each test writes its relative paths (m.json, merged/, man/) into a folder of its own.
class Conventions : public ::testing::Test {
 protected:
  void SetUp() override {
    previous_ = fs::current_path();
    fs::current_path(tmp_.path());
  }
  void TearDown() override { fs::current_path(previous_); }

 private:
  test::TempDir tmp_;
  fs::path previous_;
};

// The flags a --help text lists (first word of each option line).
std::set<std::string> flagsOf(const std::string& help) {
  std::set<std::string> flags;
  static const std::regex line("^  (-[-A-Za-z0-9,]*)");
  std::istringstream in(help);
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (!std::regex_search(l, m, line)) continue;
    std::istringstream words(m[1].str());
    for (std::string w; std::getline(words, w, ',');) flags.insert(w);
  }
  return flags;
}

TEST_F(Conventions, HelpCommandIsTheCommandsOwnHelp) {
  for (const auto& c : cli::commandTable()) {
    if (c.name == "help") continue;
    const CliResult a = runCli({"help", c.name}), b = runCli({c.name, "--help"});
    EXPECT_EQ(a.code, 0) << c.name << a.err;
    EXPECT_EQ(cli::stableHelp(a.out), cli::stableHelp(b.out)) << c.name;
    EXPECT_FALSE(a.out.empty()) << c.name;
    for (const auto& child : c.children) {
      const CliResult x = runCli({"help", c.name, child}), y = runCli({c.name, child, "--help"});
      EXPECT_EQ(cli::stableHelp(x.out), cli::stableHelp(y.out)) << c.name << " " << child;
      EXPECT_NE(x.out.find("--"), std::string::npos) << c.name << " " << child;
    }
  }
  EXPECT_EQ(runCli({"help"}).code, 0);
  const CliResult bad = runCli({"help", "frobnicate"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("unknown command 'frobnicate'"), std::string::npos);
}

TEST_F(Conventions, EveryCommandThatPrintsResultsHasJson) {
  const std::vector<std::pair<std::string, std::string>> printing = {
      {"merge", ""},    {"info", ""},    {"match", ""},         {"home", ""},      {"field", ""},
      {"playback", ""}, {"extract", ""}, {"bench", "features"}, {"bench", "field"}};
  for (const auto& [name, child] : printing)
    EXPECT_TRUE(flagsOf(cli::commandHelp(name, child)).count("--json")) << name << " " << child;
  for (const auto& e : cli::commandTable()) {
    if (e.name != "experiment") continue;
    for (const auto& child : e.children) {
      EXPECT_TRUE(flagsOf(cli::commandHelp(e.name, child)).count("--json")) << "experiment " << child;
    }
  }
}

TEST_F(Conventions, JsonOutputsParseAndAgreeWithTheText) {
  const CliResult info = runCli({"info", lab(), "--json", "--table"});
  ASSERT_EQ(info.code, 0) << info.err;
  const auto i = nlohmann::json::parse(info.out);
  EXPECT_EQ(i.at("snapshots"), 11);
  EXPECT_EQ(i.at("valid"), true);
  EXPECT_EQ(i.at("images_checked"), 22);
  EXPECT_EQ(i.at("table").size(), 11u);
  EXPECT_EQ(i.at("grid").at("nx"), 3);

  // One cache for the repeated runs: the second of each pair reads what the first extracted.
  const CliResult match =
      runCli({"match", lab(), "--home", "home", "--current", "g_0_0", "--cache", "c.sqlite", "--json"});
  ASSERT_EQ(match.code, 0) << match.err;
  const auto m = nlohmann::json::parse(match.out);
  int counted = 0;
  for (const auto& [status, n] : m.at("counts").items()) counted += n.get<int>();
  EXPECT_EQ(counted, static_cast<int>(m.at("matches").size()));
  EXPECT_EQ(m.at("counts").at("kept"), m.at("kept"));
  const CliResult text = runCli({"match", lab(), "--home", "home", "--current", "g_0_0", "--cache", "c.sqlite"});
  EXPECT_NE(text.out.find("  kept " + std::to_string(m.at("kept").get<int>()) + "\n"), std::string::npos) << text.out;

  const CliResult extract = runCli({"extract", lab(), "--cache", "c.sqlite", "--quiet", "--digest", "--json"});
  ASSERT_EQ(extract.code, 0) << extract.err;
  const auto x = nlohmann::json::parse(extract.out);
  EXPECT_EQ(x.at("snapshots"), 11);
  EXPECT_GE(x.at("hits").get<int>(), 2);  // at least the two views match extracted above
  EXPECT_EQ(x.at("hits").get<int>() + x.at("misses").get<int>(), 11);
  EXPECT_NE(x.at("cache").get<std::string>().find("c.sqlite"), std::string::npos);
  const CliResult extract_text = runCli({"extract", lab(), "--cache", "c.sqlite", "--quiet", "--digest"});
  EXPECT_NE(extract_text.out.find("digest: " + x.at("digest").get<std::string>()), std::string::npos);

  // bench field on a small grid of small panoramas (it times three whole fields and its floors).
  ASSERT_EQ(runCli({"simulate", "--world", "room-grid", "--grid", "2x2", "--spacing", "0.5", "--views", "pano",
                    "--pano-size", "240x50", "--grey", "--no-depth", "--quiet", "--out", "tiny"})
                .code,
            0);
  const CliResult bench = runCli({"bench", "field", "tiny", "--home", "g_0_0", "--threads", "1", "--json"});
  ASSERT_EQ(bench.code, 0) << bench.err;
  const auto b = nlohmann::json::parse(bench.out);
  EXPECT_EQ(b.at("pairs"), 3);  // the 2 x 2 grid's cells but home's
  ASSERT_EQ(b.at("field").size(), 3u);
  for (const auto& row : b.at("floors")) EXPECT_DOUBLE_EQ(row.at("ratio").get<double>(), 1.0);
}

TEST_F(Conventions, ProgressIsOneRedrawnLineOnATerminalAndPlainLinesInALog) {
  // One cache for the three runs: the first extracts, the others read (the progress is the same).
  const std::vector<std::string> args = {
      "field", lab(),     "--home",   "home",  "--method",
      "alv",   "--cache", "c.sqlite", "--out", (fs::current_path() / "f.csv").string()};
  const CliResult log = runCli(args);
  ASSERT_EQ(log.code, 0) << log.err;
  EXPECT_EQ(log.err.find('\r'), std::string::npos) << log.err;
  const std::regex plain(R"(^field: \d+ % \(.*\), \d+ s elapsed$)");
  int lines = 0;
  std::istringstream in(log.err);
  for (std::string l; std::getline(in, l);)
    if (l.rfind("field: ", 0) == 0 && l.find(" % ") != std::string::npos) {
      ++lines;
      EXPECT_TRUE(std::regex_match(l, plain)) << l;
    }
  EXPECT_GE(lines, 2);   // the start and the end at least
  EXPECT_LE(lines, 11);  // a line per tenth at most

  const CliResult tty = runCli(args, nullptr, true);
  ASSERT_EQ(tty.code, 0) << tty.err;
  EXPECT_NE(tty.err.find("\rfield: 100 %"), std::string::npos) << tty.err;
  EXPECT_NE(tty.err.find("\x1b[K\n"), std::string::npos) << "the redrawn line is ended before the next message";
  EXPECT_EQ(tty.err.find(" elapsed\n"), std::string::npos);
  EXPECT_EQ(
      runCli({"field", lab(), "--home", "home", "--method", "alv", "--cache", "c.sqlite", "--quiet", "--out", "q.csv"})
          .err.find(" % "),
      std::string::npos);
}

TEST_F(Conventions, CommandsThatWriteResultsNeedOut) {
  const CliResult r = runCli({"field", lab(), "--home", "home", "--method", "alv", "--no-cache"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("field.csv"));
  for (const std::string name : {"simulate", "playback", "merge", "man"})
    EXPECT_NE(cli::commandHelp(name).find("--out TEXT REQUIRED"), std::string::npos) << name;
  EXPECT_NE(cli::commandHelp("experiment", "bon-fields").find("--out TEXT REQUIRED"), std::string::npos);
}

TEST_F(Conventions, AnInterruptedMatchOrMergeWritesNothing) {
  const CancelFlag cancelled{true};
  const CliResult m = runCli(
      {"match", lab(), "--home", "home", "--current", "g_0_0", "--no-cache", "--out", "m.json", "--draw", "m.png"},
      &cancelled);
  EXPECT_EQ(m.code, 130) << m.err;
  EXPECT_FALSE(fs::exists("m.json"));
  EXPECT_FALSE(fs::exists("m.png"));

  const CliResult shard = runCli({"field", lab(), "--home", "home", "--method", "alv", "--no-cache", "--quiet",
                                  "--shard", "1/1", "--out", "s.csv"});
  ASSERT_EQ(shard.code, 0) << shard.err;
  const CliResult merged = runCli({"merge", "--dataset", lab(), "--out", "merged", "s.csv"}, &cancelled);
  EXPECT_EQ(merged.code, 130) << merged.err;
  EXPECT_FALSE(fs::exists("merged/field.csv"));
  EXPECT_EQ(runCli({"merge", "--dataset", lab(), "--out", "merged", "s.csv"}).code, 0);
  EXPECT_TRUE(fs::exists("merged/field.csv"));
  // merge --json prints what it wrote as field.json, which field --json prints too.
  const CliResult j = runCli({"merge", "--dataset", lab(), "--out", "merged2", "s.csv", "--json"});
  ASSERT_EQ(j.code, 0) << j.err;
  EXPECT_EQ(j.out, test::readText("merged2/field.json"));
  EXPECT_EQ(nlohmann::json::parse(j.out).at("summaries").size(), 1u);
}

TEST_F(Conventions, ManualPagesAndCompletionCoverEveryCommandAndFlag) {
  const CliResult r = runCli({"man", "--out", "man"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto table = cli::commandTable();
  std::string script = runCli({"completion"}).out;
  for (const auto& c : table) {
    const fs::path page = fs::path("man") / ("hominglab-cli-" + c.name + ".1");
    ASSERT_TRUE(fs::exists(page)) << page;
    const std::string roff = test::readText(page);
    EXPECT_EQ(roff.rfind(".TH ", 0), 0u) << page;
    std::set<std::string> flags = flagsOf(cli::commandHelp(c.name));
    for (const auto& child : c.children) {
      const auto more = flagsOf(cli::commandHelp(c.name, child));
      flags.insert(more.begin(), more.end());
    }
    for (const auto& f : flags) {
      std::string escaped;
      for (char ch : f) escaped += ch == '-' ? std::string("\\-") : std::string(1, ch);
      EXPECT_NE(roff.find(escaped), std::string::npos) << page << " lacks " << f;
      EXPECT_TRUE(std::regex_search(script, std::regex("[ \"]" + f + "[ \"]")))
          << "completion lacks " << f << " of " << c.name;
    }
    EXPECT_NE(script.find("    " + c.name + ")"), std::string::npos) << c.name;
  }
  EXPECT_TRUE(fs::exists("man/hominglab-cli.1"));
  // Reproducible: a second run writes the same bytes (CLI11's own help order is not stable).
  ASSERT_EQ(runCli({"man", "--out", "man2"}).code, 0);
  for (const auto& e : fs::directory_iterator("man"))
    EXPECT_EQ(test::readText(e.path()), test::readText(fs::path("man2") / e.path().filename())) << e.path();
  EXPECT_EQ(runCli({"man"}).code, 2);  // --out is required
}

}  // namespace
}  // namespace hl
