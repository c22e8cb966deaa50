#include "features/nearest_whole.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define HL_HAVE_AVX2_KERNEL 1
#endif

namespace hl::detail {
namespace {

constexpr int kRowBlock = 2, kColBlock = 4;  // home rows x current rows per kernel call
constexpr int kLanes = 16;                   // int16 values per 256-bit register
constexpr float kInf = std::numeric_limits<float>::infinity();

int roundUp(int n, int m) { return (n + m - 1) / m * m; }

// The running nearest of both directions, updated in (home row, current row) order so that
// strict comparisons keep the lowest index among equal distances, as BFMatcher does.
struct Scan {
  const int home_rows, current_rows;
  BothWays out;
  std::vector<float> backward_distance;

  // backward_distance is padded like the rows (kColBlock) with -inf, which nothing beats.
  Scan(int h, int c)
      : home_rows(h), current_rows(c), backward_distance(static_cast<size_t>(roundUp(c, kColBlock)), -kInf) {
    std::fill_n(backward_distance.begin(), c, kInf);
    out.forward.assign(static_cast<size_t>(h), Nearest2{-1, -1, kInf, kInf});
    out.backward.assign(static_cast<size_t>(c), -1);
  }

  // d[r * kColBlock + c]: distance of home row i + r to current row j + c.
  void update(int i, int j, const float* d) {
    const int rows = std::min(kRowBlock, home_rows - i), cols = std::min(kColBlock, current_rows - j);
    for (int r = 0; r < rows; ++r) {
      Nearest2& f = out.forward[static_cast<size_t>(i + r)];
      for (int c = 0; c < cols; ++c) {
        const float x = d[r * kColBlock + c];
        if (x < f.first_distance) {
          f.second = f.first;
          f.second_distance = f.first_distance;
          f.first = j + c;
          f.first_distance = x;
        } else if (x < f.second_distance) {
          f.second = j + c;
          f.second_distance = x;
        }
        float& b = backward_distance[static_cast<size_t>(j + c)];
        if (x < b) {
          b = x;
          out.backward[static_cast<size_t>(j + c)] = i + r;
        }
      }
    }
  }
};

BothWays portable(const WholeDescriptors& h, const WholeDescriptors& c) {
  Scan scan(h.rows, c.rows);
  const int s = h.stride;
  float d[kRowBlock * kColBlock];
  for (int i = 0; i < h.rows; i += kRowBlock) {
    for (int j = 0; j < c.rows; j += kColBlock) {
      for (int r = 0; r < kRowBlock; ++r) {
        const std::int16_t* a = h.values.data() + static_cast<size_t>(i + r) * static_cast<size_t>(s);
        for (int k = 0; k < kColBlock; ++k) {
          const std::int16_t* b = c.values.data() + static_cast<size_t>(j + k) * static_cast<size_t>(s);
          std::int32_t dot = 0;
          for (int x = 0; x < s; ++x) dot += static_cast<std::int32_t>(a[x]) * b[x];
          const std::int32_t d2 = h.norms[static_cast<size_t>(i + r)] + c.norms[static_cast<size_t>(j + k)] - 2 * dot;
          d[r * kColBlock + k] = std::sqrt(static_cast<float>(d2));
        }
      }
      scan.update(i, j, d);
    }
  }
  return std::move(scan.out);
}

#ifdef HL_HAVE_AVX2_KERNEL
__attribute__((target("avx2"))) inline __m256i at(const std::int16_t* p) {
  return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
}

// Two home rows against four current rows at a time: eight int32 accumulators of 16-lane
// int16 multiply-adds; the distances of a block go through the scalar update only when one
// beats a running second-nearest (forward) or nearest (backward), a few times per row.
__attribute__((target("avx2"))) BothWays avx2(const WholeDescriptors& h, const WholeDescriptors& c) {
  Scan scan(h.rows, c.rows);
  const size_t s = static_cast<size_t>(h.stride);
  alignas(32) float d[kRowBlock * kColBlock];
  const auto threshold = [&](int row) {
    return row < h.rows ? scan.out.forward[static_cast<size_t>(row)].second_distance : -kInf;
  };
  for (int i = 0; i < h.rows; i += kRowBlock) {
    const std::int16_t* a0 = h.values.data() + static_cast<size_t>(i) * s;
    const std::int16_t* a1 = a0 + s;
    const std::int32_t n0 = h.norms[static_cast<size_t>(i)], n1 = h.norms[static_cast<size_t>(i) + 1];
    const __m256i na = _mm256_setr_epi32(n0, n0, n0, n0, n1, n1, n1, n1);
    __m256 forward = _mm256_setr_ps(threshold(i), threshold(i), threshold(i), threshold(i), threshold(i + 1),
                                    threshold(i + 1), threshold(i + 1), threshold(i + 1));
    for (int j = 0; j < c.rows; j += kColBlock) {
      const std::int16_t* b0 = c.values.data() + static_cast<size_t>(j) * s;
      const std::int16_t *b1 = b0 + s, *b2 = b1 + s, *b3 = b2 + s;
      __m256i s00 = _mm256_setzero_si256(), s01 = s00, s02 = s00, s03 = s00;
      __m256i s10 = s00, s11 = s00, s12 = s00, s13 = s00;
      for (size_t x = 0; x < s; x += kLanes) {
        const __m256i x0 = at(a0 + x), x1 = at(a1 + x);
        __m256i y = at(b0 + x);
        s00 = _mm256_add_epi32(s00, _mm256_madd_epi16(x0, y));
        s10 = _mm256_add_epi32(s10, _mm256_madd_epi16(x1, y));
        y = at(b1 + x);
        s01 = _mm256_add_epi32(s01, _mm256_madd_epi16(x0, y));
        s11 = _mm256_add_epi32(s11, _mm256_madd_epi16(x1, y));
        y = at(b2 + x);
        s02 = _mm256_add_epi32(s02, _mm256_madd_epi16(x0, y));
        s12 = _mm256_add_epi32(s12, _mm256_madd_epi16(x1, y));
        y = at(b3 + x);
        s03 = _mm256_add_epi32(s03, _mm256_madd_epi16(x0, y));
        s13 = _mm256_add_epi32(s13, _mm256_madd_epi16(x1, y));
      }
      // Eight horizontal sums into one register, lane r * 4 + k.
      const __m256i lo = _mm256_hadd_epi32(_mm256_hadd_epi32(s00, s01), _mm256_hadd_epi32(s02, s03));
      const __m256i hi = _mm256_hadd_epi32(_mm256_hadd_epi32(s10, s11), _mm256_hadd_epi32(s12, s13));
      const __m256i dot =
          _mm256_add_epi32(_mm256_permute2x128_si256(lo, hi, 0x20), _mm256_permute2x128_si256(lo, hi, 0x31));
      const __m128i nb = _mm_loadu_si128(reinterpret_cast<const __m128i*>(c.norms.data() + j));
      const __m256i d2 = _mm256_sub_epi32(_mm256_add_epi32(na, _mm256_set_m128i(nb, nb)), _mm256_slli_epi32(dot, 1));
      const __m256 dist = _mm256_sqrt_ps(_mm256_cvtepi32_ps(d2));
      const __m128 bq = _mm_loadu_ps(scan.backward_distance.data() + j);
      const __m256 beats = _mm256_or_ps(_mm256_cmp_ps(dist, forward, _CMP_LT_OQ),
                                        _mm256_cmp_ps(dist, _mm256_set_m128(bq, bq), _CMP_LT_OQ));
      if (_mm256_movemask_ps(beats) != 0) {
        _mm256_store_ps(d, dist);
        scan.update(i, j, d);
        forward = _mm256_setr_ps(threshold(i), threshold(i), threshold(i), threshold(i), threshold(i + 1),
                                 threshold(i + 1), threshold(i + 1), threshold(i + 1));
      }
    }
  }
  return std::move(scan.out);
}

bool cpuHasAvx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}
#endif

}  // namespace

