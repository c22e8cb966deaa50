// rhsv-tilt, rhsv-clutter and omni-structure at small size (2 trials, small views, few
// steps): the outputs' structure, the paired design, run-to-run determinism of a unit and
// loose orderings that hold even at this size. Each experiment runs once per program
// (cached) through runExperiment; the tests then read its output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "experiments/experiments.h"
#include "experiments/omni_structure/omni_structure_experiment.h"
#include "experiments/playback/playback_report.h"
#include "experiments/playback/playback_trials.h"
#include "experiments/playback/rhsv_experiments.h"
#include "sim/world.h"
#include "util/csv.h"

namespace hl {
namespace {

constexpr int kTrials = 2;

ExperimentArgs smallArgs(const Experiment& e, const std::string& view_size, int max_steps) {
  ExperimentArgs a = defaultArgs(e);
  a.values["trials"] = std::to_string(kTrials);
  a.values["view-size"] = view_size;
  a.values["max-steps"] = std::to_string(max_steps);
  a.threads = 2;
  return a;
}

ExperimentArgs argsOf(const std::string& name) {
  const Experiment* e = findExperiment(name);
  if (name == "rhsv-tilt") {
    ExperimentArgs a = smallArgs(*e, "128x96", 10);
    a.values["starts"] = "both";  // near-axis and arbitrary starts
    return a;
  }
  if (name == "rhsv-clutter") return smallArgs(*e, "128x96", 16);
  return smallArgs(*e, "360x75", 16);
}

struct Ran {
  ExperimentOutput out;
  std::vector<TrialRow> rows;
  std::string csv;
  nlohmann::json json;
};

const std::string& fileOf(const ExperimentOutput& out, const std::string& name) {
  for (const auto& f : out.files)
    if (f.name == name) return f.content;
  static const std::string kNone;
  ADD_FAILURE() << "no file " << name;
  return kNone;
}

// Runs `name` once per program.
const Ran& ran(const std::string& name) {
  static std::map<std::string, Ran> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  const Experiment* e = findExperiment(name);
  EXPECT_NE(e, nullptr) << name;
  Ran r;
  r.out = runExperiment(*e, argsOf(name), nullptr, {});
  r.csv = fileOf(r.out, name + ".csv");
  const size_t eol = r.csv.find('\n');
  r.rows = parseTrialRows({eol == std::string::npos ? std::string() : r.csv.substr(eol + 1)});
  r.json = nlohmann::json::parse(fileOf(r.out, name + ".json"));
  std::printf("[ measured ] %s at small size:\n%s", name.c_str(), r.out.summary.c_str());
  return cache.emplace(name, std::move(r)).first->second;
}

std::vector<const TrialRow*> rowsOf(const Ran& r, const std::string& condition) {
  std::vector<const TrialRow*> out;
  for (const auto& row : r.rows)
    if (row.condition == condition) out.push_back(&row);
  return out;
}

std::vector<TrialRow> conditionRowsBelow(const std::vector<TrialRow>& rows, int n) {
  std::vector<TrialRow> out;
  for (const auto& r : rows)
    if (r.trial < n) out.push_back(r);
  return out;
}

std::vector<std::string> conditionsOf(const std::string& name) {
  if (name == "rhsv-tilt") return rhsvTiltConditions(rhsvTiltOptions(argsOf(name)));
  if (name == "rhsv-clutter") return rhsvClutterConditions();
  return omniStructureConditions();
}

// The row without its timing columns (the only ones that differ from run to run).
std::string withoutTimes(const std::string& row) {
  const CsvTable t = parseCsv(trialCsvHeader() + row, "row");
  EXPECT_EQ(t.rows.size(), 1u);
  std::string s;
  const auto timing = trialTimingColumns();
  for (size_t k = 0; k < t.header.size() && !t.rows.empty(); ++k)
    if (std::find(timing.begin(), timing.end(), t.header[k]) == timing.end()) s += t.rows[0].fields[k] + "|";
  return s;
}

class Structure : public ::testing::TestWithParam<std::string> {};

TEST_P(Structure, FilesRowsAndJson) {
  const std::string name = GetParam();
  const Ran& r = ran(name);
  const auto conditions = conditionsOf(name);
  // CSV: the shared header, one row per (condition, trial), conditions in unit order.
  EXPECT_EQ(r.csv.substr(0, r.csv.find('\n') + 1), trialCsvHeader());
  ASSERT_EQ(r.rows.size(), conditions.size() * kTrials);
  for (size_t k = 0; k < r.rows.size(); ++k) {
    EXPECT_EQ(r.rows[k].condition, conditions[k / kTrials]) << k;
    EXPECT_EQ(r.rows[k].trial, static_cast<int>(k % kTrials)) << k;
    EXPECT_GE(r.rows[k].steps, 1) << k;
    EXPECT_GE(r.rows[k].error_mm, 0.0) << k;
    EXPECT_FALSE(r.rows[k].stop_reason.empty()) << k;
    EXPECT_FALSE(r.rows[k].path.empty()) << k;
    EXPECT_EQ(r.rows[k].views.size(), static_cast<size_t>(r.rows[k].steps)) << k;
  }
  // JSON: the keys the README and scripts read.
  for (const char* key : {"experiment", "options", "version", "seed", "summaries", "tests", "paper"})
    EXPECT_TRUE(r.json.contains(key)) << name << " " << key;
  EXPECT_EQ(r.json["experiment"], name);
  EXPECT_EQ(r.json["options"]["trials"], std::to_string(kTrials));
  for (const auto& c : conditions) {
    ASSERT_TRUE(r.json["summaries"].contains(c)) << c;
    EXPECT_EQ(r.json["summaries"][c]["trials"], kTrials) << c;
    EXPECT_TRUE(r.json["summaries"][c]["error_mm"].contains("mean")) << c;
  }
  EXPECT_FALSE(r.json["tests"].empty());
  // Figures: the error bars and one track plot per condition, each a non-trivial SVG.
  std::vector<std::string> svgs = {name + "-errors.svg"};
  for (const auto& c : conditions) svgs.push_back(name + "-tracks-" + c + ".svg");
  if (name == "omni-structure") svgs.push_back("omni-structure-times.svg");
  for (const auto& f : svgs) {
    const std::string& svg = fileOf(r.out, f);
    EXPECT_NE(svg.find("<svg"), std::string::npos) << f;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << f;
    EXPECT_GT(svg.size(), 500u) << f;
  }
  EXPECT_EQ(r.out.files.size(), 2 + svgs.size());
  EXPECT_NE(r.out.summary.find("paper"), std::string::npos);
}

// The conditions of a trial share the start pose (and the home position): a paired design.
// rhsv-tilt's "-any" conditions share the home and their own (unbounded) start.
TEST_P(Structure, ConditionsOfATrialShareTheirPoses) {
  const std::string name = GetParam();
  const Ran& r = ran(name);
  const auto conditions = conditionsOf(name);
  for (int t = 0; t < kTrials; ++t) {
    for (const auto& c : conditions) {
      const bool any = c.ends_with("-any");
      const TrialRow& first = *rowsOf(r, any ? conditions[3] : conditions[0])[static_cast<size_t>(t)];
      const TrialRow& row = *rowsOf(r, c)[static_cast<size_t>(t)];
      EXPECT_EQ(row.start.x, first.start.x) << c << " " << t;
      EXPECT_EQ(row.start.y, first.start.y) << c << " " << t;
      EXPECT_EQ(row.start.heading, first.start.heading) << c << " " << t;
      EXPECT_EQ(row.home.x, first.home.x) << c << " " << t;
      EXPECT_EQ(row.home.y, first.home.y) << c << " " << t;
    }
  }
  // Different trials start elsewhere.
  EXPECT_NE(r.rows[0].start.x, r.rows[1].start.x);
}

// A unit run again gives the same row but for its timing columns.
TEST_P(Structure, AUnitIsDeterministic) {
  const std::string name = GetParam();
  const Ran& r = ran(name);
  const Experiment* e = findExperiment(name);
  const int unit = 1;  // condition 0, trial 1
  const std::string again = e->run_unit(argsOf(name), unit, {});
  EXPECT_EQ(withoutTimes(again), withoutTimes(trialCsvRow(r.rows[static_cast<size_t>(unit)])));
  // The row survives the text round trip (the report of shards equals the report in-process).
  EXPECT_EQ(trialCsvRow(parseTrialRows({again}).at(0)), again);
}

std::string testName(const ::testing::TestParamInfo<std::string>& p) {
  std::string s = p.param;
  std::replace(s.begin(), s.end(), '-', '_');
  return s;
}

INSTANTIATE_TEST_SUITE_P(PlaybackExperiments, Structure,
                         ::testing::Values("rhsv-tilt", "rhsv-clutter", "omni-structure"), testName);

// What the runs achieve at this size, per condition: the mean final error at most 10 % (plus
// 10 mm) above what was measured, at least as many trials reached home and no more collisions.
// Measured (this program, the summaries it prints). Sizes this small say nothing about the
// papers' comparisons (the README's tables are the full runs); they catch a regression.
struct Outcome {
  const char* experiment;
  const char* condition;
  double mean_mm;
  int reached, collided;
};
constexpr Outcome kMeasured[] = {
    {"rhsv-tilt", "hsv-level", 291, 2, 0},
    {"rhsv-tilt", "hsv-rolled", 414, 1, 0},
    {"rhsv-tilt", "rhsv-rolled", 462, 1, 0},
    {"rhsv-tilt", "hsv-level-any", 1255, 0, 0},
    {"rhsv-tilt", "hsv-rolled-any", 1303, 0, 0},
    {"rhsv-tilt", "rhsv-rolled-any", 1281, 0, 0},
    {"rhsv-clutter", "hsv", 2138, 0, 1},
    {"rhsv-clutter", "rhsv", 1572, 0, 1},
    {"rhsv-clutter", "rhsv-body", 1339, 0, 0},
    {"omni-structure", "structureless", 9, 2, 0},
    {"omni-structure", "structure-based", 17, 2, 0},
};

TEST(PlaybackExperiments, OutcomesAtSmallSizeAsMeasured) {
  for (const Outcome& m : kMeasured) {
    SCOPED_TRACE(std::string(m.experiment) + " " + m.condition);
    const auto rows = rowsOf(ran(m.experiment), m.condition);
    ASSERT_EQ(rows.size(), static_cast<size_t>(kTrials));
    double mean = 0;
    int reached = 0, collided = 0;
    for (const TrialRow* row : rows) {
      mean += row->error_mm / kTrials;
      reached += row->reached;
      collided += row->collisions > 0;
    }
    EXPECT_LT(mean, 1.1 * m.mean_mm + 10.0);
    EXPECT_GE(reached, m.reached);
    EXPECT_LE(collided, m.collided);
  }
  // Near the axis (rhsv-tilt) and in omni-structure every run ends nearer home than it started.
  for (const char* name : {"rhsv-tilt", "omni-structure"})
    for (const auto& row : ran(name).rows) {
      if (row.condition.ends_with("-any")) continue;
      EXPECT_LT(row.error_mm, 1000.0 * std::hypot(row.start.x - row.home.x, row.start.y - row.home.y))
          << name << " " << row.condition << " trial " << row.trial;
    }
}

TEST(RhsvTilt, RolledConditionsHaveARolledHomeAndTheMethodsCompared) {
  const Ran& r = ran("rhsv-tilt");
  for (const TrialRow* row : rowsOf(r, "hsv-level")) {
    EXPECT_EQ(row->home.tilt.roll, 0.0);
    EXPECT_EQ(row->method, "hsv");
  }
  for (const char* c : {"hsv-rolled", "rhsv-rolled"})
    for (const TrialRow* row : rowsOf(r, c)) EXPECT_NEAR(rad2deg(row->home.tilt.roll), 20.0, 1e-9) << c;
  for (const TrialRow* row : rowsOf(r, "rhsv-rolled")) EXPECT_EQ(row->method, "rhsv");
  // Starts at least 1 m from home, inside the open area; near-axis starts within 0.5 m of the
  // home's axis; the "-any" conditions share trial t's home.
  for (const auto& row : r.rows) {
    EXPECT_GE(std::hypot(row.start.x - row.home.x, row.start.y - row.home.y), 1.0 - 1e-3);
    EXPECT_LE(std::max(std::abs(row.start.x), std::abs(row.start.y)), 1.7 + 1e-9);
    const double across = -(row.start.x - row.home.x) * std::sin(row.home.heading) +
                          (row.start.y - row.home.y) * std::cos(row.home.heading);
    if (!row.condition.ends_with("-any")) {
      EXPECT_LE(std::abs(across), 0.5 + 1e-3) << row.condition;
    }
  }
  for (const char* c : {"hsv-level", "hsv-rolled", "rhsv-rolled"}) {
    const auto axis = rowsOf(r, c), any = rowsOf(r, std::string(c) + "-any");
    ASSERT_EQ(axis.size(), any.size()) << c;
    for (size_t k = 0; k < axis.size(); ++k) {
      EXPECT_EQ(axis[k]->home.x, any[k]->home.x) << c;
      EXPECT_EQ(axis[k]->method, any[k]->method) << c;
    }
  }
  EXPECT_EQ(r.json["tests"].size(), 4u);
  // The rolled home view shares fewer features with the level current views (even plain SIFT,
  // the experiment's default, keeps only about 70 % of them).
  double level = 0, rolled = 0;
  for (const TrialRow* row : rowsOf(r, "hsv-level")) level += row->mean_matches;
  for (const TrialRow* row : rowsOf(r, "hsv-rolled")) rolled += row->mean_matches;
  EXPECT_LT(rolled, 0.8 * level);
  // The paper's numbers beside ours.
  EXPECT_EQ(r.json["paper"]["conditions"]["hsv-rolled"]["mean_error_mm"], 1558.0);
  EXPECT_EQ(r.json["tests"][0]["paper_p"], 0.005185);
  EXPECT_EQ(r.json["tests"][1]["paper_p"], 0.028355);
}

TEST(RhsvClutter, RhsvCollidesNoMoreThanHsvAndStartsAcrossTheBarriers) {
  const Ran& r = ran("rhsv-clutter");
  const World w = makeWorld("clutter-lab", 1);
  for (const auto& row : r.rows) {
    EXPECT_TRUE(w.home_area.contains(Eigen::Vector2d(row.home.x, row.home.y)));
    EXPECT_TRUE(w.start_area.contains(Eigen::Vector2d(row.start.x, row.start.y)));
  }
  int hsv = 0, rhsv = 0;
  for (const TrialRow* row : rowsOf(r, "hsv")) hsv += row->collisions;
  for (const TrialRow* row : rowsOf(r, "rhsv")) rhsv += row->collisions;
  EXPECT_LE(rhsv, hsv);
  int body = 0;
  for (const TrialRow* row : rowsOf(r, "rhsv-body")) {
    EXPECT_EQ(row->method, "rhsv");
    body += row->collisions;
  }
  EXPECT_LE(body, rhsv);  // the clearance that knows the robot's size collides no more
  EXPECT_EQ(r.json["options"]["world"], "clutter-lab");
  EXPECT_EQ(r.json["summaries"]["hsv"]["collisions"], hsv);
  EXPECT_EQ(r.json["paper"]["conditions"]["rhsv"]["mean_error_mm"], 427.0);
}

// Variances both ways, and the first paper_trials trials reported apart.
TEST(PlaybackReport, VarianceOverNAndThePapersTrialCount) {
  TrialsSpec s;
  s.experiment = "x";
  s.conditions = {"a", "b"};
  s.comparisons = {{"a", "b", "error_mm", std::nullopt}};
  s.paper_trials = 10;
  std::vector<TrialRow> rows;
  for (int t = 0; t < 12; ++t)
    for (const char* c : {"a", "b"}) {
      TrialRow r;
      r.condition = c;
      r.method = "hsv";
      r.trial = t;
      r.error_mm = (std::string(c) == "a" ? 100.0 : 300.0) + (t < 10 ? 10.0 * t : 1000.0);
      rows.push_back(r);
    }
  const ConditionStats a = conditionStats(rows, "a");
  EXPECT_NEAR(a.error_variance_over_n_mm2, a.error_variance_mm2 * 11.0 / 12.0, 1e-9);
  ExperimentArgs args;
  args.values = {{"seed", "1"}};
  const nlohmann::json j = nlohmann::json::parse(trialsJson(s, args, rows));
  ASSERT_TRUE(j.contains("paper_trials"));
  EXPECT_EQ(j["paper_trials"]["trials"], 10);
  EXPECT_EQ(j["paper_trials"]["summaries"]["a"]["trials"], 10);
  EXPECT_NEAR(j["paper_trials"]["summaries"]["a"]["error_mm"]["mean"].get<double>(), 145.0, 1e-9);
  // 0, 10, ..., 90: sample variance 916.67, divided by n 825.
  EXPECT_NEAR(j["paper_trials"]["summaries"]["a"]["error_variance_mm2"].get<double>(), 9166.7 / 10, 0.1);
  EXPECT_NEAR(j["paper_trials"]["summaries"]["a"]["error_variance_over_n_mm2"].get<double>(), 825.0, 1e-9);
  EXPECT_EQ(j["summaries"]["a"]["trials"], 12);
  EXPECT_EQ(j["paper_trials"]["tests"].size(), 1u);
  const std::string text = trialsSummary(s, rows);
  EXPECT_NE(text.find("the first 10 trials"), std::string::npos) << text;
  EXPECT_NE(text.find("var/n mm^2"), std::string::npos);
  // No extra block when no condition ran more than the paper's count.
  const nlohmann::json k = nlohmann::json::parse(trialsJson(s, args, conditionRowsBelow(rows, 10)));
  EXPECT_FALSE(k.contains("paper_trials"));
}

TEST(OmniStructure, StructurelessCyclesAreCheaperThanTheEkf) {
  const Ran& r = ran("omni-structure");
  const ConditionStats sl = conditionStats(r.rows, "structureless");
  const ConditionStats sb = conditionStats(r.rows, "structure-based");
  EXPECT_EQ(sl.method, "argyros");
  EXPECT_EQ(sb.method, "goedeme-ekf");
  ASSERT_TRUE(sl.timing_ms.at("method_ms").has_value());
  ASSERT_TRUE(sb.timing_ms.at("method_ms").has_value());
  EXPECT_LT(sl.timing_ms.at("method_ms")->mean, sb.timing_ms.at("method_ms")->mean);
  // Both track after the first step: KLT time is measured.
  for (const auto& row : r.rows) {
    if (row.steps < 2) continue;
    ASSERT_TRUE(row.klt_ms.has_value()) << row.condition;
    EXPECT_GT(*row.klt_ms, 0.0) << row.condition;
  }
  for (const auto& row : r.rows) {
    const double d = std::hypot(row.start.x - row.home.x, row.start.y - row.home.y);
    EXPECT_GE(d, 1.0 - 1e-3);
    EXPECT_LE(d, 2.0 + 1e-3);
  }
  EXPECT_EQ(r.json["paper"]["per_update_ms"]["structure-based"], 71.0);
  EXPECT_TRUE(r.json["ours"].contains("ratio"));
}

TEST(PlaybackExperiments, RegisteredWithTheirOptionsAndUnits) {
  for (const char* name : {"rhsv-tilt", "rhsv-clutter", "omni-structure"}) {
    const Experiment* e = findExperiment(name);
    ASSERT_NE(e, nullptr) << name;
    EXPECT_TRUE(e->byUnits()) << name;
    ExperimentArgs a = defaultArgs(*e);
    // The papers' 10 trials; rhsv-tilt 30 (and both start sets) for power.
    const int trials = std::string(name) == "rhsv-tilt" ? 30 : 10;
    EXPECT_EQ(a.values.at("trials"), std::to_string(trials)) << name;
    const size_t conditions = std::string(name) == "rhsv-tilt" ? 6 : conditionsOf(name).size();
    EXPECT_EQ(e->units(a), trials * static_cast<int>(conditions)) << name;
    a.values["view-size"] = "160by120";
    EXPECT_THROW(e->units(a), std::invalid_argument) << name;
    try {
      e->units(a);
    } catch (const std::invalid_argument& x) {
      EXPECT_NE(std::string(x.what()).find("--view-size"), std::string::npos) << x.what();
    }
    a = defaultArgs(*e);
    EXPECT_THROW(e->run_unit(a, e->units(a), {}), std::invalid_argument) << name;  // past the last unit
  }
  EXPECT_EQ(defaultArgs(*findExperiment("rhsv-tilt")).values.at("roll"), "20");
  // The new options: a bad value fails before any trial runs, naming what is wrong.
  const struct {
    const char *experiment, *option, *value, *says;
  } bad[] = {{"rhsv-tilt", "starts", "sideways", "starts"},
             {"rhsv-clutter", "world", "moon", "world"},
             {"rhsv-tilt", "preset", "table-9.9", "--preset"},
             {"rhsv-clutter", "features", "surf", "--features: expected one of"},
             {"bon-fields", "compass-reading", "both", "--compass-reading"}};
  for (const auto& b : bad) {
    const Experiment* e = findExperiment(b.experiment);
    ASSERT_NE(e, nullptr);
    ExperimentArgs a = defaultArgs(*e);
    a.values[b.option] = b.value;
    try {
      e->units(a);
      ADD_FAILURE() << b.experiment << " accepted --" << b.option << " " << b.value;
    } catch (const std::invalid_argument& x) {
      EXPECT_NE(std::string(x.what()).find(b.says), std::string::npos) << x.what();
    }
  }
}

}  // namespace
}  // namespace hl
