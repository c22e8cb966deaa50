#pragma once
// Goedemé et al. 2005 section V-B (docs/evaluation.md item 4) as an entry of the experiment registry:
// structureless versus structure-based homing on the same synthetic panoramic runs, with
// the per-cycle computation times. Unit-based: unit = condition * trials + trial, one CSV
// row each (playback_trials.h).
//
// Conditions: structureless = "argyros" with PlaybackOptions::track (the wide-baseline
// matches are made once, then KLT-tracked; each cycle the method sees the tracked
// bearings); structure-based = "goedeme-ekf" (the same tracking, local map and goal EKFs).
// View: the simulated panorama (simPanoramaSpec, --view-size, default 720x150; at 360x75
// the KLT keeps few tracks past the first turn). World --world: "lab" by default (Goedemé et al. 2005
// used a natural scene without added features); measured at the defaults, "field" gives
// similar final errors but, with its landmarks 5-20 m away, far fewer tracked features, so
// the per-cycle times say little (EKF 0.47 ms against the lab's 84 ms). Trial t (both
// conditions): home uniform in the world's open area shrunk by 1 m, heading uniform; start
// 1-2 m from home (the paper: "a distance of 1 to 2 metres") at a uniform bearing, inside
// the open area less the robot's radius, facing home within --heading-spread (30 deg): the
// playback takes one view per step, after the whole turn, and KLT loses most tracks over a
// turn of 50 degrees or more, which the paper's wheelchair, tracking at 10 frames per
// second, never had to bridge.
// Per trial: final error, steps, the initial wide-baseline matching time (initial_ms),
// the mean per-cycle method time after the first step (method_ms, KLT excluded) and KLT
// time (klt_ms). Report: the shared playback files plus omni-structure-times.svg, the
// paper's 0.44 ms vs 71 ms per update and 858 ms initial (800 MHz laptop) beside ours,
// with the ratio, and Welch p on the errors and the per-cycle method times.
//
//   const hl::Experiment e = hl::omniStructureExperiment();
//   hl::ExperimentArgs a = hl::defaultArgs(e);  a.values["trials"] = "2";
//   hl::ExperimentOutput out = hl::runExperiment(e, a, nullptr, {});

#include <string>
#include <vector>

#include "experiments/experiments.h"
#include "experiments/playback/playback_trials.h"
#include "experiments/playback/rhsv_experiments.h"

namespace hl {

// Starts lie this far from home (Goedemé et al. 2005: 1 to 2 m); not options, the paper's.
inline constexpr double kOmniMinStartDistance = 1.0;  // m
inline constexpr double kOmniMaxStartDistance = 2.0;  // m

struct OmniStructureOptions {
  TrialOptions base;                      // trials, seed, view size (panorama), steps, noise, reach radius
  std::string world = "lab";              // "lab" or "field"
  double heading_spread = deg2rad(30.0);  // rad, start heading = bearing to home + U(-spread, spread)
  std::string check() const;              // empty if valid, else the offending field
};

// The defaults (720 x 150 panoramas, 40 steps, reach radius 0.3 m), the option table
// (section "omni-structure") and the options of a run (throws std::invalid_argument).
OmniStructureOptions omniStructureDefaults();
const OptionTable<OmniStructureOptions>& omniStructureOptionTable();
OmniStructureOptions omniStructureOptions(const ExperimentArgs& a);
TrialPoses omniStructurePoses(const OmniStructureOptions& o, int trial);
std::vector<std::string> omniStructureConditions();             // {"structureless", "structure-based"}
std::string omniStructureMethod(const std::string& condition);  // "argyros" or "goedeme-ekf"

Experiment omniStructureExperiment();

}  // namespace hl