std::optional<WholeDescriptors> packWhole(const cv::Mat& d) {
  constexpr int kMaxExactCols = 258;  // 258 * 255^2 < 2^24: every partial float sum is exact
  if (d.type() != CV_32F || d.dims != 2 || d.cols > kMaxExactCols || d.cols == 0) return std::nullopt;
  WholeDescriptors w;
  w.rows = d.rows;
  w.cols = d.cols;
  w.stride = roundUp(d.cols, kLanes);
  const int padded = roundUp(std::max(d.rows, 1), kColBlock);
  w.values.assign(static_cast<size_t>(padded) * static_cast<size_t>(w.stride), 0);
  w.norms.assign(static_cast<size_t>(padded), 0);
  for (int r = 0; r < d.rows; ++r) {
    const float* src = d.ptr<float>(r);
    std::int16_t* dst = w.values.data() + static_cast<size_t>(r) * static_cast<size_t>(w.stride);
    std::int32_t norm = 0;
    for (int x = 0; x < d.cols; ++x) {
      const float v = src[x];
      if (!(v >= 0.0f && v <= 255.0f) || v != std::floor(v)) return std::nullopt;
      dst[x] = static_cast<std::int16_t>(v);
      norm += dst[x] * dst[x];
    }
    w.norms[static_cast<size_t>(r)] = norm;
  }
  return w;
}

BothWays nearestBothWays(const WholeDescriptors& home, const WholeDescriptors& current, WholeKernel kernel) {
  if (home.cols != current.cols)
    throw std::invalid_argument("nearestBothWays: home descriptors have " + std::to_string(home.cols) +
                                " columns, current " + std::to_string(current.cols));
#ifdef HL_HAVE_AVX2_KERNEL
  static const bool has_avx2 = cpuHasAvx2();
  if (kernel == WholeKernel::Best && has_avx2) return avx2(home, current);
#endif
  (void)kernel;
  return portable(home, current);
}

const char* bestWholeKernel() {
#ifdef HL_HAVE_AVX2_KERNEL
  if (cpuHasAvx2()) return "avx2";
#endif
  return "portable";
}

}  // namespace hl::detail
