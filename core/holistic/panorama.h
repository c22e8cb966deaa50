#pragma once
// A panorama made ready for whole-image comparison (docs/algorithms.md section 7): grey
// levels in [0, 1] as float, optionally reduced in size and cropped to a band of rows, with
// its columns reordered so that bearing increases with the column (CCW). Every holistic
// method works on this form, so none of them needs to know how the dataset stores images.
//
//   hl::HolisticImage h = hl::preparePanorama(home_view, {.width = 180});
//   double b = h.bearing(10);   // rad, robot frame, of column 10

#include <string>

#include <opencv2/core/mat.hpp>

#include "dataset/view.h"

namespace hl {

struct PanoramaPrep {
  int width = 0;              // px, columns after resizing; 0 = the view's own
  int height = 0;             // px, rows after resizing (before the crop); 0 = keep the aspect ratio
  double sky_rows = 0.0;      // share of the rows removed from the top (sky mask), 0..1
  double ground_rows = 0.0;   // share of the rows removed from the bottom (ground mask), 0..1
  std::string check() const;  // empty if valid, else what is wrong
};

struct HolisticImage {
  cv::Mat pixels;         // CV_32FC1 in [0, 1]; column j looks at bearing0 + j * 2 pi / columns
  double bearing0 = 0.0;  // rad, robot frame
  double horizon = 0.0;   // row (fractional) that looks at elevation 0; the centre without a model

  int columns() const { return pixels.cols; }
  int rows() const { return pixels.rows; }
  double step() const;             // rad per column
  double bearing(double j) const;  // rad, wrapped
};

// Throws std::invalid_argument if the view is not a full panorama or the options are invalid.
HolisticImage preparePanorama(const View& view, const PanoramaPrep& prep = {});

// The image rotated by `shift` columns: column j of the result is column j - shift of `h`
// (the view after the robot turned by -shift * step()).
cv::Mat rotateColumns(const cv::Mat& image, int shift);

}  // namespace hl
