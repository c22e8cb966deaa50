#include "playback/playback.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "homing/goedeme_tracker.h"
#include "homing/hsv.h"
#include "homing/registry.h"
#include "homing/rhsv.h"
#include "jobs/timing.h"
#include "nav/sonar_histogram.h"
#include "pipeline/test_views.h"
#include "playback/home_matcher.h"
#include "playback/match_tracker.h"

namespace hl {

namespace {

using Clock = std::chrono::steady_clock;
bool positiveFinite(double v) { return std::isfinite(v) && v > 0; }

double planarDistance(const Pose& a, const Pose& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// A vector as logged: everything but the per-match flags.
HomingVector withoutFlags(HomingVector v) {
  v.flags.clear();
  v.flags.shrink_to_fit();
  return v;
}

// What one motion phase did, for the step record and the run's stop rules.
struct Motion {
  double rotate = 0.0, drive = 0.0;
  std::optional<double> travel;
  bool collided = false, left_area = false, blocked = false;
};

// DID's views a short step away. On a grid database, the shown cell's neighbours; in a world,
// two test steps (ahead and to the left) rendered at the true pose: the robot steps out and
// back, collisions ignored, sensors drawn from a stream of their own so the run's stays aligned.
std::vector<TestView> testViews(const Environment& env, const Observation& obs, const Pose& truth, double step,
                                unsigned long long seed, int k) {
  if (const auto* grid = dynamic_cast<const GridEnvironment*>(&env)) {
    const Snapshot* s = grid->dataset().find(obs.source);
    return s ? gridTestViews(grid->dataset(), *s, obs.view.spec.name) : std::vector<TestView>{};
  }
  Rng rng(hashCombine(hashCombine(seed, 0x74657374ULL), static_cast<unsigned long long>(k)));  // "test"
  std::vector<TestView> out;
  for (const Eigen::Vector2d& d : {Eigen::Vector2d(step, 0), Eigen::Vector2d(0, step)}) {
    Pose p = truth;
    p.x += std::cos(truth.heading) * d.x() - std::sin(truth.heading) * d.y();
    p.y += std::sin(truth.heading) * d.x() + std::cos(truth.heading) * d.y();
    out.push_back({env.observe(p, rng).view, d, 0.0});
  }
  return out;
}

void record(Motion& m, const MoveResult& r) {
  m.collided = m.collided || r.collided;
  m.left_area = m.left_area || r.left_area;
}

// Algorithm 2 lines 9-12: the travel direction is the sonar histogram's admissible heading
// closest to the goal g_a a (plus pi when d < 0); drive one short step along it, re-read the
// sonar, choose again, until the point of the HSV motion is reached or g_d |d| (at most
// max_step) has been covered. The point is kept in the odometry frame, so each re-choice
// after a detour aims at it. The body follows HSV: for d >= 0 it faces the travel direction
// and drives forwards, for d < 0 it faces away from it and drives backwards (the sonar ring
// covers the rear), so on level free ground RHSV moves, and ends facing, as HSV does.
Motion rhsvDrive(const HomingVector& v, const HomingInput& in, const RhsvOptions& ro, const PlaybackOptions& o,
                 const Environment& env, Robot& robot, Rng& rng) {
  Motion m;
  if (!v.heading_change || !v.distance) return m;  // an ok RHSV vector has both
  const double a = *v.heading_change;
  const bool backwards = std::cos(v.direction - a) < 0;  // d < 0: direction is a + pi
  const double goal_robot = wrap(ro.hsv.g_a * a + (backwards ? kPi : 0.0));
  const double total = std::min(ro.hsv.g_d * std::abs(*v.distance), o.max_step);
  // The point the HSV motion would reach, in the odometry frame: after a detour the robot
  // re-aims at it (Fang & Lyons section 3.3: "until the point is reached or d has been travelled").
  const Pose start_odometry = robot.odometry();
  const double goal_x = start_odometry.x + total * std::cos(start_odometry.heading + goal_robot);
  const double goal_y = start_odometry.y + total * std::sin(start_odometry.heading + goal_robot);
  std::optional<SonarRanges> sonar = in.sonar;
  double covered = 0.0;
  bool first = true;
  while (covered < total - 1e-9) {
    std::optional<double> heading;
    if (first) {
      heading = rhsvTravelHeading(v, in, ro);
    } else {
      const Pose here = robot.odometry();
      if (std::hypot(goal_x - here.x, goal_y - here.y) < 0.5 * o.sonar_step) break;  // the point is reached
      const double goal_now = wrap(std::atan2(goal_y - here.y, goal_x - here.x) - here.heading);
      heading = sonar ? SonarHistogram(in.sonar_config, *sonar, ro.sonar).chooseHeading(goal_now) : goal_now;
    }
    if (!heading) {
      m.blocked = true;
      break;
    }
    if (first) m.travel = *heading;
    first = false;
    const double len = std::min(o.sonar_step, total - covered);
    const double turn = backwards ? wrap(*heading + kPi) : *heading;
    const MoveResult r = robot.move(turn, backwards ? -len : len);
    m.rotate += turn;
    covered += len;
    record(m, r);
    if (r.collided || r.left_area) break;
    sonar = env.sonar(robot.truth(), rng);
  }
  m.drive = backwards ? -covered : covered;
  return m;
}

Motion turnAndDrive(Robot& robot, double rotate, double drive) {
  Motion m;
  m.rotate = rotate;
  m.drive = drive;
  m.travel = drive >= 0 ? wrap(rotate) : wrap(rotate + kPi);
  record(m, robot.move(rotate, drive));
  return m;
}

}  // namespace

std::string PlaybackOptions::check() const {
  std::ostringstream e;
  if (const std::string s = checkMethodOptions(method, homing); !s.empty())
    e << "method " << method << ": " << s << "; ";
  if (const std::string s = features.check(); !s.empty()) e << "features: " << s << "; ";
  if (const std::string s = motion.check(); !s.empty()) e << s << "; ";
  if (max_steps < 1) e << "max_steps must be >= 1; ";
  if (max_failures < 1) e << "max_failures must be >= 1; ";
  if (!positiveFinite(step_length)) e << "step_length must be positive; ";
  if (!positiveFinite(min_step)) e << "min_step must be positive; ";
  if (!positiveFinite(max_step)) e << "max_step must be positive; ";
  if (!positiveFinite(sonar_step)) e << "sonar_step must be positive; ";
  if (!(relative_stop >= 0) || !std::isfinite(relative_stop)) e << "relative_stop must be >= 0; ";
  if (!positiveFinite(reach_radius)) e << "reach_radius must be positive; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

PlaybackRun runPlayback(const Environment& env, const Observation& home, const Pose& home_pose, const Pose& start,
                        const PlaybackOptions& options, FeatureCache* cache, const JobContext& ctx) {
  if (const std::string e = options.check(); !e.empty()) throw std::invalid_argument("PlaybackOptions: " + e);
  const MotionKind kind = methodInfo(options.method).motion;  // throws for an unknown method
  const bool needs_test_views = methodInfo(options.method).test_views;
  if (kind == MotionKind::HeadingOnly)
    throw std::invalid_argument("method '" + options.method +
                                "' is a visual compass (heading change only) and cannot drive home; try minwarping");
  const bool tracked = kind == MotionKind::Structure || options.track;
  std::unique_ptr<HomingMethod> method;
  std::optional<GoedemeTracker> ekf;
  if (kind == MotionKind::Structure)
    ekf.emplace(options.homing.goedeme_ekf);
  else
    method = makeMethod(options.method, options.homing);
  const HsvOptions& hsv = kind == MotionKind::StereoSonar ? options.homing.rhsv.hsv : options.homing.hsv;

  PlaybackRun run;
  run.method = options.method;
  run.environment = env.describe();
  run.home = home_pose;
  run.start = start;
  Rng rng(options.seed);
  Robot robot(env, start, options.motion, rng);
  const HomeMatcher matcher(home.view, options.features, cache);
  MatchTracker tracker(home.view.spec);

  std::optional<double> previous_distance, previous_world_direction;
  double step_length = options.step_length, previous_rotate = 0.0;
  bool moved_since_view = true;
  int failures = 0;
  for (int k = 0; k < options.max_steps && run.stop_reason.empty(); ++k) {
    ctx.throwIfCancelled();
    ctx.report(static_cast<double>(k) / options.max_steps,
               "step " + std::to_string(k + 1) + " of " + std::to_string(options.max_steps));
    const auto t_step = Clock::now();
    const Observation obs = env.observe(robot.truth(), rng);
    if (env.fixedHeading()) robot.setHeading(obs.view_pose.heading);
    PlaybackStep s;
    s.step = k;
    s.pose = robot.truth();
    s.odometry = robot.odometry();
    s.source = obs.source;
    s.sonar = obs.sonar;
    s.error = planarDistance(s.pose, home_pose);

    HomingInput in;
    in.home_tilt = home.imu;
    in.current_tilt = obs.imu;
    in.home_compass = home.compass;
    in.current_compass = obs.compass;
    in.sonar = obs.sonar;
    in.sonar_config = env.sonarConfig();
    in.previous_distance = previous_distance;
    in.step = k;
    if (home.view.spec.kind == ViewKind::Panorama && obs.view.spec.kind == ViewKind::Panorama) {
      in.home_panorama = home.view;  // the whole-image methods compare the images themselves
      in.current_panorama = obs.view;
      if (needs_test_views) in.test_views = testViews(env, obs, s.pose, options.homing.did.test_step, options.seed, k);
    }
    // Wide-baseline matching every step, or once per tracked run (again while a tracked
    // method has not started: nothing else can start it).
    const bool started = tracked && tracker.started() && (ekf ? ekf->started() : failures == 0);
    TrackedFrame frame;
    if (!started) {
      const HomeMatcher::Result m = matcher.match(obs.view);
      in.matches = m.correspondences;
      s.extract_seconds = m.extract_seconds + (k == 0 ? matcher.homeExtractSeconds() : 0.0);
      s.match_seconds = m.match_seconds;
      if (k == 0) run.initial_seconds = s.extract_seconds + s.match_seconds;
      if (tracked) {
        const auto t = Clock::now();
        tracker.start(obs.view, in.matches);
        s.track_seconds = secondsSince(t);
      }
    } else {
      const auto t = Clock::now();
      MatchTracker::Frame f = tracker.step(obs.view, previous_rotate);
      s.track_seconds = secondsSince(t);
      in.matches = std::move(f.correspondences);
      if (options.keep_tracks) s.tracks = in.matches;
      // One time unit per step (the EKF's speed is per step); none when the robot stayed put
      // (a failed step), so the constant-velocity model predicts no motion that did not happen.
      frame.dt = moved_since_view ? 1.0 : 0.0;
      frame.turn_rate = previous_rotate;  // rad per step: the turn commanded since the last view
      frame.bearings = std::move(f.bearings);
    }

    HomingVector v;
    if (ekf) {
      const auto t = Clock::now();
      if (!started) {
        v = ekf->start(in);
      } else {
        ekf->step(frame);
        v = ekf->current();
      }
      v.seconds = secondsSince(t);
      v.used = countUsed(v.flags);
    } else {
      v = method->compute(in);
    }
    s.vector = withoutFlags(v);
    s.matches = static_cast<int>(in.matches.size());
    s.method_seconds = v.seconds;

    auto finish = [&](const std::string& reason) {
      s.seconds = secondsSince(t_step) + (k == 0 ? matcher.homeExtractSeconds() : 0.0);
      run.steps.push_back(s);
      if (!reason.empty()) run.stop_reason = reason;
    };
    if (!obs.source.empty() && obs.source == home.source) {  // a grid run showing the home snapshot itself
      finish("at-home-view");
      break;
    }
    if (!v.ok()) {  // the robot stays where it is; a run gives up after max_failures in a row
      // "lost-matches" only when matching itself came up short; matches the method could not
      // use (no depth, filtered as near) are the method's failure.
      bool unusable = false;
      for (const auto& f : v.flags) unusable = unusable || f.has(MatchFlag::NoDepth) || f.has(MatchFlag::FilteredNear);
      const bool lost = v.status == HomingStatus::TooFewMatches && !unusable;
      finish(++failures >= options.max_failures ? (lost ? "lost-matches" : "method-failed") : "");
      previous_rotate = 0.0;
      moved_since_view = false;
      continue;
    }
    failures = 0;
    if (v.distance) previous_distance = v.distance;

    // Why the method says stop ("" = go on): its own rule, or the halved step.
    std::string stop;
    if ((kind == MotionKind::StereoStep || kind == MotionKind::StereoSonar) && shouldStop(v, hsv)) stop = "stop-rule";
    if (kind == MotionKind::Metric && v.distance && *v.distance < options.homing.hsv.dtol) stop = "stop-rule";
    if (kind == MotionKind::Structure && v.relative_distance && *v.relative_distance < options.relative_stop)
      stop = "stop-rule";
    if (kind == MotionKind::BearingOnly || kind == MotionKind::Structure) {
      // The robot knows its heading only from odometry; a turn of more than 90 degrees of
      // the direction in that frame means it has passed home.
      const double world = wrap(robot.odometry().heading + v.direction);
      if (previous_world_direction && std::abs(wrap(world - *previous_world_direction)) > kPi / 2) step_length *= 0.5;
      previous_world_direction = world;
      if (stop.empty() && step_length < options.min_step) stop = "step-halved";
    }
    // Algorithms 1 and 2 are do-while loops: the last comparison's motion is still executed
    // before the loop condition ends the run. The other controllers stop without moving.
    const bool move_then_stop = kind == MotionKind::StereoStep || kind == MotionKind::StereoSonar;
    if (!stop.empty() && !move_then_stop) {
      finish(stop);
      break;
    }

    Motion m;
    switch (kind) {
      case MotionKind::StereoStep: {
        const HsvMotion hm = hsvMotion(v, hsv);
        m = turnAndDrive(robot, hm.rotate, std::clamp(hm.forward, -options.max_step, options.max_step));
        break;
      }
      case MotionKind::StereoSonar: m = rhsvDrive(v, in, options.homing.rhsv, options, env, robot, rng); break;
      case MotionKind::Metric:
        m = turnAndDrive(robot, v.direction, std::min(v.distance.value_or(step_length), options.max_step));
        break;
      case MotionKind::BearingOnly:
      case MotionKind::HeadingOnly:  // refused above
      case MotionKind::Structure: m = turnAndDrive(robot, v.direction, std::min(step_length, options.max_step)); break;
    }
    s.rotate = wrap(m.rotate);  // net turn (RHSV's short-step turns can add up past 180 degrees)
    s.drive = m.drive;
    s.travel = m.travel;
    s.collided = m.collided;
    // A grid database never turns the robot: its views all have the database's heading.
    previous_rotate = env.fixedHeading() ? 0.0 : s.rotate;
    moved_since_view = true;
    if (m.collided) ++run.collisions;
    if (m.collided && options.stop_on_collision)
      finish("collision");
    else if (m.left_area)
      finish("left-area");
    else if (m.blocked)
      finish("blocked");
    else
      finish(stop);
  }
  if (run.stop_reason.empty()) run.stop_reason = "max-steps";
  run.path = robot.path();
  run.final_pose = robot.truth();
  run.final_error = planarDistance(run.final_pose, home_pose);
  run.path_length = pathLength(run.path);
  run.reach_radius = options.reach_radius;
  run.reached = run.final_error <= options.reach_radius;
  ctx.report(1.0, "done");
  return run;
}

std::string outcomeText(const PlaybackRun& run) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  o << run.stop_reason << ", " << (run.reached ? "reached home" : "not home") << " (" << run.final_error
    << " m from home, radius " << run.reach_radius << " m)";
  return o.str();
}

}  // namespace hl
