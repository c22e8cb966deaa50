#pragma once
// Raw catadioptric images unwrapped to panoramas. The mirror seen from below: image up =
// robot forward, image left = robot left (as OmniRawModel), elevation a polynomial of the
// radius in pixels (Goedemé et al. 2005, section IV-A: fitted to a calibration image). The side file
// omni.yaml marks the folder and calibrates it:
//
//   centre_px: [239.5, 239.5]
//   r_inner_px: 48
//   r_outer_px: 230.4
//   elevation_deg: [-48.9, 0.30, 0.00044]   # elevation = c0 + c1 r + c2 r^2 + ... (deg, r in px)
//   panorama: {width: 720, height: 120}     # optional; default 2 pi r_outer (multiple of 8) x ring width
//   mount: {position_m: [0, 0, 0.4]}        # optional
//
// Every .png/.pgm/.jpg in the folder is one snapshot (sorted by name, id = file stem, set
// "current"), with two views: "omni" (the raw image) and "pano" (unwrapped on loading: rows
// linear in elevation from the ring's highest to its lowest elevation, columns 360 degrees,
// centre column forward, bearing falling to the right; bilinear sampling).
//
//   cv::Mat pano = hl::unwrapOmni(raw, spec.omni, pano_spec.panorama);

#include <filesystem>

#include <opencv2/core/mat.hpp>

#include "dataset/dataset.h"
#include "dataset/import_options.h"
#include "dataset/view.h"

namespace hl {

// The panorama an omni model unwraps to (width x height; 0 = default). Throws
// std::invalid_argument when the elevation polynomial is not monotonic over the ring.
PanoramaModel omniPanoramaModel(const OmniRawModel& omni, int width = 0, int height = 0);
cv::Mat unwrapOmni(const cv::Mat& raw, const OmniRawModel& omni, const PanoramaModel& pano);

bool isOmniDataset(const std::filesystem::path& dir);
Dataset loadOmniDataset(const std::filesystem::path& dir, const LoadOptions& options);
void checkOmniFiles(const Dataset& ds, const Snapshot& s);
std::vector<View> decodeOmni(const Dataset& ds, const Snapshot& s);

}  // namespace hl
