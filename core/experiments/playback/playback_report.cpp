#include "experiments/playback/playback_report.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "eval/playback_output.h"
#include "eval/plots.h"
#include "eval/result_json.h"
#include "experiments/experiments.h"
#include "hominglab/version.h"
#include "util/number_format.h"
#include "util/svg.h"

namespace hl {

namespace {

using Json = nlohmann::ordered_json;

const PaperCondition* paperOf(const TrialsSpec& s, const std::string& condition) {
  for (const auto& p : s.paper)
    if (p.condition == condition) return &p;
  return nullptr;
}

std::string cell(const std::optional<double>& v, int decimals) { return v ? formatFixed(*v, decimals) : "-"; }

std::string pText(const std::optional<double>& p) {
  if (!p) return "-";
  return *p < 1e-4 ? formatFixed(*p, 8) : formatFixed(*p, 6);
}

std::string padded(const std::string& s, size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

// About five round steps (1, 2 or 5 times a power of ten) from 0 to hi.
double tickStep(double hi) {
  const double raw = hi / 5.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  return (norm < 1.5 ? 1.0 : norm < 3.0 ? 2.0 : norm < 7.0 ? 5.0 : 10.0) * mag;
}

std::string valueLabel(double v) {
  const double a = std::abs(v);
  return a >= 100 || a == 0.0 ? formatFixed(v, 0) : a >= 1 ? formatFixed(v, 1) : formatFixed(v, 3);
}

// Tick text with as many decimals as the step needs.
std::string tickLabel(double v, double step) {
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 6);
  return formatFixed(v, decimals);
}

}  // namespace

std::optional<double> trialMetric(const TrialRow& r, const std::string& metric) {
  if (metric == "error_mm") return r.error_mm;
  if (metric == "initial_ms") return r.initial_ms;
  if (metric == "step_ms") return r.step_ms;
  if (metric == "extract_ms") return r.extract_ms;
  if (metric == "match_ms") return r.match_ms;
  if (metric == "klt_ms") return r.klt_ms;
  if (metric == "method_ms") return r.method_ms;
  throw std::invalid_argument("playback comparison: unknown metric '" + metric + "'");
}

ConditionStats conditionStats(const std::vector<TrialRow>& rows, const std::string& condition) {
  ConditionStats s;
  s.condition = condition;
  std::vector<double> errors;
  std::map<std::string, std::vector<double>> times;
  for (const auto& r : rows) {
    if (r.condition != condition) continue;
    s.method = r.method;
    ++s.trials;
    errors.push_back(r.error_mm);
    s.collided_trials += r.collisions > 0 ? 1 : 0;
    s.collisions += r.collisions;
    s.reached += r.reached ? 1 : 0;
    s.mean_steps += r.steps;
    s.mean_path_length_m += r.path_length_m;
    s.mean_matches += r.mean_matches;
    ++s.stop_reasons[r.stop_reason];
    for (const auto& c : trialTimingColumns())
      if (const auto v = trialMetric(r, c)) times[c].push_back(*v);
  }
  if (s.trials > 0) {
    const double n = s.trials;
    s.mean_steps /= n;
    s.mean_path_length_m /= n;
    s.mean_matches /= n;
  }
  s.error_mm = summarize(errors);
  s.error_variance_mm2 = variance(errors);
  if (!errors.empty())
    s.error_variance_over_n_mm2 =
        s.error_variance_mm2 * static_cast<double>(errors.size() - 1) / static_cast<double>(errors.size());
  for (const auto& c : trialTimingColumns()) s.timing_ms[c] = summarize(times[c]);
  return s;
}

std::optional<WelchResult> compareConditions(const std::vector<TrialRow>& rows, const TrialComparison& c) {
  std::vector<double> a, b;
  for (const auto& r : rows) {
    const auto v = trialMetric(r, c.metric);
    if (!v) continue;
    if (r.condition == c.a) a.push_back(*v);
    if (r.condition == c.b) b.push_back(*v);
  }
  return welchTTest(a, b);
}

namespace {

// The trials numbered below n (every condition's first n).
std::vector<TrialRow> firstTrials(const std::vector<TrialRow>& rows, int n) {
  std::vector<TrialRow> out;
  for (const auto& r : rows)
    if (r.trial < n) out.push_back(r);
  return out;
}

// Whether the report also covers the paper's trial count: some condition ran more trials.
bool reportsPaperTrials(const TrialsSpec& s, const std::vector<TrialRow>& rows) {
  if (s.paper_trials <= 0) return false;
  for (const auto& r : rows)
    if (r.trial >= s.paper_trials) return true;
  return false;
}

Json summariesJson(const TrialsSpec& s, const std::vector<TrialRow>& rows) {
  Json sums = Json::object();
  for (const auto& c : s.conditions) {
    const ConditionStats st = conditionStats(rows, c);
    Json t = Json::object();
    for (const auto& [name, v] : st.timing_ms) t[name] = summaryJson(v);
    Json reasons = Json::object();
    for (const auto& [reason, n] : st.stop_reasons) reasons[reason] = n;
    const auto label = s.labels.find(c);
    sums[c] = {{"label", label == s.labels.end() ? c : label->second},
               {"method", st.method},
               {"trials", st.trials},
               {"error_mm", summaryJson(st.error_mm)},
               {"error_variance_mm2", st.error_variance_mm2},
               {"error_variance_over_n_mm2", st.error_variance_over_n_mm2},
               {"collided_trials", st.collided_trials},
               {"collisions", st.collisions},
               {"reached", st.reached},
               {"mean_steps", st.mean_steps},
               {"mean_path_length_m", st.mean_path_length_m},
               {"mean_matches", st.mean_matches},
               {"stop_reasons", reasons},
               {"timing_ms", t}};
  }
  return sums;
}

Json testsJson(const TrialsSpec& s, const std::vector<TrialRow>& rows) {
  Json tests = Json::array();
  for (const auto& c : s.comparisons) {
    const auto w = compareConditions(rows, c);
    tests.push_back({{"a", c.a},
                     {"b", c.b},
                     {"metric", c.metric},
                     {"t", w ? Json(w->t) : Json(nullptr)},
                     {"df", w ? Json(w->df) : Json(nullptr)},
                     {"p", w ? Json(w->p) : Json(nullptr)},
                     {"paper_p", optionalJson(c.paper_p)}});
  }
  return tests;
}

}  // namespace

std::string trialsJson(const TrialsSpec& s, const ExperimentArgs& a, const std::vector<TrialRow>& rows) {
  Json j;
  j["experiment"] = s.experiment;
  j["source"] = s.source;
  j["program"] = "hominglab";
  j["version"] = kVersion;
  j["seed"] = a.integer("seed", 0, std::numeric_limits<long long>::max());
  j["options"] = Json::parse(argsJson(a));
  j["world"] = s.world;
  j["summaries"] = summariesJson(s, rows);
  j["tests"] = testsJson(s, rows);
  if (reportsPaperTrials(s, rows)) {
    const std::vector<TrialRow> first = firstTrials(rows, s.paper_trials);
    j["paper_trials"] = {
        {"trials", s.paper_trials}, {"summaries", summariesJson(s, first)}, {"tests", testsJson(s, first)}};
  }
  Json paper = Json::object();
  Json conds = Json::object();
  for (const auto& p : s.paper)
    conds[p.condition] = {{"mean_error_mm", optionalJson(p.mean_error_mm)},
                          {"variance_error_mm2", optionalJson(p.variance_error_mm2)}};
  paper["source"] = s.source;
  paper["conditions"] = conds;
  paper["variance"] = "divided by n (the paper's Welch p-values reproduce from its table only so)";
  paper["finding"] = s.paper_finding;
  j["paper"] = paper;
  return j.dump(2) + "\n";
}

namespace {

void summaryTable(std::ostringstream& o, const TrialsSpec& s, const std::vector<TrialRow>& rows) {
  size_t width = 17;
  for (const auto& c : s.conditions) width = std::max(width, c.size() + 2);
  o << padded("condition", width) << padded("trials", 8) << padded("mean mm", 10) << padded("var/n mm^2", 12)
    << padded("s^2 mm^2", 12) << padded("paper mm", 10) << padded("paper mm^2", 12) << padded("collided", 10)
    << padded("reached", 9) << padded("steps", 7) << "stops\n";
  for (const auto& c : s.conditions) {
    const ConditionStats st = conditionStats(rows, c);
    const PaperCondition* p = paperOf(s, c);
    std::string stops;
    for (const auto& [reason, n] : st.stop_reasons)
      stops += (stops.empty() ? "" : " ") + reason + ":" + std::to_string(n);
    o << padded(c, width) << padded(std::to_string(st.trials), 8)
      << padded(cell(st.error_mm ? std::optional<double>(st.error_mm->mean) : std::nullopt, 0), 10)
      << padded(formatFixed(st.error_variance_over_n_mm2, 0), 12) << padded(formatFixed(st.error_variance_mm2, 0), 12)
      << padded(cell(p ? p->mean_error_mm : std::nullopt, 0), 10)
      << padded(cell(p ? p->variance_error_mm2 : std::nullopt, 0), 12) << padded(std::to_string(st.collided_trials), 10)
      << padded(std::to_string(st.reached), 9) << padded(formatFixed(st.mean_steps, 1), 7) << stops << "\n";
  }
  for (const auto& c : s.comparisons) {
    const auto w = compareConditions(rows, c);
    o << "Welch " << c.metric << " " << c.a << " vs " << c.b << ": p " << pText(w ? std::optional(w->p) : std::nullopt)
      << " (paper " << pText(c.paper_p) << ")\n";
  }
}

}  // namespace

std::string trialsSummary(const TrialsSpec& s, const std::vector<TrialRow>& rows) {
  std::ostringstream o;
  o << s.experiment << " (" << s.source << "), world " << s.world << "\n";
  summaryTable(o, s, rows);
  if (reportsPaperTrials(s, rows)) {
    o << "the first " << s.paper_trials << " trials of each condition (the paper's count):\n";
    summaryTable(o, s, firstTrials(rows, s.paper_trials));
  }
  o << "var/n: variance divided by n (the paper's Table 4.2 is so: its p-values reproduce only that way); s^2: "
       "sample variance\n";
  if (!s.paper_finding.empty()) o << "paper: " << s.paper_finding << "\n";
  return o.str();
}

std::string barChartSvg(const std::string& title, const std::string& y_label, const std::vector<std::string>& series,
                        const std::vector<BarGroup>& groups) {
  if (groups.empty() || series.empty()) throw std::invalid_argument("barChartSvg: no groups or no series");
  double hi = 0.0;
  for (const auto& g : groups) {
    if (g.value.size() != series.size() || g.error.size() != series.size())
      throw std::invalid_argument("barChartSvg: group '" + g.label + "' needs one value and error per series");
    for (size_t k = 0; k < series.size(); ++k) {
      const double v = g.value[k].value_or(0.0), e = g.error[k].value_or(0.0);
      if (!std::isfinite(v) || !std::isfinite(e)) throw std::invalid_argument("barChartSvg: non-finite value");
      hi = std::max(hi, v + std::abs(e));
    }
  }
  if (!(hi > 0)) hi = 1.0;
  hi *= 1.12;
  // Room for the legend's longest name and the title (about 6.5 and 8 px per character).
  size_t longest = 0;
  for (const auto& n : series) longest = std::max(longest, n.size());
  const double legend_w = 50.0 + 6.5 * static_cast<double>(longest);
  const double w = std::max(80.0 + 150.0 * static_cast<double>(groups.size()) + legend_w,
                            40.0 + 8.0 * static_cast<double>(title.size())),
               h = 380.0;
  const double x0 = 70, x1 = w - legend_w, y0 = 36, y1 = h - 56;
  auto sy = [&](double v) { return y1 - std::clamp(v, 0.0, hi) / hi * (y1 - y0); };
  SvgWriter svg(w, h);
  svg.rect(0, 0, w, h, fillStyle("#ffffff"));
  svg.text(w / 2, 20, title, textStyle(14, SvgAnchor::Middle, true));
  const double step = tickStep(hi);
  for (double t = 0.0; t <= hi + 1e-9 * step; t += step) {
    svg.line(x0, sy(t), x1, sy(t), strokeStyle("#dddddd", 1));
    svg.text(x0 - 6, sy(t) + 4, tickLabel(t, step), textStyle(11, SvgAnchor::End));
  }
  svg.rect(x0, y0, x1 - x0, y1 - y0, strokeStyle("#000000", 1));
  svg.text(18, (y0 + y1) / 2, y_label, textStyle(12, SvgAnchor::Middle, false, -90));
  const double group_w = (x1 - x0) / static_cast<double>(groups.size());
  const double bar_w = 0.7 * group_w / static_cast<double>(series.size());
  for (size_t g = 0; g < groups.size(); ++g) {
    const double gx = x0 + group_w * static_cast<double>(g) + 0.15 * group_w;
    svg.text(gx + 0.35 * group_w, y1 + 18, groups[g].label, textStyle(11, SvgAnchor::Middle));
    for (size_t k = 0; k < series.size(); ++k) {
      if (!groups[g].value[k]) continue;
      const double v = *groups[g].value[k], bx = gx + bar_w * static_cast<double>(k);
      SvgStyle fill = fillStyle(seriesColour(k));
      fill.opacity = 0.8;
      svg.rect(bx, sy(v), bar_w - 2, y1 - sy(v), fill);
      if (const auto e = groups[g].error[k]) {
        const double cx = bx + bar_w / 2 - 1, lo = sy(v - std::abs(*e)), up = sy(v + std::abs(*e));
        svg.line(cx, lo, cx, up, strokeStyle("#000000", 1));
        svg.line(cx - 4, lo, cx + 4, lo, strokeStyle("#000000", 1));
        svg.line(cx - 4, up, cx + 4, up, strokeStyle("#000000", 1));
      }
      const double top = v + std::abs(groups[g].error[k].value_or(0.0));  // above the error bar
      svg.text(bx + bar_w / 2 - 1, sy(top) - 4, valueLabel(v), textStyle(10, SvgAnchor::Middle));
    }
  }
  for (size_t k = 0; k < series.size(); ++k) {
    const double ly = y0 + 14 + 18 * static_cast<double>(k);
    svg.rect(x1 + 10, ly - 9, 14, 10, fillStyle(seriesColour(k)));
    svg.text(x1 + 30, ly, series[k], textStyle(11));
  }
  return svg.str();
}

ExperimentOutput trialsReport(const TrialsSpec& s, const ExperimentArgs& a, const std::vector<std::string>& unit_texts,
                              const Environment& env) {
  const std::vector<TrialRow> rows = parseTrialRows(unit_texts);
  ExperimentOutput out;
  std::string csv = trialCsvHeader();
  for (const auto& t : unit_texts) csv += t;
  out.files.push_back({s.experiment + ".csv", csv});
  out.files.push_back({s.experiment + ".json", trialsJson(s, a, rows)});

  std::vector<BarGroup> groups;
  bool any_paper = false;
  for (const auto& c : s.conditions) {
    const ConditionStats st = conditionStats(rows, c);
    const PaperCondition* p = paperOf(s, c);
    BarGroup g;
    g.label = c;
    g.value.push_back(st.error_mm ? std::optional<double>(st.error_mm->mean) : std::nullopt);
    g.error.push_back(st.error_mm ? std::optional<double>(st.error_mm->sd) : std::nullopt);
    g.value.push_back(p ? p->mean_error_mm : std::nullopt);
    g.error.push_back(p && p->variance_error_mm2 ? std::optional<double>(std::sqrt(*p->variance_error_mm2))
                                                 : std::nullopt);
    any_paper = any_paper || (p && p->mean_error_mm);
    groups.push_back(std::move(g));
  }
  std::vector<std::string> series = {"ours"};
  if (any_paper) {
    series.push_back("paper");
  } else {
    for (auto& g : groups) {
      g.value.resize(1);
      g.error.resize(1);
    }
  }
  out.files.push_back({s.experiment + "-errors.svg", barChartSvg(s.experiment + ": final homing error, mean +- 1 sd",
                                                                 "homing error (mm)", series, groups)});

  for (const auto& c : s.conditions) {
    std::vector<PlaybackRun> runs;
    for (const auto& r : rows)
      if (r.condition == c) runs.push_back(trackRun(r));
    std::vector<const PlaybackRun*> ptrs;
    for (const auto& r : runs) ptrs.push_back(&r);
    const auto label = s.labels.find(c);
    out.files.push_back({s.experiment + "-tracks-" + c + ".svg",
                         trackSvg(ptrs, env, s.experiment + ": " + (label == s.labels.end() ? c : label->second))});
  }
  out.summary = trialsSummary(s, rows);
  return out;
}

}  // namespace hl
