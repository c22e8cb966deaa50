#include <cmath>
#include <sstream>
#include <stdexcept>

#include "playback/environment.h"

namespace hl {

namespace {

bool positiveAndFinite(double v) { return std::isfinite(v) && v > 0; }

// Obstacles farther than this outside the open area are left out of the plotted extent
// (the field world's landmarks reach 20 m; its open area is 7 m wide).
constexpr double kExtentMargin = 3.0;  // m

}  // namespace

std::string WorldEnvironmentOptions::check() const {
  std::ostringstream e;
  if (!(noise.imu_sigma >= 0) || !std::isfinite(noise.imu_sigma)) e << "noise.imu_sigma must be >= 0; ";
  if (!(noise.compass_sigma >= 0) || !std::isfinite(noise.compass_sigma)) e << "noise.compass_sigma must be >= 0; ";
  if (!(noise.sonar_sigma >= 0) || !std::isfinite(noise.sonar_sigma)) e << "noise.sonar_sigma must be >= 0; ";
  if (render.supersample < 1 || render.supersample > 16) e << "render.supersample must be in 1..16; ";
  if (render.threads < 0) e << "render.threads must be >= 0; ";
  if (!(robot_radius >= 0) || !std::isfinite(robot_radius)) e << "robot_radius must be >= 0; ";
  if (!positiveAndFinite(robot_height)) e << "robot_height must be positive; ";
  if (!positiveAndFinite(collision_step)) e << "collision_step must be positive; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

WorldEnvironment::WorldEnvironment(World world, ViewSpec spec, WorldEnvironmentOptions options)
    : world_(std::move(world)), spec_(std::move(spec)), options_(std::move(options)) {
  if (const std::string e = spec_.check(); !e.empty())
    throw std::invalid_argument("WorldEnvironment: view '" + spec_.name + "': " + e);
  if (const std::string e = options_.check(); !e.empty()) throw std::invalid_argument("WorldEnvironment: " + e);
  obstacles_ = obstacleFootprints(world_, options_.robot_height);
}

Observation WorldEnvironment::observe(const Pose& true_pose, Rng& rng) const {
  Observation o;
  o.view = render(world_, spec_, true_pose, options_.render);
  o.imu = simulateImu(true_pose, options_.noise, rng);
  o.compass = simulateCompass(true_pose, options_.noise, rng);
  o.sonar = simulateSonar(world_, true_pose, sonarConfig(), options_.noise, rng);
  o.view_pose = true_pose;
  return o;
}

std::optional<SonarRanges> WorldEnvironment::sonar(const Pose& true_pose, Rng& rng) const {
  return simulateSonar(world_, true_pose, sonarConfig(), options_.noise, rng);
}

bool WorldEnvironment::blocked(const Eigen::Vector2d& p) const {
  return discHits(obstacles_, p, options_.robot_radius);
}

MoveResult WorldEnvironment::move(const Pose& from, const Pose& to) const {
  MoveResult r;
  r.pose = to;
  const auto stop =
      sweepDisc(obstacles_, {from.x, from.y}, {to.x, to.y}, options_.robot_radius, options_.collision_step);
  if (stop) {
    r.pose.x = stop->x();
    r.pose.y = stop->y();
    r.collided = true;
  }
  return r;
}

Eigen::AlignedBox2d WorldEnvironment::extent() const {
  Eigen::AlignedBox2d near = world_.open_area;
  near.extend(world_.open_area.min() - Eigen::Vector2d(kExtentMargin, kExtentMargin));
  near.extend(world_.open_area.max() + Eigen::Vector2d(kExtentMargin, kExtentMargin));
  Eigen::AlignedBox2d box = world_.open_area;
  for (const Footprint& f : obstacles_)
    for (const auto& [a, b] : outline(f))
      for (const Eigen::Vector2d& p : {a, b})
        if (near.contains(p)) box.extend(p);
  return box;
}

std::vector<MapSegment> WorldEnvironment::map() const {
  std::vector<MapSegment> m;
  for (const Footprint& f : obstacles_)
    for (const auto& [a, b] : outline(f)) m.push_back({a, b});
  return m;
}

std::string WorldEnvironment::describe() const {
  return "world " + world_.name + " (seed " + std::to_string(world_.seed) + ")";
}

}  // namespace hl
