#include "holistic/mfdid.h"

#include <cmath>
#include <stdexcept>

#include "geometry/angles.h"

namespace hl {

HolisticImage alignToHome(const HolisticImage& current, double heading_change, double* applied) {
  // Current column j shows what home column j - k shows (k = heading_change / step), so the
  // aligned image's column j is current column j + k.
  HolisticImage out = current;
  const int k = static_cast<int>(std::lround(wrap(heading_change) / current.step()));
  out.pixels = rotateColumns(current.pixels, -k);
  if (applied) *applied = k * current.step();
  return out;
}

double MfdidGradient::direction() const { return std::atan2(-gy, -gx); }

MfdidGradient mfdidGradient(const HolisticImage& home, const HolisticImage& cur) {
  if (home.pixels.size() != cur.pixels.size() || home.pixels.type() != CV_32FC1 || cur.pixels.type() != CV_32FC1)
    throw std::invalid_argument("MFDID needs two prepared panoramas of one size");
  const int w = cur.columns();
  const double step = cur.step();
  // A step (dx, dy) turns the bearing theta of a landmark at distance R by
  // (dx sin theta - dy cos theta) / R, so the pixel at theta changes by -I_theta times that:
  // the matched filters are -I_theta sin theta and I_theta cos theta (R equal for all).
  std::vector<double> sn(static_cast<size_t>(w)), cs(static_cast<size_t>(w));
  for (int j = 0; j < w; ++j) {
    const double theta = home.bearing0 + j * step;
    sn[size_t(j)] = std::sin(theta);
    cs[size_t(j)] = std::cos(theta);
  }
  MfdidGradient g;
  for (int r = 0; r < cur.rows(); ++r) {
    const float* c = cur.pixels.ptr<float>(r);
    const float* h = home.pixels.ptr<float>(r);
    for (int j = 0; j < w; ++j) {
      const double i_theta = (c[(j + 1) % w] - c[(j + w - 1) % w]) / (2 * step);
      const double diff = c[j] - h[j];
      g.gx += diff * -i_theta * sn[size_t(j)];
      g.gy += diff * i_theta * cs[size_t(j)];
    }
  }
  return g;
}

}  // namespace hl
