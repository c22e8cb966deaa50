#pragma once
// CPU ray casting of any ViewSpec from any robot pose (with roll, pitch and height).
//
// The camera's rays in the robot frame are exactly ViewSpec::ray at sub-pixel positions,
// taken to the world by Pose::rotation() from the camera centre
// Pose::robotToWorld(spec.mount.position); world frame Z up.
//
// Output: image CV_8UC3 BGR of spec.imageSize(), colour averaged over supersample x
// supersample samples per pixel (antialiasing); depth CV_32FC1 metres when
// spec.has_depth(), taken from one ray through the pixel centre (exact geometry):
// along the optical axis for pinhole kinds, range along the ray for panorama and
// omni-raw, 0 where nothing was hit (sky) or the pixel is outside the omni ring.
// Rows are independent, so the bytes are identical for any thread count.
//
//   hl::World lab = hl::makeWorld("lab");
//   hl::View v = hl::render(lab, hl::simStripSpec(), hl::Pose{.x = 0.5, .heading = 0.3});

#include "dataset/view.h"
#include "geometry/pose.h"
#include "sim/world.h"

namespace hl {

struct RenderOptions {
  int supersample = 2;  // N x N samples per pixel (antialiasing), 1..16
  int threads = 0;      // rows rendered in parallel; 0 = defaultThreadCount()
};

// Throws std::invalid_argument for an inconsistent spec (ViewSpec::check), a non-finite
// pose or a supersample outside 1..16.
View render(const World& w, const ViewSpec& spec, const Pose& robot_pose, const RenderOptions& opt = {});

}  // namespace hl
