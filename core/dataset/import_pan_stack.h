#pragma once
// Pan-stacked stereo/RGB-D grid databases: in every grid cell the camera took one image
// plus a depth or disparity image at each of several pan angles. The images of a cell are
// assembled, left to right in the order of pans_deg, into one `stereo-strip` view. The
// side file panstack.yaml says everything else:
//
//   image: img_{x}_{y}_{pan}.png        # file-name pattern (fields {x}, {y}, {pan} or {k})
//   depth: depth_{x}_{y}_{pan}.png      # same fields; 16-bit depth or disparity images
//   pans_deg: [102, 51, 0, -51, -102]   # {pan} is the angle in degrees, {k} its index (0-based)
//   intrinsics: {width: 160, height: 120, fx: 123.2, fy: 123.2, cx: 79.5, cy: 59.5}
//   depth_encoding: {encoding: depth16, scale_m: 0.001}
//       # or {encoding: disparity16, scale_px: 0.0625, baseline_m: 0.1, focal_px: 123.2}
//   grid: {spacing_m: 0.5, origin_m: [0, 0], heading_deg: 0}   # spacing_m also [dx, dy]
//   mount: {position_m: [0, 0, 0.4], tilt_deg: 0}              # optional
//
// {x} and {y} are the cell indices (X and Y); zero padding is written {x:03}. Ids g_<x>_<y>,
// set "current". A cell missing one of its pan images is an error naming the file.
//
//   hl::Dataset ds = hl::loadDataset("lab-panstack");   // detected by panstack.yaml

#include <filesystem>

#include "dataset/dataset.h"
#include "dataset/import_options.h"
#include "dataset/view.h"

namespace hl {

bool isPanStackDatabase(const std::filesystem::path& dir);
Dataset loadPanStackDatabase(const std::filesystem::path& dir, const LoadOptions& options);
void checkPanStackFiles(const Dataset& ds, const Snapshot& s);
std::vector<View> decodePanStack(const Dataset& ds, const Snapshot& s);

}  // namespace hl
