#pragma once
// MinWarping (Möller, Krzykawski & Gerstmayr 2010): for every candidate direction of travel
// and compass turn, each home column is matched to the best current column the movement
// allows (at the vertical scale that column pair implies), and the pair of parameters with
// the smallest sum of these minima wins. No equal-distance assumption, no compass needed
// (docs/algorithms.md 7.4).
//
//   hl::MinWarpingResult r = hl::minWarping(home, current, {});   // home and current prepared alike
//   drive(r.home_direction);  // rad, current robot frame

#include <string>
#include <vector>

#include "holistic/panorama.h"

namespace hl {

struct MinWarpingSearch {
  int direction_steps = 96;              // candidate directions of travel (n_alpha); divides the columns
  int compass_steps = 96;                // candidate heading changes (n_psi); divides the columns
  int scale_planes = 9;                  // vertical magnifications sigma, log-spaced in [1/max_scale, max_scale]
  double max_scale = 2.0;                // largest magnification
  int threads = 0;                       // directions searched in parallel; 0 = defaultThreadCount()
  std::string check(int columns) const;  // empty if valid for images of `columns` columns
};

struct MinWarpingResult {
  double home_direction = 0.0;  // rad, current robot frame
  double heading_change = 0.0;  // rad, wrap(theta_home - theta_current)
  double score = 0.0;           // the best parameters' sum of column distances
  double mean_score = 0.0;      // mean over every parameter pair (how distinct the best one is)
};

// Home and current must be prepared with the same options. Throws std::invalid_argument for
// invalid options or images of different sizes.
MinWarpingResult minWarping(const HolisticImage& home, const HolisticImage& current, const MinWarpingSearch& s);

}  // namespace hl
