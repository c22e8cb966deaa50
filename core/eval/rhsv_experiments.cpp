#include "eval/rhsv_experiments.h"

#include <cmath>
#include <stdexcept>

#include "eval/closed_loop_report.h"
#include "eval/number_format.h"
#include "sim/views.h"

namespace hl {

namespace {

constexpr std::uint64_t kPoseStream = 0x706f736573ULL;  // "poses": the trial's pose draws
constexpr int kMaxDraws = 100000;                       // rejection sampling bound

const char* kStripHelp = "WxH of each of the 5 stereo strip sub-images (seed 000: 320x240)";

ClosedLoopOptions tiltDefaults() {
  ClosedLoopOptions o;
  o.max_steps = 30;
  return o;
}

ClosedLoopOptions clutterDefaults() {
  ClosedLoopOptions o;
  o.max_steps = 60;  // the way round the barriers is long
  return o;
}

ViewSpec stripSpec(const ClosedLoopOptions& o) { return simStripSpec(o.view_width, o.view_height); }

ClosedLoopSpec tiltSpec(const RhsvTiltOptions& o) {
  ClosedLoopSpec s;
  s.experiment = "rhsv-tilt";
  s.source = "seed 000 Table 4.2";
  s.world = "lab";
  s.conditions = rhsvTiltConditions();
  const std::string roll = formatShort(rad2deg(o.roll), 2) + " deg";
  s.labels = {{"hsv-level", "HSV, level home view"},
              {"hsv-rolled", "HSV, home view rolled " + roll},
              {"rhsv-rolled", "RHSV, home view rolled " + roll}};
  s.comparisons = {{"hsv-level", "hsv-rolled", "error_mm", 0.005185},
                   {"hsv-rolled", "rhsv-rolled", "error_mm", 0.028355}};
  s.paper = {{"hsv-level", 562.0, 51596.0}, {"hsv-rolled", 1558.0, 666856.0}, {"rhsv-rolled", 763.0, 310788.0}};
  s.paper_finding =
      "a home view rolled 20 deg hurts HSV (1558 vs 562 mm mean error, p 0.005185); RHSV recovers much of it "
      "(763 mm, p 0.028355 against HSV rolled)";
  return s;
}

ClosedLoopSpec clutterSpec() {
  ClosedLoopSpec s;
  s.experiment = "rhsv-clutter";
  s.source = "seed 000 Table 4.3";
  s.world = "clutter";
  s.conditions = rhsvClutterConditions();
  s.labels = {{"hsv", "HSV through the barriers"}, {"rhsv", "RHSV (sonar avoidance) through the barriers"}};
  s.comparisons = {{"hsv", "rhsv", "error_mm", 0.000171}};
  s.paper = {{"hsv", 1918.0, 455625.0}, {"rhsv", 427.0, 42436.0}};
  s.paper_finding =
      "HSV 1918 mm vs RHSV 427 mm mean error (p 0.000171); HSV often collides with a barrier (very few HSV trials "
      "reach home), every RHSV trial reaches home without a collision";
  return s;
}

double headingIn(Rng& rng, double centre, double spread) { return wrap(centre + rng.uniform(-spread, spread)); }

}  // namespace

std::vector<std::string> rhsvTiltConditions() { return {"hsv-level", "hsv-rolled", "rhsv-rolled"}; }
std::vector<std::string> rhsvClutterConditions() { return {"hsv", "rhsv"}; }

std::string RhsvTiltOptions::check() const {
  if (const std::string e = base.check(); !e.empty()) return e;
  if (!(std::abs(roll) <= deg2rad(60.0))) return "roll must be within +-60 deg";
  if (!(min_start_distance >= 0.0 && min_start_distance <= 3.0)) return "min_start_distance must be in [0, 3] m";
  if (!(heading_spread >= 0.0 && heading_spread <= kPi)) return "heading_spread must be in [0, 180] deg";
  if (!(max_lateral >= 0.0 && max_lateral <= 10.0)) return "max_lateral must be in [0, 10] m";
  return "";
}

std::string RhsvClutterOptions::check() const {
  if (const std::string e = base.check(); !e.empty()) return e;
  if (!(heading_spread >= 0.0 && heading_spread <= kPi)) return "heading_spread must be in [0, 180] deg";
  return "";
}

RhsvTiltOptions rhsvTiltOptions(const ExperimentArgs& a) {
  RhsvTiltOptions o;
  o.base = closedLoopOptions(a);
  o.roll = deg2rad(a.number("roll", -60.0, 60.0));
  o.min_start_distance = a.number("min-start-distance", 0.0, 3.0);
  o.heading_spread = deg2rad(a.number("heading-spread", 0.0, 180.0));
  o.max_lateral = a.number("max-lateral", 0.0, 10.0);
  if (const std::string e = o.check(); !e.empty()) throw std::invalid_argument(e);
  return o;
}

RhsvClutterOptions rhsvClutterOptions(const ExperimentArgs& a) {
  RhsvClutterOptions o;
  o.base = closedLoopOptions(a);
  o.heading_spread = deg2rad(a.number("heading-spread", 0.0, 180.0));
  if (const std::string e = o.check(); !e.empty()) throw std::invalid_argument(e);
  return o;
}

TrialPoses rhsvTiltPoses(const RhsvTiltOptions& o, int trial) {
  Rng rng(hashCombine(trialSeed(o.base, trial), kPoseStream));
  const Eigen::AlignedBox2d home_area(Eigen::Vector2d(-1.2, -1.2), Eigen::Vector2d(1.2, 1.2));
  const Eigen::AlignedBox2d start_area(Eigen::Vector2d(-1.7, -1.7), Eigen::Vector2d(1.7, 1.7));
  TrialPoses p;
  const Eigen::Vector2d h = uniformIn(rng, home_area);
  p.home = Pose{.x = h.x(), .y = h.y(), .heading = rng.uniform(-kPi, kPi)};
  for (int k = 0; k < kMaxDraws; ++k) {
    const Eigen::Vector2d s = uniformIn(rng, start_area);
    if ((s - h).norm() < o.min_start_distance) continue;
    const Eigen::Vector2d across(-std::sin(p.home.heading), std::cos(p.home.heading));
    if (std::abs((s - h).dot(across)) > o.max_lateral) continue;
    p.start = Pose{.x = s.x(), .y = s.y(), .heading = headingIn(rng, p.home.heading, o.heading_spread)};
    return p;
  }
  throw std::runtime_error("rhsv-tilt: no start position at least " + formatShort(o.min_start_distance) +
                           " m from home and within " + formatShort(o.max_lateral) + " m of its axis in the open area");
}

TrialPoses rhsvClutterPoses(const RhsvClutterOptions& o, int trial) {
  Rng rng(hashCombine(trialSeed(o.base, trial), kPoseStream));
  const World w = makeClutterWorld(1);
  TrialPoses p;
  const Eigen::Vector2d h = uniformIn(rng, w.home_area);
  p.home = Pose{.x = h.x(), .y = h.y(), .heading = headingIn(rng, kPi, o.heading_spread)};
  const Eigen::Vector2d s = uniformIn(rng, w.start_area);
  p.start = Pose{.x = s.x(), .y = s.y(), .heading = headingIn(rng, kPi, o.heading_spread)};
  return p;
}

Experiment rhsvTiltExperiment() {
  RhsvTiltOptions d;
  d.base = tiltDefaults();
  Experiment e;
  e.name = "rhsv-tilt";
  e.summary = "seed 000 Table 4.2: HSV level, HSV to a rolled home view, RHSV to a rolled home view (lab world)";
  e.options = closedLoopOptionList(d.base, kStripHelp);
  e.options.push_back(
      {"roll", formatShort(rad2deg(d.roll)), "deg, roll of the robot when the home view is taken", false});
  e.options.push_back(
      {"min-start-distance", formatShort(d.min_start_distance), "m, start at least this far from home", false});
  e.options.push_back({"heading-spread", formatShort(rad2deg(d.heading_spread)),
                       "deg, start heading = home heading + U(-spread, spread)", false});
  e.options.push_back(
      {"max-lateral", formatShort(d.max_lateral),
       "m, the start's offset across the home's heading at most this (10: no limit; HSV stalls from lateral "
       "offsets)",
       false});
  e.units = [](const ExperimentArgs& a) {
    return rhsvTiltOptions(a).base.trials * static_cast<int>(rhsvTiltConditions().size());
  };
  e.run_unit = [](const ExperimentArgs& a, int unit, const JobContext& ctx) {
    const RhsvTiltOptions o = rhsvTiltOptions(a);
    const auto conditions = rhsvTiltConditions();
    const auto [c, t] = unitOf("rhsv-tilt", unit, o.base.trials, conditions.size());
    const TrialPoses p = rhsvTiltPoses(o, t);
    Pose home = p.home;
    if (conditions[static_cast<size_t>(c)] != "hsv-level") home.tilt.roll = o.roll;
    const std::string method = conditions[static_cast<size_t>(c)] == "rhsv-rolled" ? "rhsv" : "hsv";
    const WorldEnvironment env = closedLoopEnvironment("lab", stripSpec(o.base));
    return trialCsvRow(runTrial(env, conditions[static_cast<size_t>(c)], t, home, p.start,
                                trialPlaybackOptions(o.base, method, t), o.base.reach_radius, ctx));
  };
  e.report = [](const ExperimentArgs& a, const std::vector<std::string>& rows) {
    const RhsvTiltOptions o = rhsvTiltOptions(a);
    const WorldEnvironment env = closedLoopEnvironment("lab", stripSpec(o.base));
    return closedLoopReport(tiltSpec(o), a, rows, env);
  };
  return e;
}

Experiment rhsvClutterExperiment() {
  RhsvClutterOptions d;
  d.base = clutterDefaults();
  Experiment e;
  e.name = "rhsv-clutter";
  e.summary = "seed 000 Table 4.3: HSV and RHSV through interleaved barriers (clutter world)";
  e.options = closedLoopOptionList(d.base, kStripHelp);
  e.options.push_back({"heading-spread", formatShort(rad2deg(d.heading_spread)),
                       "deg, home and start headings = west + U(-spread, spread)", false});
  e.units = [](const ExperimentArgs& a) {
    return rhsvClutterOptions(a).base.trials * static_cast<int>(rhsvClutterConditions().size());
  };
  e.run_unit = [](const ExperimentArgs& a, int unit, const JobContext& ctx) {
    const RhsvClutterOptions o = rhsvClutterOptions(a);
    const auto conditions = rhsvClutterConditions();
    const auto [c, t] = unitOf("rhsv-clutter", unit, o.base.trials, conditions.size());
    const TrialPoses p = rhsvClutterPoses(o, t);
    const std::string& method = conditions[static_cast<size_t>(c)];  // "hsv" or "rhsv"
    const WorldEnvironment env = closedLoopEnvironment("clutter", stripSpec(o.base));
    return trialCsvRow(
        runTrial(env, method, t, p.home, p.start, trialPlaybackOptions(o.base, method, t), o.base.reach_radius, ctx));
  };
  e.report = [](const ExperimentArgs& a, const std::vector<std::string>& rows) {
    const RhsvClutterOptions o = rhsvClutterOptions(a);
    const WorldEnvironment env = closedLoopEnvironment("clutter", stripSpec(o.base));
    return closedLoopReport(clutterSpec(), a, rows, env);
  };
  return e;
}

}  // namespace hl
