#include "holistic/min_warping.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "geometry/angles.h"
#include "jobs/parallel.h"

namespace hl {

namespace {

// A column, magnified by `sigma` about the horizon row: out[r] = col(h0 + (r - h0) / sigma),
// linearly interpolated, the end rows repeated beyond the image.
void magnify(const float* col, int rows, double h0, double sigma, float* out) {
  for (int r = 0; r < rows; ++r) {
    const double y = std::clamp(h0 + (r - h0) / sigma, 0.0, double(rows - 1));
    const int y0 = std::min(static_cast<int>(y), rows - 1);
    const int y1 = std::min(y0 + 1, rows - 1);
    const double f = y - y0;
    out[r] = static_cast<float>((1 - f) * col[y0] + f * col[y1]);
  }
}

// Columns as rows of a matrix (each image column contiguous), magnified by `sigma`.
std::vector<float> columns(const HolisticImage& h, double sigma) {
  const int w = h.columns(), rows = h.rows();
  std::vector<float> plain(size_t(w) * rows), out(size_t(w) * rows);
  for (int r = 0; r < rows; ++r)
    for (int j = 0; j < w; ++j) plain[size_t(j) * rows + r] = h.pixels.at<float>(r, j);
  if (sigma == 1.0) return plain;
  for (int j = 0; j < w; ++j) magnify(&plain[size_t(j) * rows], rows, h.horizon, sigma, &out[size_t(j) * rows]);
  return out;
}

}  // namespace

std::string MinWarpingSearch::check(int cols) const {
  if (direction_steps < 4 || compass_steps < 4) return "direction_steps and compass_steps must be at least 4";
  if (cols > 0 && (cols % direction_steps != 0 || cols % compass_steps != 0))
    return "the image width (" + std::to_string(cols) + " columns) must be a multiple of direction_steps (" +
           std::to_string(direction_steps) + ") and compass_steps (" + std::to_string(compass_steps) + ")";
  if (cols > 1440) return "at most 1440 columns (the distance tables grow with the square: 160 MB there)";
  if (scale_planes < 1 || scale_planes > 64) return "scale_planes must be 1..64";
  if (!(max_scale >= 1.0 && max_scale <= 10.0)) return "max_scale must be in [1, 10]";
  if (threads < 0) return "threads must be >= 0";
  return "";
}

MinWarpingResult minWarping(const HolisticImage& home, const HolisticImage& current, const MinWarpingSearch& s) {
  const int w = home.columns(), rows = home.rows();
  if (current.columns() != w || current.rows() != rows || w < 8)
    throw std::invalid_argument("MinWarping needs two prepared panoramas of one size, at least 8 columns wide");
  if (const std::string e = s.check(w); !e.empty()) throw std::invalid_argument(e);
  const int half = w / 2, kp = s.scale_planes, n_psi = s.compass_steps, q_psi = w / n_psi,
            q_dir = w / s.direction_steps;
  // Scale planes sigma_k (the current view's magnification against the home's), log-spaced;
  // plane kp holds the minimum over all planes (landmarks straight ahead or behind, whose
  // distance change the bearing does not tell).
  const double log_max = std::log(s.max_scale);
  std::vector<double> sigma(size_t(kp), 1.0);
  for (int k = 0; k < kp && kp > 1; ++k) sigma[size_t(k)] = std::exp(log_max * (2.0 * k / (kp - 1) - 1.0));
  auto plane = [&](double sg) {
    if (kp == 1 || log_max == 0) return 0;
    const double t = (std::log(sg) / log_max + 1.0) * 0.5 * (kp - 1);
    return std::clamp(static_cast<int>(std::lround(t)), 0, kp - 1);
  };
  // D_k(j, i): distance of home column j and current column i at plane k. Magnify the smaller
  // of the two (sigma > 1: the landmark is nearer now), never shrink.
  const std::vector<float> home_plain = columns(home, 1.0), cur_plain = columns(current, 1.0);
  std::vector<std::vector<float>> dist(size_t(kp), std::vector<float>(size_t(w) * w));
  parallelFor(kp, s.threads, [&](int k) {
    const bool nearer = sigma[size_t(k)] >= 1.0;
    const std::vector<float> hm = nearer ? columns(home, sigma[size_t(k)]) : home_plain;
    const std::vector<float> cm = nearer ? cur_plain : columns(current, 1.0 / sigma[size_t(k)]);
    // The current columns transposed back to rows, so that the inner loop runs over current
    // columns i (independent sums, which the compiler vectorises without reordering a sum).
    std::vector<float> ct(size_t(w) * rows);
    for (int i = 0; i < w; ++i)
      for (int r = 0; r < rows; ++r) ct[size_t(r) * w + i] = cm[size_t(i) * rows + r];
    float* d = dist[size_t(k)].data();
    for (int j = 0; j < w; ++j) {
      float* out = d + size_t(j) * w;
      std::fill(out, out + w, 0.0f);
      for (int r = 0; r < rows; ++r) {
        const float h = hm[size_t(j) * rows + r];
        const float* c = &ct[size_t(r) * w];
        for (int i = 0; i < w; ++i) out[i] += (h - c[i]) * (h - c[i]);
      }
    }
  });
  // The search runs on 16-bit distances (twice the SIMD lanes of float): scaled so that the
  // largest is 32000, below int16's limit, which SSE2's signed 16-bit minimum needs.
  float largest = 0;
  for (const auto& d : dist) largest = std::max(largest, *std::max_element(d.begin(), d.end()));
  const float to_int = largest > 0 ? 32000.0f / largest : 0.0f;
  // E[k][j][r][u]: D_k(j, (j + r + (u - off) * q_psi) mod w), so that for a shift d = r + v q_psi
  // the values over the compass steps n are contiguous at u = v + off + n.
  const int off = n_psi / 2 + 1, len = 2 * n_psi + 2;
  const size_t per_j = size_t(q_psi) * len, per_k = per_j * w;
  std::vector<std::int16_t> table(per_k * (kp + 1));
  parallelFor(w, s.threads, [&](int j) {
    for (int r = 0; r < q_psi; ++r)
      for (int u = 0; u < len; ++u) {
        const int i = (((j + r + (u - off) * q_psi) % w) + w) % w;
        std::int16_t lowest = std::numeric_limits<std::int16_t>::max();
        for (int k = 0; k < kp; ++k) {
          const auto v = static_cast<std::int16_t>(dist[size_t(k)][size_t(j) * w + i] * to_int + 0.5f);
          table[size_t(k) * per_k + size_t(j) * per_j + size_t(r) * len + u] = v;
          lowest = std::min(lowest, v);
        }
        table[size_t(kp) * per_k + size_t(j) * per_j + size_t(r) * len + u] = lowest;
      }
  });
  // Plane of each (a, d): a = home bearing - beta in columns, d = current bearing - home bearing
  // (both in the home frame); -1 where the movement rules d out.
  std::vector<int> plane_of(size_t(w) * (w + 1), -1);
  const double step = kTwoPi / w;
  for (int a = 0; a < w; ++a)
    for (int d = -half; d <= half; ++d) {
      int& p = plane_of[size_t(a) * (w + 1) + (d + half)];
      if (a == 0 || 2 * a == w) {
        if (d == 0) p = kp;
      } else if (2 * a < w ? (d >= 0 && a + d < half) : (d <= 0 && a + d > half)) {
        p = plane(std::sin((a + d) * step) / std::sin(a * step));
      }
    }
  // Score of every (direction m, compass n): sum over home columns of the best allowed match.
  std::vector<std::int32_t> score(size_t(s.direction_steps) * n_psi, 0);
  parallelFor(s.direction_steps, s.threads, [&](int m) {
    std::vector<std::int16_t> best(static_cast<size_t>(n_psi));
    std::int32_t* out = &score[size_t(m) * n_psi];
    for (int j = 0; j < w; ++j) {
      const int a = ((j - m * q_dir) % w + w) % w;
      std::fill(best.begin(), best.end(), std::numeric_limits<std::int16_t>::max());
      for (int d = -half; d <= half; ++d) {
        const int p = plane_of[size_t(a) * (w + 1) + (d + half)];
        if (p < 0) continue;
        const int r = ((d % q_psi) + q_psi) % q_psi, v = (d - r) / q_psi;
        const std::int16_t* row = &table[size_t(p) * per_k + size_t(j) * per_j + size_t(r) * len + (v + off)];
        for (int n = 0; n < n_psi; ++n) best[size_t(n)] = std::min(best[size_t(n)], row[n]);
      }
      for (int n = 0; n < n_psi; ++n) out[n] += best[size_t(n)];
    }
  });
  const auto it = std::min_element(score.begin(), score.end());
  const int m = static_cast<int>((it - score.begin()) / n_psi), n = static_cast<int>((it - score.begin()) % n_psi);
  MinWarpingResult res;
  res.heading_change = wrap(n * q_psi * step);
  const double beta = home.bearing0 + m * q_dir * step;  // travel direction home -> current, home frame
  res.home_direction = wrap(beta + kPi + res.heading_change);
  const double to_ssd = to_int > 0 ? 1.0 / to_int : 0.0;
  res.score = *it * to_ssd;
  double sum = 0;
  for (std::int32_t v : score) sum += v;
  res.mean_score = sum / double(score.size()) * to_ssd;
  return res;
}

}  // namespace hl
