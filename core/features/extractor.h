#pragma once
// Feature extraction by name: SIFT, upright SIFT, ORB, AKAZE and the column segments of
// seed 001 (section II-A-2). One options struct (COLMAP style) binds CLI, GUI and cache key.
//
//   hl::ExtractorOptions o;                 // upright SIFT, the omnidirectional papers' choice
//   o.name = "orb";  o.max_features = 1000;
//   if (std::string e = o.check(); !e.empty()) error(e);
//   hl::FeatureSet f = hl::extractFeatures(view, o);   // deterministic for a given image
#include <string>
#include <vector>

#include "dataset/view.h"
#include "features/feature_set.h"

namespace hl {

struct ExtractorOptions {
  std::string name = "sift-upright";  // one of extractorNames()
  int max_features = 2000;            // strongest kept per view (per sub-image share on strips); 0 = all
  // SIFT (OpenCV's defaults, Lowe 2004)
  int sift_octave_layers = 3;
  double sift_contrast_threshold = 0.04;
  double sift_edge_threshold = 10.0;
  double sift_sigma = 1.6;
  // ORB
  int orb_levels = 8;
  double orb_scale_factor = 1.2;
  int orb_fast_threshold = 20;
  // AKAZE
  double akaze_threshold = 0.001;
  // Column segments (seed 001 II-A-2, panoramas): segments between gradient maxima along columns
  double segment_min_gradient = 20.0;  // grey levels per pixel, a maximum below this is no edge
  int segment_min_length = 5;          // px
  int segment_column_step = 2;         // px between scanned columns
  // Colour moments of the patch around each feature, for colour-enhanced matching (seed 001 II-A-1)
  bool colour = false;
  // Panoramas: the image is padded by this many wrapped pixels each side so features match across the seam
  int seam_margin = 32;

  // "" if valid, otherwise what is wrong (naming the field).
  std::string check() const;
  // Canonical text of every field that changes the output: the feature cache's key.
  std::string key() const;
};

// "sift", "sift-upright", "orb", "akaze", "column-segments".
std::vector<std::string> extractorNames();

// Throws std::invalid_argument if the options are invalid (check()) or the view has no image.
FeatureSet extractFeatures(const View& view, const ExtractorOptions& options);

}  // namespace hl
