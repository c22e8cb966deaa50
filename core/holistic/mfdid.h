#pragma once
// MFDID, matched-filter descent in image distances (Möller & Vardy 2006): the gradient of the
// squared image distance E = 1/2 sum (I_c - I_h)^2 at the current place, predicted from the
// current image alone by the image change a small step would cause if every landmark were at
// the same distance, so no test steps are needed (docs/algorithms.md 7.3). The current view
// must first be turned to the home's orientation (compass or RIDF).
//
//   hl::HolisticImage aligned = hl::alignToHome(current, heading_change);
//   double d = hl::mfdidDirection(home, aligned);   // rad, home frame: the way home

#include "holistic/panorama.h"

namespace hl {

// The current image turned into the home's orientation, given heading_change =
// wrap(theta_home - theta_current), rounded to whole columns; `applied` gets the rounded turn.
HolisticImage alignToHome(const HolisticImage& current, double heading_change, double* applied = nullptr);

struct MfdidGradient {
  double gx = 0.0, gy = 0.0;  // dE/dx, dE/dy in the home frame (arbitrary scale)
  double direction() const;   // atan2(-gy, -gx): the way down, home frame
};

// Both prepared alike, `current` aligned to the home. Throws std::invalid_argument if sizes differ.
MfdidGradient mfdidGradient(const HolisticImage& home, const HolisticImage& aligned_current);

}  // namespace hl
