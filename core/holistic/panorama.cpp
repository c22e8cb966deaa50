#include "holistic/panorama.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "geometry/angles.h"

namespace hl {

std::string PanoramaPrep::check() const {
  if (width < 0 || width == 1) return "width must be 0 (the view's) or at least 2 px";
  if (height < 0) return "height must be 0 (keep the aspect ratio) or positive";
  if (!(sky_rows >= 0 && ground_rows >= 0 && sky_rows + ground_rows < 0.95))
    return "sky_rows and ground_rows must be >= 0 and leave at least 5 % of the rows";
  return "";
}

double HolisticImage::step() const { return kTwoPi / pixels.cols; }

double HolisticImage::bearing(double j) const { return wrap(bearing0 + j * step()); }

HolisticImage preparePanorama(const View& view, const PanoramaPrep& prep) {
  if (const std::string e = prep.check(); !e.empty()) throw std::invalid_argument(e);
  if (view.spec.kind != ViewKind::Panorama)
    throw std::invalid_argument("view '" + view.spec.name + "' is a " + toString(view.spec.kind) +
                                "; the whole-image methods need a 360-degree panorama");
  if (view.image.empty()) throw std::invalid_argument("view '" + view.spec.name + "' has no image");
  if ((view.image.channels() != 1 && view.image.channels() != 3) ||
      (view.image.depth() != CV_8U && view.image.depth() != CV_16U))
    throw std::invalid_argument("view '" + view.spec.name + "': expected an 8- or 16-bit grey or BGR image");
  const PanoramaModel& model = view.spec.panorama;
  cv::Mat grey;
  if (view.image.channels() == 3)
    cv::cvtColor(view.image, grey, cv::COLOR_BGR2GRAY);
  else
    grey = view.image;
  grey.convertTo(grey, CV_32F, view.image.depth() == CV_16U ? 1.0 / 65535.0 : 1.0 / 255.0);
  // The horizon row: where the elevation model crosses 0 (bisection on its monotonic range),
  // else the centre row.
  double horizon = 0.5 * (grey.rows - 1);
  if (model.elevation.defined()) {
    double lo = -0.5, hi = grey.rows - 0.5;
    const double top = model.elevation(lo), bottom = model.elevation(hi);
    if (top > 0 && bottom < 0) {
      for (int k = 0; k < 60; ++k) ((model.elevation(0.5 * (lo + hi)) > 0) ? lo : hi) = 0.5 * (lo + hi);
      horizon = 0.5 * (lo + hi);
    }
  }
  const int w = prep.width > 0 ? prep.width : grey.cols;
  const int h =
      prep.height > 0 ? prep.height : std::max(1, static_cast<int>(std::lround(grey.rows * double(w) / grey.cols)));
  if (w != grey.cols || h != grey.rows) {
    const double sy = double(h) / grey.rows;
    cv::resize(grey, grey, {w, h}, 0, 0, (w < grey.cols && h <= grey.rows) ? cv::INTER_AREA : cv::INTER_LINEAR);
    horizon = (horizon + 0.5) * sy - 0.5;
  }
  const int top = std::min(static_cast<int>(std::lround(prep.sky_rows * h)), h - 1);  // at least one row
  const int bottom = static_cast<int>(std::lround(prep.ground_rows * h));
  HolisticImage out;
  out.pixels = grey.rowRange(top, std::max(top + 1, h - bottom)).clone();
  out.horizon = horizon - top;
  if (model.clockwise) cv::flip(out.pixels, out.pixels, 1);  // columns in CCW bearing order
  // The left image edge is at azimuth_left for both orders (see ViewSpec::bearing), so column
  // 0's centre is half a column past it.
  out.bearing0 = wrap(view.spec.mount.pan + model.azimuth_left + 0.5 * kTwoPi / w);
  return out;
}

cv::Mat rotateColumns(const cv::Mat& image, int shift) {
  const int w = image.cols;
  shift = ((shift % w) + w) % w;
  if (shift == 0) return image.clone();
  cv::Mat out(image.size(), image.type());
  image.colRange(w - shift, w).copyTo(out.colRange(0, shift));
  image.colRange(0, w - shift).copyTo(out.colRange(shift, w));
  return out;
}

}  // namespace hl
