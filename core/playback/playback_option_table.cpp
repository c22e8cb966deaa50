#include "playback/playback_option_table.h"

#include "homing/registry.h"
#include "util/option_builders.h"

namespace hl {

namespace {

const char* const kOurs = "HomingLab";
constexpr long long kIntMax = std::numeric_limits<int>::max();

OptionTable<PlaybackOptions> makeTable() {
  OptionTable<PlaybackOptions> t;
  OptionTableBuilder<PlaybackOptions> b(t, "playback");
  b.choice("method", HL_OPTION(o.method), drivableMethodNames(),
           {.help = "homing method (docs/methods.md)", .source = kOurs, .flag = "--method", .label = "Method"});
  b.integer("max_steps", HL_OPTION(o.max_steps),
            {.help = "homing steps (views) at most", .source = kOurs, .flag = "--max-steps", .label = "Max steps"}, 1,
            100000);
  b.integer("max_failures", HL_OPTION(o.max_failures),
            {.help = "consecutive failed vectors before giving up",
             .source = kOurs,
             .flag = "--max-failures",
             .label = "Max failures in a row"},
            1, 100000);
  b.metres("step_length_m", HL_OPTION(o.step_length),
           {.help = "first drive of bearing-only methods",
            .source = kOurs,
            .flag = "--step-length",
            .label = "Step length"});
  b.metres("min_step_m", HL_OPTION(o.min_step),
           {.help = "bearing-only runs stop when the halved step is shorter",
            .source = kOurs,
            .flag = "--min-step",
            .label = "Min step"});
  b.metres("max_step_m", HL_OPTION(o.max_step),
           {.help = "longest single drive of any method", .source = kOurs, .flag = "--max-step", .label = "Max step"});
  b.metres("sonar_step_m", HL_OPTION(o.sonar_step),
           {.help = "RHSV's short steps between sonar readings",
            .source = "Fang & Lyons 2018, Algorithm 2",
            .flag = "--sonar-step",
            .label = "Sonar step (RHSV)"});
  b.number("relative_stop", HL_OPTION(o.relative_stop),
           {.help = "goedeme-ekf: stop when this share of the first distance estimate is left",
            .source = kOurs,
            .flag = "--relative-stop",
            .label = "Relative stop (goedeme-ekf)"},
           0);
  b.metres("reach_radius_m", HL_OPTION(o.reach_radius),
           {.help = "a run reached home when it stops within this of home's true position",
            .source = kOurs,
            .flag = "--reach-radius",
            .label = "Reach radius"});
  b.flag("track", HL_OPTION(o.track),
         {.help = "track the start's matches by KLT instead of matching every view",
          .source = "Goedemé et al. 2005, IV-B",
          .flag = "--track,!--no-track",
          .label = "Track matches (KLT)"});
  b.flag("stop_on_collision", HL_OPTION(o.stop_on_collision),
         {.help = "end the run at the first collision",
          .source = kOurs,
          .flag = "--stop-on-collision,!--keep-going",
          .label = "Stop on collision"});
  b.integer("seed", HL_OPTION(o.seed),
            {.help = "seed of the motion and sensor noise", .source = kOurs, .flag = "--seed", .label = "Seed"}, 0,
            kIntMax);
  OptionTableBuilder<PlaybackOptions> m(t, "motion");
  m.number("turn_sigma", HL_OPTION(o.motion.turn_sigma),
           {.help = "relative std of executed turns",
            .source = kOurs,
            .flag = "--turn-noise",
            .label = "Turn noise (relative)"},
           0);
  m.degrees("turn_bias_deg", HL_OPTION(o.motion.turn_bias_sigma),
            {.help = "std added to each executed turn",
             .source = kOurs,
             .flag = "--turn-bias-deg",
             .label = "Turn bias noise"});
  m.number("drive_sigma", HL_OPTION(o.motion.drive_sigma),
           {.help = "relative std of executed drives",
            .source = kOurs,
            .flag = "--drive-noise",
            .label = "Drive noise (relative)"},
           0);
  return t;
}

}  // namespace

const OptionTable<PlaybackOptions>& playbackOptionTable() {
  static const OptionTable<PlaybackOptions> t = makeTable();
  return t;
}

const OptionTable<WorldEnvironmentOptions>& worldEnvironmentOptionTable() {
  static const OptionTable<WorldEnvironmentOptions> table = [] {
    OptionTable<WorldEnvironmentOptions> t;
    OptionTableBuilder<WorldEnvironmentOptions> b(t, "world");
    b.degrees("imu_noise_deg", HL_OPTION(o.noise.imu_sigma),
              {.help = "IMU roll/pitch noise standard deviation", .flag = "--imu-noise"}, 0, 90);
    b.degrees("compass_noise_deg", HL_OPTION(o.noise.compass_sigma),
              {.help = "compass noise standard deviation", .flag = "--compass-noise"}, 0, 180);
    b.metres("sonar_noise_m", HL_OPTION(o.noise.sonar_sigma),
             {.help = "sonar noise standard deviation", .flag = "--sonar-noise"});
    b.integer("supersample", HL_OPTION(o.render.supersample),
              {.help = "antialiasing: NxN samples per pixel", .flag = "--supersample"}, 1, 16);
    b.integer("threads", HL_OPTION(o.render.threads),
              {.help = "render threads (0 = all cores); results do not depend on it", .flag = "--threads"}, 0, 4096);
    b.metres(
        "robot_radius_m", HL_OPTION(o.robot_radius),
        {.help = "the robot's disc for collisions", .source = "Pioneer 3-AT: about 0.26 m", .flag = "--robot-radius"});
    b.metres("robot_height_m", HL_OPTION(o.robot_height),
             {.help = "obstacles lower than this are hit; higher ones pass over"});
    b.metres("collision_step_m", HL_OPTION(o.collision_step),
             {.help = "resolution of the collision sweep along a move"}, 1e-4);
    return t;
  }();
  return table;
}

const OptionTable<RouteFollowOptions>& routeOptionTable() {
  static const OptionTable<RouteFollowOptions> table = [] {
    OptionTable<RouteFollowOptions> t;
    OptionTableBuilder<RouteFollowOptions> b(t, "route");
    b.metres("spacing_m", HL_OPTION(o.spacing),
             {.help = "distance between the route's snapshots along the waypoints",
              .source = kOurs,
              .flag = "--snapshot-spacing"},
             1e-3);
    b.metres("step_length_m", HL_OPTION(o.step_length),
             {.help = "drive per step", .source = kOurs, .flag = "--step-length"}, 1e-3);
    b.integer("max_steps", HL_OPTION(o.max_steps),
              {.help = "steps (views) at most", .source = kOurs, .flag = "--max-steps"}, 1, 100000);
    b.metres(
        "end_radius_m", HL_OPTION(o.end_radius),
        {.help = "the end is reached within this of the route's last pose", .source = kOurs, .flag = "--end-radius"},
        1e-3);
    b.metres("lost_distance_m", HL_OPTION(o.lost_distance),
             {.help = "the run ends when the robot is farther than this from the route",
              .source = kOurs,
              .flag = "--lost-distance"},
             1e-3);
    return t;
  }();
  return table;
}

}  // namespace hl
