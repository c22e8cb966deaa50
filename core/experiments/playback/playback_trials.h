#pragma once
// One playback trial of the papers' experiments (rhsv-tilt, rhsv-clutter,
// omni-structure) as one CSV row, and back. A unit of those experiments runs one trial
// and returns its row; the report parses every unit's row again, so a report built from
// shards on other machines is the same as one built in the process that ran the units.
//
//   hl::TrialRow r = hl::runTrial(env, "hsv-level", 3, home_pose, start, options, 0.5, ctx);
//   std::string line = hl::trialCsvRow(r);                  // no header, ends with '\n'
//   std::vector<hl::TrialRow> rows = hl::parseTrialRows({line});
//   hl::PlaybackRun track = hl::trackRun(rows[0]);          // for trackSvg (playback_output.h)
//
// The options all three share (TrialOptions, as --trials, --seed, --view-size,
// --max-steps, --motion-noise, --reach-radius) and how a trial is seeded: trial t of every
// condition uses the seed hashCombine(seed, t) for its poses, the home's sensor noise and
// the run's motion noise (a paired design: conditions differ only by what is compared).
//
// Columns (trialCsvColumns()): condition, trial, method, home_{x_m,y_m,heading_deg,roll_deg},
// start_{x_m,y_m,heading_deg}, final_{x_m,y_m,heading_deg}, error_mm, steps, path_length_m,
// collisions, stop_reason, reached, mean_matches, path_mm, views_mm, then the timing
// columns (trialTimingColumns(): the only ones that differ between two runs of one unit)
// initial_ms, step_ms, extract_ms, match_ms, klt_ms, method_ms.
// path_mm is every true position visited, "x:y" in whole millimetres joined by ';';
// views_mm is where each view was taken, "x:y:c" with c = 1 when that step's move collided.
// The per-cycle timing means cover the steps after the first (the first step is the
// initial wide-baseline matching, initial_ms); they are empty for a run of one step.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "experiments/experiments.h"
#include "geometry/pose.h"
#include "jobs/progress.h"
#include "playback/environment.h"
#include "playback/playback.h"
#include "util/random.h"

namespace hl {

// Trial poses come from their own stream of the trial's seed, drawn by rejection sampling
// with at most this many draws.
inline constexpr std::uint64_t kTrialPoseStream = 0x706f736573ULL;  // "poses"
inline constexpr int kMaxPoseDraws = 100000;

struct TrialOptions {
  int trials = 10;                         // per condition (Fang & Lyons 2018: 10)
  std::uint64_t seed = 1;                  // base of every trial's seed
  int view_width = 160;                    // px, sub-image (strips) or panorama width
  int view_height = 120;                   // px
  int max_steps = 40;                      // homing steps (views) per run
  double motion_noise = 0.02;              // relative std of executed turns and drives
  double reach_radius = 0.5;               // m: a run ending closer than this to home reached it
  std::string preset = "table-4.1";        // options preset of every run (table-4.1-printed: the printed stop rule)
  std::string extractor = "sift-upright";  // features of every run (Fang & Lyons: plain "sift")
  std::string check() const;               // empty if valid, else the offending field
};

// The shared options are rows of each experiment's table (trial_option_rows.h). This checks
// what the rows cannot: the struct's check() and that the preset exists (before any trial
// runs); throws std::invalid_argument naming the option.
void checkTrialOptions(const TrialOptions& o);

// Condition index and trial of unit `unit` (unit = condition x trials + trial); throws
// std::invalid_argument naming experiment `name` outside [0, trials x conditions).
std::pair<int, int> unitOf(const std::string& name, int unit, int trials, size_t conditions);

// hashCombine(seed, trial): the seed of trial `trial` (all conditions).
std::uint64_t trialSeed(const TrialOptions& o, int trial);

// Playback options of one trial: `method`, the preset (table-4.1: Fang & Lyons' gains and
// tolerances for hsv and rhsv; other methods keep their defaults), max_steps, the motion
// noise on turns and drives, the reach radius and the trial's seed.
PlaybackOptions trialPlaybackOptions(const TrialOptions& o, const std::string& method, int trial);

// A point uniform in `box` (two draws).
Eigen::Vector2d uniformIn(Rng& rng, const Eigen::AlignedBox2d& box);

// A synthetic world (texture seed 1) seen through `spec`, rendered single-threaded (units
// run in parallel), with the sensor noise of the experiments: IMU 0.5 deg (about a TCM2
// inclinometer's accuracy), sonar 0.02 m, compass 2 deg.
WorldEnvironment trialEnvironment(const std::string& world, const ViewSpec& spec);

struct TrialView {
  Eigen::Vector2d position{0, 0};  // m
  bool collided = false;           // the move after this view hit something
};

struct TrialRow {
  std::string condition;  // e.g. "hsv-rolled"
  int trial = 0;          // 0-based
  std::string method;     // registry name
  Pose home, start, final_pose;
  double error_mm = 0.0;  // planar distance from home where the run stopped
  int steps = 0;          // views taken
  double path_length_m = 0.0;
  int collisions = 0;
  std::string stop_reason;
  bool reached = false;               // error below the experiment's reach radius
  double mean_matches = 0.0;          // correspondences per step
  std::vector<Eigen::Vector2d> path;  // m (millimetre resolution after a round trip)
  std::vector<TrialView> views;
  double initial_ms = 0.0;        // first step's extraction and matching
  std::optional<double> step_ms;  // per-cycle means (steps after the first)
  std::optional<double> extract_ms, match_ms, klt_ms, method_ms;
};

// The row of a finished run (times from its steps).
TrialRow trialRow(const std::string& condition, int trial, const PlaybackRun& run, double reach_radius);

// Observes home at `home_pose` (sensor noise from options.seed), runs the playback from
// `start` without a feature cache and returns the row. Throws what runPlayback throws.
TrialRow runTrial(const Environment& env, const std::string& condition, int trial, const Pose& home_pose,
                  const Pose& start, const PlaybackOptions& options, double reach_radius, const JobContext& ctx);

std::vector<std::string> trialCsvColumns();
std::vector<std::string> trialTimingColumns();
std::string trialCsvHeader();                // the columns joined by ',' plus '\n'
std::string trialCsvRow(const TrialRow& r);  // one line, '\n'-terminated

// Parses unit texts (rows without header, any number per text). Throws hl::DatasetError
// (a std::runtime_error) naming the line and field of a malformed row.
std::vector<TrialRow> parseTrialRows(const std::vector<std::string>& unit_texts);

// A PlaybackRun with what trackSvg draws: home, start, final pose, path, the views' poses
// and collision flags.
PlaybackRun trackRun(const TrialRow& r);

}  // namespace hl
