#include "experiments/omni_structure/omni_structure_experiment.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "eval/result_json.h"
#include "experiments/experiment_options.h"
#include "experiments/playback/playback_report.h"
#include "experiments/playback/trial_option_rows.h"
#include "sim/views.h"
#include "util/number_format.h"

namespace hl {

namespace {

using Json = nlohmann::ordered_json;

// Goedemé et al. 2005 V-B, measured on an 800 MHz laptop.
constexpr double kPaperStructurelessMs = 0.44;
constexpr double kPaperStructureMs = 71.0;
constexpr double kPaperInitialMs = 858.0;

TrialsSpec omniSpec(const OmniStructureOptions& o) {
  TrialsSpec s;
  s.experiment = "omni-structure";
  s.source = "Goedemé et al. 2005 section V-B";
  s.world = o.world;
  s.conditions = omniStructureConditions();
  s.labels = {{"structureless", "structureless (argyros, KLT-tracked bearings)"},
              {"structure-based", "structure-based (goedeme-ekf, local map and goal EKFs)"}};
  s.comparisons = {{"structureless", "structure-based", "error_mm", std::nullopt},
                   {"structureless", "structure-based", "method_ms", std::nullopt}};
  s.paper = {};  // Goedemé et al. 2005 shows a typical trajectory, no error statistics
  s.paper_finding =
      "per update (after image acquisition and KLT) 0.44 ms structureless vs 71 ms structure-based; initial "
      "wide-baseline matching 858 ms (800 MHz laptop)";
  return s;
}

std::optional<double> meanOf(const ConditionStats& s, const std::string& timing) {
  const auto it = s.timing_ms.find(timing);
  if (it == s.timing_ms.end() || !it->second) return std::nullopt;
  return it->second->mean;
}

std::optional<double> ratio(const std::optional<double>& num, const std::optional<double>& den) {
  if (!num || !den || !(*den > 0)) return std::nullopt;
  return *num / *den;
}

std::string ms(const std::optional<double>& v) { return v ? formatFixed(*v, 3) + " ms" : "-"; }

// JSON additions, summary lines and the times figure.
void addTimes(const std::vector<TrialRow>& rows, ExperimentOutput& out) {
  const ConditionStats sl = conditionStats(rows, "structureless");
  const ConditionStats sb = conditionStats(rows, "structure-based");
  const auto sl_ms = meanOf(sl, "method_ms"), sb_ms = meanOf(sb, "method_ms");
  const auto sl_klt = meanOf(sl, "klt_ms"), sb_klt = meanOf(sb, "klt_ms");
  const auto sl_init = meanOf(sl, "initial_ms"), sb_init = meanOf(sb, "initial_ms");
  const auto our_ratio = ratio(sb_ms, sl_ms);
  const double paper_ratio = kPaperStructureMs / kPaperStructurelessMs;

  for (auto& f : out.files) {
    if (f.name != "omni-structure.json") continue;
    Json j = Json::parse(f.content);
    j["paper"]["per_update_ms"] = {{"structureless", kPaperStructurelessMs}, {"structure-based", kPaperStructureMs}};
    j["paper"]["ratio"] = paper_ratio;
    j["paper"]["initial_ms"] = kPaperInitialMs;
    j["paper"]["machine"] = "800 MHz laptop";
    j["ours"] = {{"per_update_ms", {{"structureless", optionalJson(sl_ms)}, {"structure-based", optionalJson(sb_ms)}}},
                 {"klt_ms", {{"structureless", optionalJson(sl_klt)}, {"structure-based", optionalJson(sb_klt)}}},
                 {"initial_ms", {{"structureless", optionalJson(sl_init)}, {"structure-based", optionalJson(sb_init)}}},
                 {"ratio", optionalJson(our_ratio)}};
    f.content = j.dump(2) + "\n";
  }

  std::ostringstream o;
  o << "per-cycle method time (KLT excluded): structureless " << ms(sl_ms) << ", structure-based " << ms(sb_ms)
    << ", ratio " << (our_ratio ? formatFixed(*our_ratio, 1) : "-") << " (paper 0.44 vs 71 ms, ratio "
    << formatFixed(paper_ratio, 1) << ", 800 MHz laptop)\n";
  o << "KLT per cycle: structureless " << ms(sl_klt) << ", structure-based " << ms(sb_klt) << "\n";
  o << "initial wide-baseline matching: structureless " << ms(sl_init) << ", structure-based " << ms(sb_init)
    << " (paper 858 ms)\n";
  out.summary += o.str();

  auto bars = [](std::optional<double> a, std::optional<double> b, std::optional<double> pa, std::optional<double> pb,
                 const std::string& label) {
    return BarGroup{label, {a, b, pa, pb}, {std::nullopt, std::nullopt, std::nullopt, std::nullopt}};
  };
  const std::vector<BarGroup> groups = {
      bars(sl_ms, sb_ms, kPaperStructurelessMs, kPaperStructureMs, "method per cycle"),
      bars(sl_klt, sb_klt, std::nullopt, std::nullopt, "KLT per cycle"),
      bars(sl_init, sb_init, kPaperInitialMs, kPaperInitialMs, "initial matching")};
  out.files.push_back(
      {"omni-structure-times.svg",
       barChartSvg("omni-structure: mean times (ours here, the paper's on an 800 MHz laptop)", "ms",
                   {"structureless", "structure-based", "paper structureless", "paper structure-based"}, groups)});
}

}  // namespace

std::vector<std::string> omniStructureConditions() { return {"structureless", "structure-based"}; }

std::string omniStructureMethod(const std::string& condition) {
  if (condition == "structureless") return "argyros";
  if (condition == "structure-based") return "goedeme-ekf";
  throw std::invalid_argument("omni-structure: unknown condition '" + condition + "'");
}

std::string OmniStructureOptions::check() const {
  if (const std::string e = base.check(); !e.empty()) return e;
  if (world != "lab" && world != "field") return "world must be lab or field";
  if (!(heading_spread >= 0.0 && heading_spread <= kPi)) return "heading_spread must be in [0, 180] deg";
  return "";
}

OmniStructureOptions omniStructureDefaults() {
  OmniStructureOptions o;
  o.base.view_width = 720;  // 360 x 75 loses most KLT tracks on the first turn (see the header)
  o.base.view_height = 150;
  o.base.max_steps = 40;
  o.base.reach_radius = 0.3;
  return o;
}

const OptionTable<OmniStructureOptions>& omniStructureOptionTable() {
  static const OptionTable<OmniStructureOptions> table = [] {
    OptionTable<OmniStructureOptions> t;
    OptionTableBuilder<OmniStructureOptions> b(t, "omni-structure");
    addTrialOptionRows(b, HL_OPTION(o.base), "WxH of the simulated panorama (360 degrees)");
    b.choice("world", HL_OPTION(o.world), {"lab", "field"}, {.help = "lab or field"});
    b.degrees("heading-spread", HL_OPTION(o.heading_spread),
              {.help = "start heading = bearing to home + U(-spread, spread); 180: any heading"}, 0.0, 180.0);
    return t;
  }();
  return table;
}

OmniStructureOptions omniStructureOptions(const ExperimentArgs& a) {
  const OmniStructureOptions o = readExperimentOptions(omniStructureOptionTable(), a, omniStructureDefaults());
  checkTrialOptions(o.base);
  if (const std::string e = o.check(); !e.empty()) throw std::invalid_argument(e);
  return o;
}

TrialPoses omniStructurePoses(const OmniStructureOptions& o, int trial) {
  Rng rng(hashCombine(trialSeed(o.base, trial), kTrialPoseStream));
  const Eigen::AlignedBox2d open = makeWorld(o.world, 1).open_area;
  const Eigen::AlignedBox2d home_area(open.min() + Eigen::Vector2d(1.0, 1.0), open.max() - Eigen::Vector2d(1.0, 1.0));
  const Eigen::AlignedBox2d start_area(open.min() + Eigen::Vector2d(0.3, 0.3), open.max() - Eigen::Vector2d(0.3, 0.3));
  TrialPoses p;
  const Eigen::Vector2d h = uniformIn(rng, home_area);
  p.home = Pose{.x = h.x(), .y = h.y(), .heading = rng.uniform(-kPi, kPi)};
  for (int k = 0; k < kMaxPoseDraws; ++k) {
    const double r = rng.uniform(kOmniMinStartDistance, kOmniMaxStartDistance), b = rng.uniform(-kPi, kPi);
    const Eigen::Vector2d s = h + r * Eigen::Vector2d(std::cos(b), std::sin(b));
    if (!start_area.contains(s)) continue;
    const double towards = std::atan2(h.y() - s.y(), h.x() - s.x());
    p.start = Pose{.x = s.x(), .y = s.y(), .heading = wrap(towards + rng.uniform(-o.heading_spread, o.heading_spread))};
    return p;
  }
  throw std::runtime_error("omni-structure: no start position in the open area");
}

Experiment omniStructureExperiment() {
  Experiment e;
  e.name = "omni-structure";
  e.summary =
      "Goedemé et al. 2005 V-B: structureless (argyros) vs structure-based (goedeme-ekf) homing on tracked panoramas";
  e.options = optionValues(omniStructureOptionTable(), omniStructureDefaults());
  e.units = [](const ExperimentArgs& a) {
    return omniStructureOptions(a).base.trials * static_cast<int>(omniStructureConditions().size());
  };
  e.run_unit = [](const ExperimentArgs& a, int unit, const JobContext& ctx) {
    const OmniStructureOptions o = omniStructureOptions(a);
    const auto conditions = omniStructureConditions();
    const auto [c, t] = unitOf("omni-structure", unit, o.base.trials, conditions.size());
    const std::string& condition = conditions[static_cast<size_t>(c)];
    const TrialPoses p = omniStructurePoses(o, t);
    PlaybackOptions po = trialPlaybackOptions(o.base, omniStructureMethod(condition), t);
    po.track = true;  // both: wide-baseline matches once, then KLT
    const WorldEnvironment env = trialEnvironment(o.world, simPanoramaSpec(o.base.view_width, o.base.view_height));
    return trialCsvRow(runTrial(env, condition, t, p.home, p.start, po, o.base.reach_radius, ctx));
  };
  e.report = [](const ExperimentArgs& a, const std::vector<std::string>& unit_rows) {
    const OmniStructureOptions o = omniStructureOptions(a);
    const WorldEnvironment env = trialEnvironment(o.world, simPanoramaSpec(o.base.view_width, o.base.view_height));
    ExperimentOutput out = trialsReport(omniSpec(o), a, unit_rows, env);
    addTimes(parseTrialRows(unit_rows), out);
    return out;
  };
  return e;
}

}  // namespace hl
