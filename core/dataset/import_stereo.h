#pragma once
// Rectified stereo pairs: left.png + right.png (or .pgm), or folders left/ and right/ with
// one pair per common file name. Depth comes from OpenCV's semi-global block matcher on the
// fly; the view is `rgbd` (the left image) whose depth is stored as disparity16 (1/16 px
// units, the matcher's own fixed point), so depth = fx * baseline / disparity; pixels the
// matcher rejects (occlusions, no texture, left border) are 0 = no reading. Calibration from
// stereo.yaml or --intrinsics and --baseline (options win):
//
//   fx: 718.856
//   fy: 718.856        # default fx
//   cx: 607.1928
//   cy: 185.2157
//   baseline_m: 0.573
//
// Disparity search: width / 8 rounded up to a multiple of 16 (KITTI's 1241 columns: 160 px,
// nearest depth fx * baseline / 160). Ids are the file stems (pair for a single pair).
//
//   hl::LoadOptions o;  o.intrinsics = hl::LoadIntrinsics{718.856, 718.856, 607.1928, 185.2157};  o.baseline_m = 0.573;
//   hl::Dataset ds = hl::loadDataset("../shared/datasets/kitti-stereo-pair", o);

#include <filesystem>

#include <opencv2/core/mat.hpp>

#include "dataset/dataset.h"
#include "dataset/import_options.h"
#include "dataset/view.h"

namespace hl {

// Disparity range used for an image `width` columns wide.
int stereoDisparities(int width);

// Depth (float metres, 0 = no reading) of the left image of a rectified pair (8-bit, same size).
cv::Mat stereoDepth(const cv::Mat& left, const cv::Mat& right, double fx, double baseline_m);

bool isStereoPairDataset(const std::filesystem::path& dir);
Dataset loadStereoPairDataset(const std::filesystem::path& dir, const LoadOptions& options);
void checkStereoPairFiles(const Dataset& ds, const Snapshot& s);
std::vector<View> decodeStereoPair(const Dataset& ds, const Snapshot& s);

}  // namespace hl
