#pragma once
// Procedural surface textures: hash-based value-noise fBm for tone and brightness, plus
// two layers of coloured shapes (discs, rectangles, rings, bars) for blobs, corners and
// edges. Everything is a pure function of (material, surface coordinates in metres), so
// the same surface point looks the same from every view and on every thread.
//
// `footprint` is the size in metres of the surface patch one sample covers; octaves and
// shapes smaller than it fade to their mean (prefiltering), which together with
// supersampling keeps distant and grazing surfaces free of aliasing.
//
//   cv::Vec3f bgr = hl::textureColour(material, {a, b}, 0.004);

#include <Eigen/Core>
#include <opencv2/core/matx.hpp>

#include "sim/material.h"

namespace hl {

cv::Vec3f textureColour(const Material& m, const Eigen::Vector2d& uv, double footprint);

// BGR 0..255 of hue (degrees), saturation and value in [0, 1].
cv::Vec3f hsvToBgr(double hue_deg, double sat, double val);

}  // namespace hl
