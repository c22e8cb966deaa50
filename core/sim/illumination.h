#pragma once
// A change of the light between the home and the current view, applied to a rendered
// image (the renderer itself has no lights: surfaces show their texture). Global changes
// scale or bend the grey levels; a side light brightens the panorama towards one bearing
// and darkens it opposite, as a low sun or a window would. Feature descriptors are built to
// ignore the first kind; image differences see both (docs/evaluation.md, "holistic-sweep").
//
//   hl::relight(view, hl::illuminationByName("side"));

#include <optional>
#include <string>
#include <vector>

#include "dataset/view.h"

namespace hl {

// A level v in [0, 1] becomes v^gamma * gain * (1 + side cos(bearing - side_bearing)), saturating.
struct Illumination {
  double gain = 1.0;          // every level times this
  double gamma = 1.0;         // v^gamma first
  double side = 0.0;          // panoramas: times 1 + side cos(bearing - side_bearing)
  double side_bearing = 0.0;  // rad, robot frame
};

// "none", "dim" (gain 0.6), "bright" (gain 1.4), "gamma" (1.8), "side" (0.4 towards bearing 0).
std::vector<std::string> illuminationNames();
std::optional<Illumination> illuminationByName(const std::string& name);

// Changes an 8-bit image in place (grey or BGR, saturating at 255); the side term only on
// panoramas. Throws std::invalid_argument for other image types.
void relight(View& view, const Illumination& light);

}  // namespace hl
