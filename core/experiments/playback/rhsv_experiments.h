#pragma once
// Fang & Lyons' playback experiments (section 4) as entries of the experiment registry
// (experiments.h). Both are unit-based: one unit = one (condition, trial), unit = condition
// * trials + trial, its text one CSV row (playback_trials.h). Table 4.1's gains and
// tolerances (preset table-4.1), the stereo strip view (simStripSpec, --view-size
// sub-images), no feature cache. The reports also give the paper's 10 trials (the first 10).
//
// rhsv-tilt (Table 4.2), world "lab", 30 trials per condition. Conditions, all homing on
// level ground:
//   hsv-level    HSV to a level home view;
//   hsv-rolled   HSV to the home view taken with the robot rolled by --roll (20 deg);
//   rhsv-rolled  RHSV (IMU tilt compensation) to the same rolled home view;
// each from near-axis starts, and with "-any" from starts anywhere (--starts both).
// Trial t (shared by all conditions): home uniform in [-1.2, 1.2]^2 m (the middle of the
// 4 m x 4 m open area, so starts have room), heading uniform; start uniform in
// [-1.7, 1.7]^2 m (the open area less the robot's radius) at least --min-start-distance
// (1 m) from home, heading the home's heading plus U(-h, h), h = --heading-spread (30 deg):
// the robot is put down roughly the way the home view faced, so that the home scene is in
// view (the paper says only "an arbitrary start location"). Near-axis starts are also
// within --max-lateral (0.5 m) of the home's axis, i.e. roughly ahead of or behind home:
// HSV's a and d are both zero on a curve through home (homing/hsv.h), so from a lateral
// offset HSV stops about that far from home on level ground too, whatever the tilt, and
// that error can bury the compared effect (the tilt). The "-any" conditions draw the start
// from the same stream without that bound.
//
// rhsv-clutter (Table 4.3), world --world (clutter-lab: screens as in the paper's Fig. 6,
// sim/worlds.cpp). Conditions hsv, rhsv (sonar avoidance with the paper's angular
// clearance, near-feature filter) and rhsv-body (the same with the VFH+ body clearance of
// nav/sonar_histogram.h). Trial t: home uniform in the world's home_area, start uniform in
// its start_area, both facing west (towards the home side) plus U(-20, 20) deg. A run that
// touches a screen stops ("collision").
//
// Each writes <name>.csv (trials), <name>.json (options, version, seed, per-condition
// summaries, Welch tests, the paper's numbers), <name>-errors.svg (mean error +- sd, ours
// and the paper's) and <name>-tracks-<condition>.svg.
//
//   const hl::Experiment e = hl::rhsvTiltExperiment();
//   hl::ExperimentArgs a = hl::defaultArgs(e);  a.values["trials"] = "2";
//   hl::ExperimentOutput out = hl::runExperiment(e, a, nullptr, {});

#include <string>
#include <vector>

#include "experiments/experiments.h"
#include "experiments/playback/playback_trials.h"

namespace hl {

struct RhsvTiltOptions {
  TrialOptions base;                      // trials, seed, view size, steps, noise, reach radius
  double roll = deg2rad(20.0);            // rad, roll of the robot when the home view is taken
  double min_start_distance = 1.0;        // m, start at least this far from home
  double heading_spread = deg2rad(30.0);  // rad, start heading = home heading + U(-spread, spread)
  double max_lateral = 0.5;               // m, near-axis starts: offset across the home's heading at most
  std::string starts = "both";            // "axis" (near-axis starts), "any" (no lateral bound) or "both"
  std::string check() const;              // empty if valid, else the offending field
};

struct RhsvClutterOptions {
  TrialOptions base;
  double heading_spread = deg2rad(20.0);  // rad, home and start headings = west + U(-spread, spread)
  std::string world = "clutter-lab";      // "clutter-lab" (the paper's Fig. 6) or "clutter"
  std::string check() const;
};

// Home and start of one trial (every condition of the trial uses them).
struct TrialPoses {
  Pose home, start;
};

// The experiments' defaults (rhsv-tilt: 30 trials of 30 steps, rhsv-clutter: 60 steps; both
// SIFT, as Fang & Lyons match), option tables (sections "rhsv-tilt", "rhsv-clutter") and the
// options of a run (throw std::invalid_argument naming the option).
RhsvTiltOptions rhsvTiltDefaults();
RhsvClutterOptions rhsvClutterDefaults();
const OptionTable<RhsvTiltOptions>& rhsvTiltOptionTable();
const OptionTable<RhsvClutterOptions>& rhsvClutterOptionTable();
RhsvTiltOptions rhsvTiltOptions(const ExperimentArgs& a);
RhsvClutterOptions rhsvClutterOptions(const ExperimentArgs& a);
// Home level (roll added per condition); any_start lifts the max_lateral bound (the same
// home, the start drawn from the same stream).
TrialPoses rhsvTiltPoses(const RhsvTiltOptions& o, int trial, bool any_start = false);
TrialPoses rhsvClutterPoses(const RhsvClutterOptions& o, int trial);

// {"hsv-level", "hsv-rolled", "rhsv-rolled"} for near-axis starts, the same with "-any" for
// starts anywhere; both sets for starts = both.
std::vector<std::string> rhsvTiltConditions(const RhsvTiltOptions& o);
std::vector<std::string> rhsvClutterConditions();  // {"hsv", "rhsv", "rhsv-body"}

Experiment rhsvTiltExperiment();
Experiment rhsvClutterExperiment();

}  // namespace hl
