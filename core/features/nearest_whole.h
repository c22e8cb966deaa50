#pragma once
// Brute-force nearest neighbours in both directions from one pass over the distance matrix,
// for float descriptors whose values are whole numbers in [0, 255] (OpenCV's SIFT stores
// them so). Their squared distances are sums of whole squares below 2^24, which float
// arithmetic holds exactly; so the distances here (computed in int16/int32 SIMD as
// |a|^2 + |b|^2 - 2 a.b, then one float square root) are bit-identical to
// cv::BFMatcher(NORM_L2)'s, and the neighbours, ordered by (distance, index), are the same.
//
//   auto h = hl::detail::packWhole(home.descriptors), c = hl::detail::packWhole(current.descriptors);
//   if (h && c) { hl::detail::BothWays n = hl::detail::nearestBothWays(*h, *c); ... }
#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace hl::detail {

// Rows padded with zeros to a multiple of 4 and columns to a multiple of 16.
struct WholeDescriptors {
  int rows = 0, cols = 0, stride = 0;
  std::vector<std::int16_t> values;  // padded rows x stride
  std::vector<std::int32_t> norms;   // squared norm of each padded row
};

// nullopt unless `d` is CV_32F, every value is a whole number in [0, 255] and the width keeps
// squared distances exact in float (cols * 255^2 < 2^24, so at most 258 columns).
std::optional<WholeDescriptors> packWhole(const cv::Mat& d);

struct Nearest2 {
  int first = -1, second = -1;  // row indices in the other set; -1 = none
  float first_distance = 0.0f, second_distance = 0.0f;
};

struct BothWays {
  std::vector<Nearest2> forward;  // per home row: its two nearest current rows
  std::vector<int> backward;      // per current row: its nearest home row (-1 if home is empty)
};

enum class WholeKernel { Best, Portable };  // Best: AVX2 where the CPU has it

// Same widths required. Runs in the calling thread (pairs are what batch runs parallelise).
BothWays nearestBothWays(const WholeDescriptors& home, const WholeDescriptors& current,
                         WholeKernel kernel = WholeKernel::Best);

// The kernel Best resolves to on this CPU: "avx2" or "portable".
const char* bestWholeKernel();

}  // namespace hl::detail
