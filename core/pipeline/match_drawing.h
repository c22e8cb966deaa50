#pragma once
// The correspondence picture of Fang & Lyons 2018 Fig. 2: the home view above the current view,
// a line per match coloured by its status, for `match --draw` and reports.
//
//   cv::Mat img = hl::drawMatches(pair, hl::MatchDrawing{});
//   hl::writePng("matches.png", img);
#include <opencv2/core/mat.hpp>

#include "pipeline/pair_matching.h"

namespace hl {

struct MatchDrawing {
  bool kept = true;         // green (both depths valid) or yellow (a depth missing)
  bool geometric = true;    // red: dropped by epipolar verification
  bool colour = true;       // magenta: dropped by the colour check
  bool ratio = false;       // grey: dropped by the ratio test (many; off by default)
  bool not_mutual = false;  // blue: not each other's best
  bool keypoints = true;    // small circles at every feature
  int gap = 8;              // px between the two images
};

// BGR image (home width max current width) x (both heights + gap).
cv::Mat drawMatches(const PairMatches& pair, const MatchDrawing& style);

// The BGR colour a status is drawn in (shared by the legend of the GUI and the CLI).
cv::Scalar matchColour(const Match& m);

}  // namespace hl
