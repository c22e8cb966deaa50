#pragma once
// Playback (Fang & Lyons 2018 Algorithms 1 and 2, Goedemé et al. 2005 section V, docs/evaluation.md):
// observe, match against the home view, compute a homing vector, move, repeat, with the
// true pose, the odometry estimate and every step's result logged.
//
//   hl::WorldEnvironment env(hl::makeWorld("lab", 1), hl::simStripSpec(160, 120));
//   hl::PlaybackOptions o;  o.method = "rhsv";  hl::applyNamedPreset("table-4.1", o.homing);
//   hl::Rng rng(hl::hashCombine(o.seed, 1));             // home's sensor noise: not the run's stream
//   hl::Observation home = env.observe(home_pose, rng);  // grid: db.observeSnapshot(home_snapshot)
//   hl::PlaybackRun run = hl::runPlayback(env, home, home_pose, start_pose, o, &cache, ctx);
//   print(run.final_error, run.steps.size(), run.path_length, run.collisions, run.stop_reason);
//
// How each motion kind moves (the MotionKind each method declares in its method table entry,
// core/homing/registry.h; an unknown method is an error):
// - stereo-step ("hsv"): Algorithm 1. Rotate by g_a a, then drive g_d d; when shouldStop() (the HsvOptions
//   stop rule) says so, the run ends after that motion (Algorithms 1 and 2 are do-while loops:
//   capture, compare, move, then test).
// - stereo-sonar ("rhsv"): Algorithm 2. The same vector; the travel heading comes from the sonar histogram
//   (rhsvTravelHeading), the robot turns to it and drives in short steps of `sonar_step`,
//   re-reading the sonar and re-choosing the heading each short step, until the point of the
//   HSV motion is reached or g_d d has been covered; blocked everywhere ends the run ("blocked").
// - metric ("rigid"): turn to the direction, drive
//   min(distance, max_step); stop when distance < hsv.dtol.
// - bearing-only (argyros, goedeme-ransac, alv, predsearch, grad-*): turn to the
//   direction and drive `step_length`. They know no distance, so the run stops when the
//   step has halved below `min_step`: the step halves whenever the new world-frame direction
//   turns more than 90 degrees from the previous one (the robot passed home). The compass
//   methods get the simulated compass of both views.
// - structure ("goedeme-ekf"; `track` tracks any method the same way): the wide-baseline matches are made
//   once, at the start; each later step tracks them by KLT into the new view and the method
//   sees the tracked bearings (goedeme-ekf: one TrackedFrame per step into its EKF; the
//   matching is repeated while its start fails); stop when relative_distance <
//   `relative_stop`, else like the bearing-only methods.
// Every run also ends after `max_steps`, on a collision (if stop_on_collision), or when the
// method fails `max_failures` times in a row ("lost-matches" or "method-failed"). Motion noise: a commanded turn r
// becomes r (1 + N(0, turn_sigma)) + N(0, turn_bias_sigma), a commanded drive t becomes
// t (1 + N(0, drive_sigma)); the odometry estimate integrates the commands. All randomness
// comes from one Rng seeded by `seed`, drawn in a fixed order (per step: the observation's
// sensors, then each move's two turn draws and one drive draw, RHSV's sonar re-reads between
// its short steps), so a run is reproducible; rendering gives the same bytes at any thread
// count. Only the *_seconds fields differ between two runs.
//
// Choices the papers leave open, and deviations (each for the reason given):
// - A failed vector moves nothing (no paper says what to do); on an unchanged view the next
//   step usually fails again, so the run ends after max_failures.
// - Every drive is at most max_step. HSV drives backwards when d < 0 (Algorithm 1 translates
//   by g_d d). RHSV does the same: its travel direction is the admissible heading closest to
//   g_a a + pi, and for d < 0 the robot faces away from it and reverses along it (the sonar
//   ring covers the rear). Turning round to drive forwards would leave the robot facing
//   away from home's heading, so that every next step starts with a turn of about 180
//   degrees (seen before: headings 0, 178, 10, -179, ... from home straight behind); the
//   paper says RHSV is HSV on level free ground, and this way their motions are the same.
// - RHSV keeps the goal point (where the HSV motion would end) in the odometry frame during
//   its short steps, so each re-choice after a detour aims at it; "blocked" (no admissible
//   heading) ends the run, which Fang & Lyons 2018 never reports.
// - Bearing-only methods: the fixed step with halving is this runner's (Schroeter & Newman 2008 evaluates
//   vector fields only; docs/evaluation.md's return ratio uses a fixed step). The 90 degree test
//   uses the odometry heading, which is all the robot knows.
// - goedeme-ekf: one image per step (Goedemé et al. 2005 tracks at frame rate while driving). Each
//   TrackedFrame has dt = 1 (speed in map units per step; 0 after a failed step, when the
//   robot did not move) and turn_rate = the turn commanded since the previous view, in rad per
//   step (0 on grid databases, where the robot never turns). A tracked method other than
//   goedeme-ekf matches wide-baseline again after a failed vector. The EKF's model (Goedemé et al. 2005 eq. 5) moves
//   along the old heading and then turns, while the robot turns and then drives; after the first turn towards home the
//   turns are small, and so is the mismatch. "Close enough" (Goedemé et al. 2005) is relative_distance < relative_stop.
// - Grid databases: the robot is holonomic (Environment::fixedHeading): its heading is the
//   shown snapshot's, a turn only changes the direction of the translation. A run shown the
//   home snapshot itself stops "at-home-view" (the view is the home view; no method can do better).
//
// Stop reasons (PlaybackRun::stop_reason; why the run ended, not whether it got home, which
// is PlaybackRun::reached against ground truth): stop-rule (the method's own rule: HSV/RHSV
// shouldStop() after the last motion; metric: distance < hsv.dtol; goedeme-ekf:
// relative_stop), step-halved, at-home-view, max-steps, collision (with stop_on_collision),
// blocked, left-area, lost-matches, method-failed; each one's meaning is in stopReasons()
// (playback/run_summary.h; the GUI's playback panel shows it).
//
// - The start pose's roll, pitch and height are kept for the whole run (the robot stays on
//   its terrain); home may be tilted independently (Fang & Lyons 2018 Table 4.2: rolled home image).

