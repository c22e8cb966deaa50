#pragma once
// RGB-D frames with a pose file: color/N.png, depth/N.pgm (or depth/N.png), 16-bit, and
// pose.txt with one "tx ty tz qx qy qz qw" line per frame N = 1, 2, ... (camera-to-world,
// quaternion w last). The calibration is required, from camera.yaml or the options (which win):
//
//   intrinsics: {fx: 518.0, fy: 519.0, cx: 325.5, cy: 253.5}   # fy < 0: rows run upwards (ICL-NUIM)
//   depth_scale_m: 0.001                                       # metres per depth unit
//   world: y-down        # pose.txt's world frame: y-down (camera-style, default) or z-up
//
// Poses map to robot poses as import_camera_pose.h says; the frames form one route set named
// after the folder, ids f_1, f_2, ...
//
//   hl::Dataset ds = hl::loadDataset("../shared/datasets/rgbd-office-5");

#include <filesystem>

#include "dataset/dataset.h"
#include "dataset/import_camera_pose.h"
#include "dataset/import_options.h"

namespace hl {

// Intrinsics, depth scale and world convention from camera.yaml (if present) and options.
struct RgbdCamera {
  LoadIntrinsics k;
  double depth_scale_m = 0.001;
  PoseWorld world = PoseWorld::YDown;
};
RgbdCamera readRgbdCamera(const std::filesystem::path& dir, const LoadOptions& opt, RgbdCamera defaults);
// The `rgbd` view of a camera whose colour images are width x height.
ViewSpec rgbdView(const RgbdCamera& cam, int width, int height);

bool isRgbdPosesDataset(const std::filesystem::path& dir);
Dataset loadRgbdPosesDataset(const std::filesystem::path& dir, const LoadOptions& options);

}  // namespace hl
