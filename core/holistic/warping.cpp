#include "holistic/warping.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "geometry/angles.h"
#include "jobs/parallel.h"

namespace hl {

namespace {

// The horizon ring: the mean of each column.
std::vector<double> ring(const HolisticImage& h) {
  std::vector<double> out(static_cast<size_t>(h.columns()), 0.0);
  for (int r = 0; r < h.rows(); ++r) {
    const float* p = h.pixels.ptr<float>(r);
    for (int j = 0; j < h.columns(); ++j) out[size_t(j)] += p[j];
  }
  for (double& v : out) v /= h.rows();
  return out;
}

// The ring at a fractional column (linear, wrapping).
double ringAt(const std::vector<double>& ring, double column) {
  const int w = static_cast<int>(ring.size());
  const double c = column - std::floor(column / w) * w;
  const int j0 = static_cast<int>(c) % w, j1 = (j0 + 1) % w;
  const double f = c - std::floor(c);
  return (1 - f) * ring[size_t(j0)] + f * ring[size_t(j1)];
}

}  // namespace

std::string WarpingSearch::check() const {
  if (direction_steps < 4 || compass_steps < 4) return "direction_steps and compass_steps must be at least 4";
  if (distance_steps < 1) return "distance_steps must be at least 1";
  if (!(max_ratio > 0 && max_ratio < 1)) return "max_ratio must be in (0, 1)";
  if (threads < 0) return "threads must be >= 0";
  return "";
}

WarpingResult warping(const HolisticImage& home, const HolisticImage& current, const WarpingSearch& s) {
  if (const std::string e = s.check(); !e.empty()) throw std::invalid_argument(e);
  if (home.columns() != current.columns() || home.columns() < 8)
    throw std::invalid_argument("warping needs two prepared panoramas of one width, at least 8 columns");
  const std::vector<double> h = ring(home), c = ring(current);
  const int w = home.columns();
  const double step = home.step();
  struct Best {
    double score = std::numeric_limits<double>::infinity();
    int n = 0, k = 0;
    double total = 0;  // of every candidate of this direction
  };
  std::vector<Best> best(size_t(s.direction_steps));
  parallelFor(s.direction_steps, s.threads, [&](int m) {
    const double beta = kTwoPi * m / s.direction_steps;  // travel home -> current, relative to column 0
    std::vector<double> x(static_cast<size_t>(w));
    for (int k = 1; k <= s.distance_steps; ++k) {
      const double rho = s.max_ratio * k / s.distance_steps;
      // Where home column j's landmark (distance 1) appears after travelling rho along beta,
      // as a fractional column of the home frame.
      for (int j = 0; j < w; ++j) {
        const double theta = j * step;
        x[size_t(j)] =
            std::atan2(std::sin(theta) - rho * std::sin(beta), std::cos(theta) - rho * std::cos(beta)) / step;
      }
      for (int n = 0; n < s.compass_steps; ++n) {
        const double turn = double(n) * w / s.compass_steps;  // columns: current column = home frame + turn
        double sum = 0;
        for (int j = 0; j < w; ++j) {
          const double d = h[size_t(j)] - ringAt(c, x[size_t(j)] + turn);
          sum += d * d;
        }
        Best& b = best[size_t(m)];
        b.total += sum;
        if (sum < b.score) {
          b.score = sum;
          b.n = n;
          b.k = k;
        }
      }
    }
  });
  int m_best = 0;
  for (int m = 1; m < s.direction_steps; ++m)
    if (best[size_t(m)].score < best[size_t(m_best)].score) m_best = m;
  const Best& b = best[size_t(m_best)];
  WarpingResult r;
  r.heading_change = wrap(kTwoPi * b.n / s.compass_steps);
  const double beta = home.bearing0 + kTwoPi * m_best / s.direction_steps;  // home frame
  r.home_direction = wrap(beta + kPi + r.heading_change);
  r.ratio = s.max_ratio * b.k / s.distance_steps;
  r.score = b.score / w;
  double total = 0;
  for (const Best& d : best) total += d.total;
  r.mean_score = total / (double(s.direction_steps) * s.compass_steps * s.distance_steps * w);
  return r;
}

}  // namespace hl
