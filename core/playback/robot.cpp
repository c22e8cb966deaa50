#include "playback/robot.h"

#include <cmath>
#include <sstream>

namespace hl {

std::string MotionNoise::check() const {
  std::ostringstream e;
  if (!(turn_sigma >= 0) || !std::isfinite(turn_sigma)) e << "motion.turn_sigma must be >= 0; ";
  if (!(turn_bias_sigma >= 0) || !std::isfinite(turn_bias_sigma)) e << "motion.turn_bias_sigma must be >= 0; ";
  if (!(drive_sigma >= 0) || !std::isfinite(drive_sigma)) e << "motion.drive_sigma must be >= 0; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

Robot::Robot(const Environment& env, const Pose& start, const MotionNoise& noise, Rng& rng)
    : env_(env), noise_(noise), rng_(rng), truth_(start), odometry_(start), path_{start} {}

MoveResult Robot::move(double rotate, double drive) {
  rotate = wrap(rotate);  // the short way round: turn noise scales with the turn
  const double turn_rel = rng_.gaussian(noise_.turn_sigma), turn_abs = rng_.gaussian(noise_.turn_bias_sigma);
  const double drive_rel = rng_.gaussian(noise_.drive_sigma);
  const double turned = rotate * (1.0 + turn_rel) + turn_abs, driven = drive * (1.0 + drive_rel);
  const bool fixed = env_.fixedHeading();

  const double odo_dir = wrap(odometry_.heading + rotate);
  odometry_.x += drive * std::cos(odo_dir);
  odometry_.y += drive * std::sin(odo_dir);
  if (!fixed) odometry_.heading = odo_dir;

  const double dir = wrap(truth_.heading + turned);
  Pose target = truth_;
  if (!fixed) target.heading = dir;
  target.x += driven * std::cos(dir);
  target.y += driven * std::sin(dir);
  Pose turned_pose = truth_;
  turned_pose.heading = target.heading;  // turning in place never collides: the robot is a disc
  MoveResult r = env_.move(turned_pose, target);
  truth_ = r.pose;
  path_.push_back(truth_);
  return r;
}

void Robot::setHeading(double heading) {
  truth_.heading = heading;
  odometry_.heading = heading;
}

double pathLength(const std::vector<Pose>& path) {
  double len = 0;
  for (size_t k = 1; k < path.size(); ++k) len += std::hypot(path[k].x - path[k - 1].x, path[k].y - path[k - 1].y);
  return len;
}

}  // namespace hl
