#include "experiments/bearing_only/bearing_only_simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "geometry/angles.h"

namespace hl {

std::string BearingOnlySimOptions::check() const {
  std::ostringstream e;
  if (landmarks < 1 || landmarks > 100000) e << "landmarks must be in [1, 100000]; ";
  if (!(min_distance > 0) || !std::isfinite(min_distance)) e << "min_distance must be positive; ";
  if (!(max_distance >= min_distance) || !std::isfinite(max_distance)) e << "max_distance must be >= min_distance; ";
  if (!(grid_size > 0) || !std::isfinite(grid_size)) e << "grid_size must be positive; ";
  if (!(grid_step > 0) || !std::isfinite(grid_step)) {
    e << "grid_step must be positive; ";
  } else if (grid_size / grid_step > 2000) {
    e << "grid_size / grid_step must be at most 2000 cells; ";
  }
  if (!(compass_sigma >= 0) || !std::isfinite(compass_sigma)) e << "compass_sigma must be >= 0; ";
  if (!(wrong_fraction >= 0 && wrong_fraction <= 1)) e << "wrong_fraction must be in [0, 1]; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

GridLayout bearingOnlyGrid(const BearingOnlySimOptions& o) {
  if (const std::string e = o.check(); !e.empty()) throw std::invalid_argument("BearingOnlySimOptions: " + e);
  GridLayout g;
  const int cells = static_cast<int>(std::lround(o.grid_size / o.grid_step)) + 1;
  g.nx = g.ny = cells;
  g.spacing = {o.grid_step, o.grid_step};
  const double half = 0.5 * (cells - 1) * o.grid_step;
  g.origin = {-half, -half};
  return g;
}

BearingOnlyScenario makeBearingOnlyScenario(const BearingOnlySimOptions& o, std::uint64_t seed) {
  if (const std::string e = o.check(); !e.empty()) throw std::invalid_argument("BearingOnlySimOptions: " + e);
  BearingOnlyScenario s;
  s.options = o;
  s.grid = bearingOnlyGrid(o);
  s.view.kind = SyntheticView::Panorama;
  s.view.points = false;                                  // bearings only
  s.view.min_range = 1e-3;                                // no occlusion: only a landmark on the spot is lost
  s.view.max_range = std::numeric_limits<double>::max();  // and no range limit (Schroeter & Newman 2008)
  s.spec = syntheticViewSpec(s.view);
  // Landmarks at the camera height: elevation 0, so the panorama sees every one of them.
  const double z = s.view.camera_height;
  s.landmarks = randomLandmarks(o.landmarks, {0, 0}, o.min_distance, o.max_distance, z, z, SplitMixRng::mix(seed, 1));
  SyntheticOptions so;
  so.view = s.view;
  so.compass_sigma = o.compass_sigma;
  so.wrong_fraction = o.wrong_fraction;
  so.seed = SplitMixRng::mix(seed, 2);
  const Pose home{};  // the origin, heading 0
  s.home = makeSyntheticPair(s.landmarks, home, home, so);
  return s;
}

void bearingOnlyInput(const BearingOnlyScenario& s, const Eigen::Vector2d& position, SplitMixRng& rng,
                      HomingInput& in) {
  Pose pose;
  pose.x = position.x();
  pose.y = position.y();
  // observe()'s geometry without its image projection: every landmark is at the camera's
  // height and in range, so the panorama sees it and only its bearing matters. This keeps a
  // 51 x 51 field at ~1 us per cell instead of ~1 us per landmark (bearing_only_simulation_test
  // checks that the bearings are observe()'s).
  const Eigen::Matrix3d to_robot = pose.rotation().transpose();
  const Eigen::Vector3d camera = pose.translation() + pose.rotation() * s.spec.mount.position;
  const auto& home = s.home.input;
  in.matches.clear();
  for (size_t k = 0; k < home.matches.size(); ++k) {
    const auto& lm = s.landmarks[static_cast<size_t>(s.home.current_landmark[k])];
    const Eigen::Vector3d ray = to_robot * (lm - camera);
    if (ray.norm() < s.view.min_range) continue;  // standing on the landmark
    Correspondence m;
    m.home = home.matches[k].home;
    m.current.bearing = std::atan2(ray.y(), ray.x());
    m.current.elevation = std::asin(std::clamp(ray.z() / ray.norm(), -1.0, 1.0));
    m.index = home.matches[k].index;
    in.matches.push_back(std::move(m));
  }
  in.home_compass = home.home_compass;
  in.current_compass = wrap(pose.heading + rng.gaussian(s.options.compass_sigma));
}

std::vector<VectorField> computeFields(const BearingOnlyScenario& s, const std::vector<const HomingMethod*>& methods,
                                       std::uint64_t seed, FieldTimes* times, const JobContext& ctx) {
  std::vector<VectorField> fields(methods.size(), emptyField(s.grid));
  if (times) times->seconds.resize(methods.size(), 0.0);
  SplitMixRng rng(seed);
  HomingInput in;
  for (int j = 0; j < s.grid.ny; ++j) {
    ctx.throwIfCancelled();
    for (int i = 0; i < s.grid.nx; ++i) {
      const Eigen::Vector2d p = s.grid.position({i, j});
      if (p.norm() < 1e-9) continue;  // the homing vector at home is not defined (Schroeter & Newman 2008 section 4)
      bearingOnlyInput(s, p, rng, in);
      for (size_t m = 0; m < methods.size(); ++m) {
        const HomingVector v = methods[m]->compute(in);
        if (times) times->seconds[m] += v.seconds;
        if (v.ok()) fields[m].direction[fields[m].index(i, j)] = wrap(v.direction);  // + true heading 0
      }
      if (times) ++times->evaluations;
    }
  }
  return fields;
}

}  // namespace hl
