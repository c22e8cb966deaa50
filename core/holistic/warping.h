#pragma once
// 1D warping (Franz, Schölkopf, Mallot & Bülthoff 1998): the panoramas reduced to their
// horizon ring (the mean of each column), and the current ring predicted from the home's for
// every travel direction, compass turn and distance ratio under the assumption that every
// landmark is at the same distance; the best prediction gives the home direction and the
// turn (docs/algorithms.md 7.5).
//
//   hl::WarpingResult r = hl::warping(home, current, {});   // prepared alike

#include <string>

#include "holistic/panorama.h"

namespace hl {

struct WarpingSearch {
  int direction_steps = 72;  // candidate travel directions
  int compass_steps = 72;    // candidate heading changes
  int distance_steps = 10;   // candidate ratios rho = travel / landmark distance, in (0, max_ratio]
  double max_ratio = 0.9;    // largest rho (1 would put the robot on the landmarks)
  int threads = 0;           // directions searched in parallel; 0 = defaultThreadCount()
  std::string check() const;
};

struct WarpingResult {
  double home_direction = 0.0;  // rad, current robot frame
  double heading_change = 0.0;  // rad, wrap(theta_home - theta_current)
  double ratio = 0.0;           // the best rho
  double score = 0.0;           // its mean squared difference of the rings
  double mean_score = 0.0;      // the same over every candidate (how distinct the best one is)
};

// Throws std::invalid_argument for invalid options or images of different widths.
WarpingResult warping(const HolisticImage& home, const HolisticImage& current, const WarpingSearch& s);

}  // namespace hl