#include <optional>
#include <string>
#include <vector>

#include "features/feature_cache.h"
#include "geometry/pose.h"
#include "homing/homing_options.h"
#include "homing/homing_vector.h"
#include "jobs/progress.h"
#include "pipeline/pair_matching.h"
#include "playback/environment.h"
#include "playback/robot.h"  // MotionNoise

namespace hl {

struct PlaybackOptions {
  std::string method = "hsv";  // a registry name (homing/registry.h)
  HomingOptions homing;        // the method's options (presets apply here)
  FeatureOptions features;     // extractor and matcher
  MotionNoise motion;
  int max_steps = 40;          // homing steps (images) per run
  int max_failures = 3;        // consecutive failed vectors before giving up
  double step_length = 0.3;    // m, first drive of bearing-only methods
  double min_step = 0.04;      // m, bearing-only runs stop when the halved step is shorter
  double max_step = 1.0;       // m, longest single drive of any method
  double sonar_step = 0.15;    // m, RHSV's short steps
  double relative_stop = 0.1;  // goedeme-ekf: stop when this share of the first estimate is left
  double reach_radius = 0.5;   // m, a run "reached home" when it stops within this of home's true position
  bool track = false;          // track the start's matches by KLT instead of matching each step
  bool stop_on_collision = true;
  bool keep_tracks = false;     // tracked runs: keep each step's KLT correspondences (the GUI shows them)
  unsigned long long seed = 1;  // motion and sensor noise
  std::string check() const;    // empty if valid (includes the method name and its options)
};

struct PlaybackStep {
  int step = 0;
  Pose pose;                           // true pose when the view was taken (grid: the simulated
                                       // position; the view is the nearest cell's)
  Pose odometry;                       // odometry estimate then (start = true start pose)
  std::string source;                  // grid database: snapshot shown
  HomingVector vector;                 // flags cleared to keep runs small
  int matches = 0;                     // correspondences given to the method
  std::vector<Correspondence> tracks;  // with keep_tracks: a tracked step's KLT correspondences
                                       // (index = the start match); empty when matched afresh
  std::optional<SonarRanges> sonar;    // reading at this step
  std::optional<double> travel;        // rad, robot frame: heading actually driven (RHSV: the valley's)
  double rotate = 0.0;                 // rad, commanded turn (RHSV: net turn of its short steps, wrapped)
  double drive = 0.0;                  // m, commanded drive, < 0 backwards (RHSV: sum of short steps)
  double extract_seconds = 0.0, match_seconds = 0.0;  // wide-baseline matching (step 0: with the home's extraction)
  double track_seconds = 0.0;                         // KLT into this view (tracked runs)
  double method_seconds = 0.0;  // HomingVector::seconds (goedeme-ekf: one EKF update, or the start)
  double seconds = 0.0;         // whole step, wall clock
  bool collided = false;        // the move after this view hit something
  double error = 0.0;           // m, distance to home at this step's pose
};

struct PlaybackRun {
  std::string method;
  std::string environment;  // Environment::describe()
  Pose home, start;
  std::vector<PlaybackStep> steps;
  std::vector<Pose> path;  // every true pose visited, including RHSV's short steps
  Pose final_pose;
  double final_error = 0.0;  // m, planar distance from home where the run stopped
  double path_length = 0.0;  // m, along `path`
  int collisions = 0;
  std::string stop_reason;       // why the run ended: see "Stop reasons" above
  bool reached = false;          // final_error <= reach_radius: ground truth, not the method's opinion
  double reach_radius = 0.5;     // m, PlaybackOptions::reach_radius of the run
  double initial_seconds = 0.0;  // first step's extraction and matching (Goedemé et al.'s 858 ms)
};

// "stop-rule, reached home (0.19 m from home, radius 0.50 m)": the words the CLI and the
// GUI show for a run's outcome, and run.json's "outcome".
std::string outcomeText(const PlaybackRun& run);

// Runs one homing from `start` to the home described by `home` (its view and sensors) and
// `home_pose` (ground truth, only used for errors). The cache may be null. Throws
// std::invalid_argument for invalid options, hl::Cancelled when ctx is cancelled (between
// steps). Progress: the step number out of max_steps.
PlaybackRun runPlayback(const Environment& env, const Observation& home, const Pose& home_pose, const Pose& start,
                        const PlaybackOptions& options, FeatureCache* cache, const JobContext& ctx = {});

}  // namespace hl
