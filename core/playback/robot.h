#pragma once
// The simulated robot of a playback run: executes "turn, then drive straight" commands in an
// Environment with motion noise, keeps the odometry estimate (the integral of the commands)
// and logs every true pose it reaches.
//
//   hl::Rng rng(seed);
//   hl::Robot robot(env, start, noise, rng);
//   hl::MoveResult m = robot.move(hl::deg2rad(30), 0.4);   // turn 30 deg, then drive 0.4 m
//   if (m.collided) ...;  robot.truth(); robot.odometry(); robot.path();
//
// Noise (playback.h): an executed turn is r (1 + N(0, turn_sigma)) + N(0, turn_bias_sigma),
// an executed drive t (1 + N(0, drive_sigma)); each move draws the turn's two values, then
// the drive's, always (also for zero sigmas or a zero turn), so the stream stays aligned.
// With env.fixedHeading() (grid databases) the robot is holonomic: it translates along
// heading + turn and keeps its heading (true and odometry alike).

#include <string>
#include <vector>

#include "geometry/pose.h"
#include "playback/environment.h"
#include "util/random.h"

namespace hl {

struct MotionNoise {
  double turn_sigma = 0.0;       // relative std of executed turns
  double turn_bias_sigma = 0.0;  // rad, absolute std added to each turn
  double drive_sigma = 0.0;      // relative std of executed drives
  std::string check() const;     // empty if valid, else the offending field
};

class Robot {
 public:
  Robot(const Environment& env, const Pose& start, const MotionNoise& noise, Rng& rng);

  // Turn by `rotate` (rad, CCW, taken the short way: wrapped to (-pi, pi]), then drive `drive` (m, negative =
  // backwards) along the new heading; the drive stops where the environment blocks it.
  MoveResult move(double rotate, double drive);
  // Sets the heading of both the true pose and the odometry (grid databases: the heading
  // of the snapshot shown, which the directions refer to).
  void setHeading(double heading);

  const Pose& truth() const { return truth_; }
  const Pose& odometry() const { return odometry_; }
  const std::vector<Pose>& path() const { return path_; }  // start, then the pose after every move

 private:
  const Environment& env_;
  MotionNoise noise_;
  Rng& rng_;
  Pose truth_, odometry_;
  std::vector<Pose> path_;
};

// Planar length of a pose sequence.
double pathLength(const std::vector<Pose>& path);

}  // namespace hl
