#include "sim/texture.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "util/random.h"

namespace hl {

namespace {

inline uint32_t hash2(int64_t x, int64_t y, uint32_t seed) {
  uint32_t h = seed ^ (static_cast<uint32_t>(x) * 0x8da6b343u) ^ (static_cast<uint32_t>(y) * 0xd8163841u);
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

inline double unit(uint32_t h) { return static_cast<double>(h >> 8) * (1.0 / 16777216.0); }
inline double quintic(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
inline double lerp(double a, double b, double t) { return a + (b - a) * t; }
inline double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

double valueNoise(double x, double y, uint32_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<int64_t>(fx), iy = static_cast<int64_t>(fy);
  const double tx = quintic(x - fx), ty = quintic(y - fy);
  const double a = unit(hash2(ix, iy, seed)), b = unit(hash2(ix + 1, iy, seed));
  const double c = unit(hash2(ix, iy + 1, seed)), d = unit(hash2(ix + 1, iy + 1, seed));
  return lerp(lerp(a, b, tx), lerp(c, d, tx), ty);
}

// Fractal sum of `octaves` value-noise layers, wavelength halving each time, in [0, 1] with
// mean 0.5. Each octave is rotated by atan(3/4) (an exact rational rotation) against the
// previous one so the lattice axes do not line up. Octaves whose wavelength approaches
// the footprint fade to the mean.
double fbm(double x, double y, double wavelength, int octaves, double gain, double footprint, uint32_t seed) {
  double fx = x / wavelength, fy = y / wavelength;
  double sum = 0.0, norm = 0.0, amp = 1.0;
  for (int k = 0; k < octaves; ++k) {
    const double w = clamp01((wavelength / footprint - 2.0) * 0.5);  // 1 when >= 4 samples per wavelength
    if (w <= 0.0) {
      // This and all finer octaves are below the sampling limit: add their mean.
      double rest = 0.0;
      for (int j = k; j < octaves; ++j, amp *= gain) rest += amp;
      sum += 0.5 * rest;
      norm += rest;
      break;
    }
    const double n = valueNoise(fx, fy, seed + 0x9e37u * static_cast<uint32_t>(k));
    sum += amp * (w * n + (1.0 - w) * 0.5);
    norm += amp;
    amp *= gain;
    wavelength *= 0.5;
    const double rx = 0.8 * fx - 0.6 * fy, ry = 0.6 * fx + 0.8 * fy;
    fx = 2.0 * rx + 17.17;
    fy = 2.0 * ry + 5.31;
  }
  return sum / norm;
}

inline cv::Vec3f mix(const cv::Vec3f& a, const cv::Vec3f& b, double t) {
  const auto tf = static_cast<float>(t);
  return a + (b - a) * tf;
}

// One layer of shapes on a square grid of `cell` metres: at most one shape per cell, kept
// inside its cell so only that cell needs checking. Returns coverage in [0, 1] and the
// shape's palette choice.
struct ShapeSample {
  double alpha = 0.0;
  int colour = 0;
};

ShapeSample shapeLayer(double x, double y, double cell, double density, double footprint, uint32_t seed) {
  const double gx = std::floor(x / cell), gy = std::floor(y / cell);
  const auto ix = static_cast<int64_t>(gx), iy = static_cast<int64_t>(gy);
  const uint32_t h0 = hash2(ix, iy, seed);
  if (unit(h0) >= density) return {};
  const uint32_t h1 = hash2(ix, iy, seed ^ 0x5bd1e995u);
  const uint32_t h2 = hash2(ix, iy, seed ^ 0x27d4eb2fu);
  const double lx = x - gx * cell, ly = y - gy * cell;  // [0, cell)
  const int type = static_cast<int>(h1 & 3u);
  const double ex = cell * (0.12 + 0.30 * unit(h1));  // half extents
  const double ey = cell * (0.12 + 0.30 * unit(h2));
  const double cx = ex + (cell - 2 * ex) * unit(h2 * 0x9e3779b1u);
  const double cy = ey + (cell - 2 * ey) * unit(h1 * 0x85ebca6bu);
  const double dx = lx - cx, dy = ly - cy;
  double sd = 0.0;  // signed distance, negative inside
  double size = std::min(ex, ey);
  switch (type) {
    case 0: {  // disc
      const double r = std::min(ex, ey);
      sd = std::sqrt(dx * dx + dy * dy) - r;
      break;
    }
    case 1:  // rectangle: straight edges and corners
      sd = std::max(std::fabs(dx) - ex, std::fabs(dy) - ey);
      break;
    case 2: {  // ring
      const double r = std::min(ex, ey), t = 0.3 * r;
      sd = std::fabs(std::sqrt(dx * dx + dy * dy) - 0.7 * r) - t;
      size = t;
      break;
    }
    default: {  // L-shaped bar pair: corners with one dark side
      const double t = 0.28 * std::min(ex, ey);
      const double bar1 = std::max(std::fabs(dx) - ex, std::fabs(dy + ey - t) - t);
      const double bar2 = std::max(std::fabs(dx + ex - t) - t, std::fabs(dy) - ey);
      sd = std::min(bar1, bar2);
      size = t;
      break;
    }
  }
  const double fw = std::max(footprint, 1e-6);
  double alpha = clamp01(0.5 - sd / fw);
  alpha *= clamp01(size / fw - 0.5);  // shapes thinner than a sample fade out
  return {alpha, static_cast<int>((h2 >> 29) & 1u)};
}

}  // namespace

cv::Vec3f hsvToBgr(double hue_deg, double sat, double val) {
  const double h = (hue_deg - 360.0 * std::floor(hue_deg / 360.0)) / 60.0;
  const int i = std::min(5, static_cast<int>(h));
  const double f = h - i;
  const double p = val * (1 - sat), q = val * (1 - sat * f), t = val * (1 - sat * (1 - f));
  double r = 0, g = 0, b = 0;
  switch (i) {
    case 0: r = val, g = t, b = p; break;
    case 1: r = q, g = val, b = p; break;
    case 2: r = p, g = val, b = t; break;
    case 3: r = p, g = q, b = val; break;
    case 4: r = t, g = p, b = val; break;
    default: r = val, g = p, b = q; break;
  }
  return {static_cast<float>(255 * b), static_cast<float>(255 * g), static_cast<float>(255 * r)};
}

Material Material::procedural(uint64_t seed, double scale) {
  Material m;
  m.kind = Kind::Procedural;
  m.seed = seed;
  m.scale = scale;
  Rng rng(hashCombine(seed, 0x7e47u));
  const double hue0 = rng.uniform(0, 360);
  const double hue1 = hue0 + rng.uniform(60, 200);
  const double hue2 = hue0 + rng.uniform(-60, 60);
  const double hue3 = hue1 + rng.uniform(-60, 60);
  m.palette[0] = hsvToBgr(hue0, rng.uniform(0.25, 0.85), rng.uniform(0.45, 0.8));
  m.palette[1] = hsvToBgr(hue1, rng.uniform(0.25, 0.85), rng.uniform(0.45, 0.8));
  m.palette[2] = hsvToBgr(hue2, rng.uniform(0.05, 0.5), rng.uniform(0.88, 1.0));  // light accent
  m.palette[3] = hsvToBgr(hue3, rng.uniform(0.3, 0.9), rng.uniform(0.06, 0.22));  // dark accent
  m.colour = (m.palette[0] + m.palette[1]) * 0.5f;
  return m;
}

Material Material::solid(cv::Vec3f bgr, bool shaded) {
  Material m;
  m.kind = Kind::Solid;
  m.colour = bgr;
  m.shaded = shaded;
  return m;
}

cv::Vec3f textureColour(const Material& m, const Eigen::Vector2d& uv, double footprint) {
  if (m.kind == Material::Kind::Solid) return m.colour;
  const auto seed = static_cast<uint32_t>(m.seed ^ (m.seed >> 32));
  const double s = m.scale;
  const double x = uv.x(), y = uv.y();
  const double fp = std::max(footprint, 1e-6);

  // Tone: which of the two base colours, in broad patches.
  const double tone = fbm(x, y, 1.3 * s, 2, 0.5, fp, seed ^ 0x1234567u);
  // Detail: brightness fBm from 0.5 m down to 2 mm; the finest octaves only matter (and
  // only cost time) close up, where the footprint is small.
  const double detail = fbm(x, y, 0.5 * s, 9, 0.6, fp, seed ^ 0x7654321u);
  const double t = clamp01(0.5 + (tone - 0.5) * 3.0);
  const double b = clamp01(0.5 + (detail - 0.5) * 2.6);
  cv::Vec3f c = mix(m.palette[0], m.palette[1], t) * static_cast<float>(0.35 + 1.1 * b);

  // Shapes in the accent colours: large (cell 0.45 m), small (0.16 m) and, for close
  // views, tiny (0.05 m). A layer is skipped where the footprint is so large that every
  // shape's alpha would be 0 anyway (half extents <= 0.42 cell, alpha 0 below size / fw = 0.5).
  struct Layer {
    double cell, density, dx, dy;
    uint32_t salt;
  };
  static constexpr Layer kLayers[] = {
      {0.45, 0.7, 3.1, 7.7, 0xabcdefu}, {0.16, 0.4, 11.3, 2.9, 0xfedcbau}, {0.05, 0.5, 5.7, 13.1, 0x13579bu}};
  // Shapes keep some of the fBm detail so that large ones seen close up are not flat.
  const auto shade = static_cast<float>(0.75 + 0.5 * b);
  for (int k = 0; k < 3; ++k) {
    const Layer& l = kLayers[k];
    if (fp > 0.85 * l.cell * s) break;
    const ShapeSample sh = shapeLayer(x + l.dx, y + l.dy, l.cell * s, l.density, fp, seed ^ l.salt);
    if (!(sh.alpha > 0)) continue;
    int accent = k == 0 ? 2 + sh.colour : 3 - sh.colour;
    if (k == 2) accent = c[0] + c[1] + c[2] > 3 * 110.0f ? 3 : 2;  // tiny shapes: whichever contrasts
    c = mix(c, m.palette[static_cast<size_t>(accent)] * shade, sh.alpha);
  }
  return c;
}

}  // namespace hl
