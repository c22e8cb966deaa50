#pragma once
// The byte form of a FeatureSet, as the feature cache stores it: a magic, a version byte,
// length-prefixed fields (little endian) and a trailing 64-bit FNV-1a checksum, so a
// truncated, corrupt or foreign blob is detected (decode gives std::nullopt, the cache a miss).
//
//   std::vector<std::uint8_t> b = hl::encodeFeatures(f);
//   std::optional<hl::FeatureSet> g = hl::decodeFeatures(b);   // *g == f, bit for bit
//   hl::Fnv1a64 h;  h.add(b);  std::string digest = h.hex();
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "features/feature_set.h"

namespace hl {

// 64-bit FNV-1a: the blob checksum and the basis of image hashes and result digests.
class Fnv1a64 {
 public:
  void add(const void* data, std::size_t size);
  void add(std::span<const std::uint8_t> bytes) { add(bytes.data(), bytes.size()); }
  void addU64(std::uint64_t v);  // as 8 little-endian bytes, independent of the host
  std::uint64_t value() const { return h_; }
  std::string hex() const;  // 16 lower-case hex digits

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

inline constexpr std::uint8_t kFeatureBlobVersion = 1;

// Encodes any FeatureSet whose descriptors and colour are 2-D (or empty) matrices.
// Throws std::invalid_argument naming the field otherwise.
std::vector<std::uint8_t> encodeFeatures(const FeatureSet& features);
// The set, or std::nullopt when the bytes are not a complete, intact blob of this version.
std::optional<FeatureSet> decodeFeatures(std::span<const std::uint8_t> blob);

}  // namespace hl
