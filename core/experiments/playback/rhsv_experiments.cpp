#include "experiments/playback/rhsv_experiments.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "experiments/experiment_options.h"
#include "experiments/playback/playback_report.h"
#include "sim/views.h"
#include "util/number_format.h"

namespace hl {

namespace {

bool anyStart(const std::string& condition) { return condition.ends_with("-any"); }
std::string baseCondition(const std::string& condition) {
  return anyStart(condition) ? condition.substr(0, condition.size() - 4) : condition;
}

ViewSpec stripSpec(const TrialOptions& o) { return simStripSpec(o.view_width, o.view_height); }

TrialsSpec tiltSpec(const RhsvTiltOptions& o) {
  TrialsSpec s;
  s.experiment = "rhsv-tilt";
  s.source = "Fang & Lyons Table 4.2";
  s.world = "lab";
  s.conditions = rhsvTiltConditions(o);
  s.paper_trials = 10;
  const std::string roll = formatShort(rad2deg(o.roll), 2) + " deg";
  for (const std::string suffix : {"", "-any"}) {
    const std::string starts = suffix.empty() ? ", start near home's axis" : ", start anywhere";
    s.labels["hsv-level" + suffix] = "HSV, level home view" + starts;
    s.labels["hsv-rolled" + suffix] = "HSV, home view rolled " + roll + starts;
    s.labels["rhsv-rolled" + suffix] = "RHSV, home view rolled " + roll + starts;
    s.comparisons.push_back({"hsv-level" + suffix, "hsv-rolled" + suffix, "error_mm", 0.005185});
    s.comparisons.push_back({"hsv-rolled" + suffix, "rhsv-rolled" + suffix, "error_mm", 0.028355});
    s.paper.push_back({"hsv-level" + suffix, 562.0, 51596.0});
    s.paper.push_back({"hsv-rolled" + suffix, 1558.0, 666856.0});
    s.paper.push_back({"rhsv-rolled" + suffix, 763.0, 310788.0});
  }
  std::erase_if(s.comparisons, [&](const TrialComparison& c) {
    return std::find(s.conditions.begin(), s.conditions.end(), c.a) == s.conditions.end();
  });
  s.paper_finding =
      "a home view rolled 20 deg hurts HSV (1558 vs 562 mm mean error, p 0.005185); RHSV recovers much of it "
      "(763 mm, p 0.028355 against HSV rolled)";
  return s;
}

TrialsSpec clutterSpec(const RhsvClutterOptions& o) {
  TrialsSpec s;
  s.experiment = "rhsv-clutter";
  s.source = "Fang & Lyons Table 4.3";
  s.world = o.world;
  s.conditions = rhsvClutterConditions();
  s.paper_trials = 10;
  s.labels = {{"hsv", "HSV through the screens"},
              {"rhsv", "RHSV, the paper's angular sonar clearance"},
              {"rhsv-body", "RHSV, sonar clearance by the robot's radius (VFH+)"}};
  s.comparisons = {{"hsv", "rhsv", "error_mm", 0.000171}, {"hsv", "rhsv-body", "error_mm", 0.000171}};
  s.paper = {{"hsv", 1918.0, 455625.0}, {"rhsv", 427.0, 42436.0}, {"rhsv-body", 427.0, 42436.0}};
  s.paper_finding =
      "HSV 1918 mm vs RHSV 427 mm mean error (p 0.000171); HSV often collides with a barrier (very few HSV trials "
      "reach home), every RHSV trial reaches home without a collision";
  return s;
}

double headingIn(Rng& rng, double centre, double spread) { return wrap(centre + rng.uniform(-spread, spread)); }

}  // namespace

std::vector<std::string> rhsvTiltConditions(const RhsvTiltOptions& o) {
  std::vector<std::string> c;
  if (o.starts != "any") c.insert(c.end(), {"hsv-level", "hsv-rolled", "rhsv-rolled"});
  if (o.starts != "axis") c.insert(c.end(), {"hsv-level-any", "hsv-rolled-any", "rhsv-rolled-any"});
  return c;
}
std::vector<std::string> rhsvClutterConditions() { return {"hsv", "rhsv", "rhsv-body"}; }

std::string RhsvTiltOptions::check() const {
  if (const std::string e = base.check(); !e.empty()) return e;
  if (!(std::abs(roll) <= deg2rad(60.0))) return "roll must be within +-60 deg";
  if (!(min_start_distance >= 0.0 && min_start_distance <= 3.0)) return "min_start_distance must be in [0, 3] m";
  if (!(heading_spread >= 0.0 && heading_spread <= kPi)) return "heading_spread must be in [0, 180] deg";
  if (!(max_lateral >= 0.0 && max_lateral <= 10.0)) return "max_lateral must be in [0, 10] m";
  if (starts != "axis" && starts != "any" && starts != "both") return "starts must be axis, any or both";
  return "";
}

std::string RhsvClutterOptions::check() const {
  if (const std::string e = base.check(); !e.empty()) return e;
  if (!(heading_spread >= 0.0 && heading_spread <= kPi)) return "heading_spread must be in [0, 180] deg";
  if (world != "clutter" && world != "clutter-lab") return "world must be clutter or clutter-lab";
  return "";
}

RhsvTiltOptions rhsvTiltOptions(const ExperimentArgs& a) {
  const RhsvTiltOptions o = readExperimentOptions(rhsvTiltOptionTable(), a, rhsvTiltDefaults());
  checkTrialOptions(o.base);
  if (const std::string e = o.check(); !e.empty()) throw std::invalid_argument(e);
  return o;
}

RhsvClutterOptions rhsvClutterOptions(const ExperimentArgs& a) {
  const RhsvClutterOptions o = readExperimentOptions(rhsvClutterOptionTable(), a, rhsvClutterDefaults());
  checkTrialOptions(o.base);
  if (const std::string e = o.check(); !e.empty()) throw std::invalid_argument(e);
  return o;
}

TrialPoses rhsvTiltPoses(const RhsvTiltOptions& o, int trial, bool any_start) {
  Rng rng(hashCombine(trialSeed(o.base, trial), kTrialPoseStream));
  const Eigen::AlignedBox2d home_area(Eigen::Vector2d(-1.2, -1.2), Eigen::Vector2d(1.2, 1.2));
  const Eigen::AlignedBox2d start_area(Eigen::Vector2d(-1.7, -1.7), Eigen::Vector2d(1.7, 1.7));
  TrialPoses p;
  const Eigen::Vector2d h = uniformIn(rng, home_area);
  p.home = Pose{.x = h.x(), .y = h.y(), .heading = rng.uniform(-kPi, kPi)};
  for (int k = 0; k < kMaxPoseDraws; ++k) {
    const Eigen::Vector2d s = uniformIn(rng, start_area);
    if ((s - h).norm() < o.min_start_distance) continue;
    const Eigen::Vector2d across(-std::sin(p.home.heading), std::cos(p.home.heading));
    if (!any_start && std::abs((s - h).dot(across)) > o.max_lateral) continue;
    p.start = Pose{.x = s.x(), .y = s.y(), .heading = headingIn(rng, p.home.heading, o.heading_spread)};
    return p;
  }
  throw std::runtime_error("rhsv-tilt: no start position at least " + formatShort(o.min_start_distance) +
                           " m from home and within " + formatShort(o.max_lateral) + " m of its axis in the open area");
}

TrialPoses rhsvClutterPoses(const RhsvClutterOptions& o, int trial) {
  Rng rng(hashCombine(trialSeed(o.base, trial), kTrialPoseStream));
  const World w = makeWorld(o.world, 1);
  TrialPoses p;
  const Eigen::Vector2d h = uniformIn(rng, w.home_area);
  p.home = Pose{.x = h.x(), .y = h.y(), .heading = headingIn(rng, kPi, o.heading_spread)};
  const Eigen::Vector2d s = uniformIn(rng, w.start_area);
  p.start = Pose{.x = s.x(), .y = s.y(), .heading = headingIn(rng, kPi, o.heading_spread)};
  return p;
}

Experiment rhsvTiltExperiment() {
  Experiment e;
  e.name = "rhsv-tilt";
  e.summary =
      "Fang & Lyons Table 4.2: HSV level, HSV to a rolled home view, RHSV to a rolled home view (lab world), from "
      "starts near home's axis and from starts anywhere";
  e.options = optionValues(rhsvTiltOptionTable(), rhsvTiltDefaults());
  e.units = [](const ExperimentArgs& a) {
    const RhsvTiltOptions o = rhsvTiltOptions(a);
    return o.base.trials * static_cast<int>(rhsvTiltConditions(o).size());
  };
  e.run_unit = [](const ExperimentArgs& a, int unit, const JobContext& ctx) {
    const RhsvTiltOptions o = rhsvTiltOptions(a);
    const auto conditions = rhsvTiltConditions(o);
    const auto [c, t] = unitOf("rhsv-tilt", unit, o.base.trials, conditions.size());
    const std::string& condition = conditions[static_cast<size_t>(c)];
    const TrialPoses p = rhsvTiltPoses(o, t, anyStart(condition));
    Pose home = p.home;
    if (baseCondition(condition) != "hsv-level") home.tilt.roll = o.roll;
    const std::string method = baseCondition(condition) == "rhsv-rolled" ? "rhsv" : "hsv";
    const WorldEnvironment env = trialEnvironment("lab", stripSpec(o.base));
    return trialCsvRow(
        runTrial(env, condition, t, home, p.start, trialPlaybackOptions(o.base, method, t), o.base.reach_radius, ctx));
  };
  e.report = [](const ExperimentArgs& a, const std::vector<std::string>& rows) {
    const RhsvTiltOptions o = rhsvTiltOptions(a);
    const WorldEnvironment env = trialEnvironment("lab", stripSpec(o.base));
    return trialsReport(tiltSpec(o), a, rows, env);
  };
  return e;
}

Experiment rhsvClutterExperiment() {
  Experiment e;
  e.name = "rhsv-clutter";
  e.summary =
      "Fang & Lyons Table 4.3: HSV and RHSV (angular and body sonar clearance) through interleaved screens "
      "(clutter-lab world)";
  e.options = optionValues(rhsvClutterOptionTable(), rhsvClutterDefaults());
  e.units = [](const ExperimentArgs& a) {
    return rhsvClutterOptions(a).base.trials * static_cast<int>(rhsvClutterConditions().size());
  };
  e.run_unit = [](const ExperimentArgs& a, int unit, const JobContext& ctx) {
    const RhsvClutterOptions o = rhsvClutterOptions(a);
    const auto conditions = rhsvClutterConditions();
    const auto [c, t] = unitOf("rhsv-clutter", unit, o.base.trials, conditions.size());
    const TrialPoses p = rhsvClutterPoses(o, t);
    const std::string& condition = conditions[static_cast<size_t>(c)];
    const std::string method = condition == "hsv" ? "hsv" : "rhsv";
    PlaybackOptions po = trialPlaybackOptions(o.base, method, t);
    // Each RHSV condition is its clearance model, whatever the preset says.
    if (method == "rhsv")
      po.homing.rhsv.sonar.clearance = condition == "rhsv-body" ? SonarClearance::Body : SonarClearance::Angular;
    const WorldEnvironment env = trialEnvironment(o.world, stripSpec(o.base));
    return trialCsvRow(runTrial(env, condition, t, p.home, p.start, po, o.base.reach_radius, ctx));
  };
  e.report = [](const ExperimentArgs& a, const std::vector<std::string>& rows) {
    const RhsvClutterOptions o = rhsvClutterOptions(a);
    const WorldEnvironment env = trialEnvironment(o.world, stripSpec(o.base));
    return trialsReport(clutterSpec(o), a, rows, env);
  };
  return e;
}

}  // namespace hl
