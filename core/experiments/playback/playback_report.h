#pragma once
// The report of a playback experiment (rhsv-tilt, rhsv-clutter, omni-structure) from
// its trial rows: per condition the homing error's mean and variance (mm, mm^2, the units
// of Fang & Lyons' tables; the variance both as a sample variance and divided by n as
// their Table 4.2), and with TrialsSpec::paper_trials the same for the first trials alone; collisions, arrivals and
// times; Welch's t-tests between named conditions; the paper's numbers beside ours in the JSON, the terminal table and
// a bar figure; one track figure per condition.
//
//   hl::TrialsSpec s;  s.experiment = "rhsv-clutter";  s.conditions = {"hsv", "rhsv"};
//   s.comparisons = {{"hsv", "rhsv", "error_mm", 0.000171}};
//   s.paper = {{"hsv", 1918, 455625}, {"rhsv", 427, 42436}};
//   hl::ExperimentOutput out = hl::trialsReport(s, args, rows, env);

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "eval/experiment_output.h"
#include "experiments/playback/playback_trials.h"
#include "playback/environment.h"
#include "util/statistics.h"

namespace hl {

struct ExperimentArgs;

// A per-trial value compared between conditions: "error_mm", or a timing column of
// trialTimingColumns() ("initial_ms", "method_ms", ...).
struct TrialComparison {
  std::string a, b;  // condition names
  std::string metric = "error_mm";
  std::optional<double> paper_p;  // the paper's Welch p for the same test
};

struct PaperCondition {
  std::string condition;
  std::optional<double> mean_error_mm, variance_error_mm2;
};

struct TrialsSpec {
  std::string experiment;                     // registry name, also the files' prefix
  std::string source;                         // e.g. "Fang & Lyons 2018 Table 4.2"
  std::vector<std::string> conditions;        // report order
  std::map<std::string, std::string> labels;  // condition -> description (e.g. "HSV, home rolled 20 deg")
  std::vector<TrialComparison> comparisons;
  std::vector<PaperCondition> paper;
  std::string paper_finding;  // one line, the paper's claim to check
  std::string world;          // the world the tracks are drawn over
  int paper_trials = 0;       // > 0: also report the first this many trials (the paper's count)
};

struct ConditionStats {
  std::string condition, method;
  int trials = 0;
  std::optional<Summary> error_mm;
  double error_variance_mm2 = 0.0;         // sample variance, divided by n - 1
  double error_variance_over_n_mm2 = 0.0;  // divided by n: how Fang & Lyons' Table 4.2 gives it (its
                                           // Welch p-values reproduce from the table only so)
  int collided_trials = 0;                 // trials with at least one collision
  int collisions = 0;
  int reached = 0;
  double mean_steps = 0.0, mean_path_length_m = 0.0, mean_matches = 0.0;
  std::map<std::string, int> stop_reasons;
  std::map<std::string, std::optional<Summary>> timing_ms;  // trialTimingColumns() -> over trials
};

// A trial's value of `metric` (see TrialComparison); nullopt when the row has none.
// Throws std::invalid_argument for an unknown metric.
std::optional<double> trialMetric(const TrialRow& r, const std::string& metric);
ConditionStats conditionStats(const std::vector<TrialRow>& rows, const std::string& condition);
std::optional<WelchResult> compareConditions(const std::vector<TrialRow>& rows, const TrialComparison& c);

// The JSON summary as text: experiment, source, program, version, seed, options (the
// args), summaries (per condition), tests (the comparisons, ours and the paper's p),
// paper (per-condition numbers and the finding), and with paper_trials "paper_trials"
// (trials, summaries, tests over the first trials). Callers may parse and extend it.
std::string trialsJson(const TrialsSpec& s, const ExperimentArgs& a, const std::vector<TrialRow>& rows);

// The terminal table: per condition ours beside the paper's, then the tests.
std::string trialsSummary(const TrialsSpec& s, const std::vector<TrialRow>& rows);

struct BarGroup {
  std::string label;                         // under the group
  std::vector<std::optional<double>> value;  // one per series; nullopt draws no bar
  std::vector<std::optional<double>> error;  // half-length of the error bar, or nullopt
};
// Grouped bars with error bars; each bar's value is written above it.
std::string barChartSvg(const std::string& title, const std::string& y_label, const std::vector<std::string>& series,
                        const std::vector<BarGroup>& groups);

// <experiment>.csv, <experiment>.json, <experiment>-errors.svg (ours and the paper's mean
// error with one standard deviation) and <experiment>-tracks-<condition>.svg for each
// condition (trackSvg over `env`), summary as trialsSummary.
ExperimentOutput trialsReport(const TrialsSpec& s, const ExperimentArgs& a, const std::vector<std::string>& unit_texts,
                              const Environment& env);

}  // namespace hl
