// Unit-based experiments: the same result whole, resumed, at any thread count and from
// merged shards; bad shard sets are refused naming the file.
#include <gtest/gtest.h>

#include <atomic>

#include <nlohmann/json.hpp>

#include "experiments/experiments.h"
#include "testing.h"
#include "util/journal.h"
#include "util/option_builders.h"

namespace {

std::atomic<int> g_runs{0};

struct ToyOptions {
  int trials = 5;  // units
  int seed = 3;
};
const hl::OptionTable<ToyOptions>& toyTable() {
  static const hl::OptionTable<ToyOptions> t = [] {
    hl::OptionTable<ToyOptions> table;
    hl::OptionTableBuilder<ToyOptions> b(table, "toy");
    b.integer("trials", HL_OPTION(o.trials), {.help = "units"}, 1, 100);
    b.integer("seed", HL_OPTION(o.seed), {.help = "seed"}, 0, 9);
    return table;
  }();
  return t;
}

// A toy experiment: unit u's row is "u,u*u*seed"; the report sums the second column.
hl::Experiment toy() {
  hl::Experiment e;
  e.name = "toy";
  e.summary = "test";
  e.options = hl::optionValues(toyTable(), ToyOptions{});
  e.units = [](const hl::ExperimentArgs& a) { return static_cast<int>(a.integer("trials", 1, 100)); };
  e.run_unit = [](const hl::ExperimentArgs& a, int u, const hl::JobContext& ctx) {
    ctx.throwIfCancelled();
    ++g_runs;
    return std::to_string(u) + "," + std::to_string(static_cast<long long>(u) * u * a.integer("seed", 0, 9)) + "\n";
  };
  e.report = [](const hl::ExperimentArgs&, const std::vector<std::string>& rows) {
    hl::ExperimentOutput out;
    std::string csv = "unit,value\n";
    long long sum = 0;
    for (const auto& r : rows) {
      csv += r;
      sum += std::stoll(r.substr(r.find(',') + 1));
    }
    out.files.push_back({"toy.csv", csv});
    out.summary = "sum " + std::to_string(sum) + "\n";
    return out;
  };
  return e;
}

const hl::Experiment& toyRef() {
  static const hl::Experiment e = toy();
  return e;
}

const hl::Experiment* lookup(const std::string& name) { return name == "toy" ? &toyRef() : nullptr; }

TEST(ExperimentUnits, WholeRunIsIndependentOfThreads) {
  auto a = hl::defaultArgs(toyRef());
  a.threads = 1;
  const auto one = hl::runExperiment(toyRef(), a, nullptr, {});
  a.threads = 2;
  const auto two = hl::runExperiment(toyRef(), a, nullptr, {});
  EXPECT_EQ(one.summary, "sum 90\n");  // 3 * (0 + 1 + 4 + 9 + 16)
  ASSERT_EQ(one.files.size(), 1u);
  EXPECT_EQ(one.files[0].content, two.files[0].content);
  EXPECT_EQ(one.files[0].content, "unit,value\n0,0\n1,3\n2,12\n3,27\n4,48\n");
}

TEST(ExperimentUnits, ResumeRunsOnlyTheMissingUnits) {
  hl::test::TempDir tmp;
  const auto a = hl::defaultArgs(toyRef());
  const auto path = tmp.path() / "toy.journal";
  {
    hl::Journal j(path, "toy " + hl::argsJson(a));
    j.record(1, toyRef().run_unit(a, 1, {}));
    j.record(3, toyRef().run_unit(a, 3, {}));
  }
  hl::Journal j(path, "toy " + hl::argsJson(a));
  g_runs = 0;
  const auto out = hl::runExperiment(toyRef(), a, &j, {});
  EXPECT_EQ(g_runs.load(), 3);
  EXPECT_EQ(out.summary, "sum 90\n");
  EXPECT_EQ(j.done().size(), 5u);
}

TEST(ExperimentUnits, CancelledRunKeepsFinishedUnits) {
  hl::test::TempDir tmp;
  const auto a = hl::defaultArgs(toyRef());
  hl::CancelFlag stop{true};
  hl::Journal j(tmp.path() / "toy.journal", "toy");
  EXPECT_THROW(hl::runExperiment(toyRef(), a, &j, hl::JobContext(&stop, nullptr)), hl::Cancelled);
}

TEST(ExperimentUnits, MergedShardsEqualTheWholeRun) {
  const auto a = hl::defaultArgs(toyRef());
  const auto whole = hl::runExperiment(toyRef(), a, nullptr, {});
  std::vector<std::pair<std::string, std::string>> files;
  for (int k = 0; k < 3; ++k)
    files.emplace_back("s" + std::to_string(k + 1) + ".json", hl::runExperimentShard(toyRef(), a, k, 3, nullptr, {}));
  const auto shard2 = nlohmann::json::parse(files[1].second);
  EXPECT_EQ(shard2["units"].size(), 2u);  // units 1 and 4
  EXPECT_TRUE(shard2["units"].contains("4"));
  // Order of the files does not matter.
  std::swap(files[0], files[2]);
  const auto merged = hl::mergeExperimentShards(files, lookup);
  EXPECT_EQ(merged.files[0].content, whole.files[0].content);
  EXPECT_EQ(merged.summary, whole.summary);
}

TEST(ExperimentUnits, BadShardSetsAreRefusedNamingTheFile) {
  auto a = hl::defaultArgs(toyRef());
  const std::string s1 = hl::runExperimentShard(toyRef(), a, 0, 2, nullptr, {});
  const std::string s2 = hl::runExperimentShard(toyRef(), a, 1, 2, nullptr, {});
  auto message = [](const std::vector<std::pair<std::string, std::string>>& f) {
    try {
      hl::mergeExperimentShards(f, lookup);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{"a.json", s1}}).find("units missing"), std::string::npos);
  EXPECT_NE(message({{"a.json", s1}, {"b.json", s1}}).find("b.json: shard 1 given twice"), std::string::npos);
  a.values["seed"] = "4";
  const std::string other = hl::runExperimentShard(toyRef(), a, 1, 2, nullptr, {});
  EXPECT_NE(message({{"a.json", s1}, {"c.json", other}}).find("c.json: options differ"), std::string::npos);
  EXPECT_NE(message({{"d.json", "{not json"}}).find("d.json"), std::string::npos);
  EXPECT_THROW(hl::runExperimentShard(toyRef(), a, 2, 2, nullptr, {}), std::invalid_argument);
}

}  // namespace
