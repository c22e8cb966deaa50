#include "features/feature_blob.h"

#include <bit>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace hl {

// Values are copied as host bytes; the format is little endian, so only such hosts qualify.
static_assert(std::endian::native == std::endian::little, "feature blobs assume a little-endian host");

namespace {

constexpr char kMagic[4] = {'H', 'L', 'F', 'S'};
constexpr std::size_t kChecksumBytes = 8;

class Writer {
 public:
  explicit Writer(std::vector<std::uint8_t>& out) : out_(out) {}
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    out_.insert(out_.end(), p, p + n);
  }
  template <typename T>
  void put(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof v);
  }

 private:
  std::vector<std::uint8_t>& out_;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> in) : in_(in) {}
  std::size_t remaining() const { return in_.size() - pos_; }
  bool bytes(void* data, std::size_t n) {
    if (n > remaining()) return false;
    if (n > 0) std::memcpy(data, in_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  template <typename T>
  bool get(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    return bytes(&v, sizeof v);
  }

 private:
  std::span<const std::uint8_t> in_;
  std::size_t pos_ = 0;
};

std::uint32_t count32(std::size_t n, const char* field) {
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument(std::string("FeatureSet.") + field + ": too many entries for a blob");
  return static_cast<std::uint32_t>(n);
}

// dims (0 for a default Mat, else 2), type, rows, cols, then the elements row by row
// (so views into larger matrices encode like their continuous copies).
void putMat(Writer& w, const cv::Mat& m, const char* field) {
  if (m.dims > 2) throw std::invalid_argument(std::string("FeatureSet.") + field + ": more than 2 dimensions");
  w.put<std::int32_t>(m.dims);
  w.put<std::int32_t>(m.type());
  w.put<std::int32_t>(m.rows);
  w.put<std::int32_t>(m.cols);
  const std::size_t row_bytes = static_cast<std::size_t>(m.cols) * m.elemSize();
  for (int r = 0; r < m.rows; ++r) w.bytes(m.ptr(r), row_bytes);
}

bool getMat(Reader& rd, cv::Mat& m) {
  std::int32_t dims = 0, type = 0, rows = 0, cols = 0;
  if (!rd.get(dims) || !rd.get(type) || !rd.get(rows) || !rd.get(cols)) return false;
  if (dims == 0) {
    if (type != 0 || rows != 0 || cols != 0) return false;
    m = cv::Mat();
    return true;
  }
  if (dims != 2 || rows < 0 || cols < 0) return false;
  if ((type & ~CV_MAT_TYPE_MASK) != 0 || CV_MAT_DEPTH(type) > CV_16F) return false;
  const std::size_t row_bytes = static_cast<std::size_t>(cols) * CV_ELEM_SIZE(type);
  if (row_bytes > 0 && static_cast<std::size_t>(rows) > rd.remaining() / row_bytes) return false;
  m.create(rows, cols, type);
  for (int r = 0; r < rows; ++r)
    if (!rd.bytes(m.ptr(r), row_bytes)) return false;
  return true;
}

}  // namespace

void Fnv1a64::add(const void* data, std::size_t size) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  std::uint64_t h = h_;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ull;
  }
  h_ = h;
}

void Fnv1a64::addU64(std::uint64_t v) {
  std::uint8_t b[8];
  for (int i = 0; i < 8; ++i) b[i] = static_cast<std::uint8_t>(v >> (8 * i));
  add(b, sizeof b);
}

std::string Fnv1a64::hex() const {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 0; i < 16; ++i) s[static_cast<std::size_t>(15 - i)] = kDigits[(h_ >> (4 * i)) & 0xf];
  return s;
}

std::vector<std::uint8_t> encodeFeatures(const FeatureSet& f) {
  std::vector<std::uint8_t> out;
  out.reserve(64 + f.extractor.size() + f.keypoints.size() * 32 + f.sub_image.size() * 4 +
              f.descriptors.total() * f.descriptors.elemSize() + f.colour.total() * f.colour.elemSize());
  Writer w(out);
  w.bytes(kMagic, sizeof kMagic);
  w.put(kFeatureBlobVersion);
  w.put(count32(f.extractor.size(), "extractor"));
  w.bytes(f.extractor.data(), f.extractor.size());
  w.put(count32(f.keypoints.size(), "keypoints"));
  for (const cv::KeyPoint& k : f.keypoints) {
    w.put(k.pt.x);
    w.put(k.pt.y);
    w.put(k.size);
    w.put(k.angle);
    w.put(k.response);
    w.put<std::int32_t>(k.octave);
    w.put<std::int32_t>(k.class_id);
  }
  w.put(count32(f.sub_image.size(), "sub_image"));
  for (int s : f.sub_image) w.put<std::int32_t>(s);
  putMat(w, f.descriptors, "descriptors");
  putMat(w, f.colour, "colour");
  Fnv1a64 h;
  h.add(out);
  w.put(h.value());
  return out;
}

std::optional<FeatureSet> decodeFeatures(std::span<const std::uint8_t> blob) {
  // The checksum first: every later length is then known to be the one written.
  if (blob.size() < sizeof kMagic + 1 + kChecksumBytes) return std::nullopt;
  const auto body = blob.first(blob.size() - kChecksumBytes);
  std::uint64_t stored = 0;
  std::memcpy(&stored, blob.data() + body.size(), kChecksumBytes);
  Fnv1a64 h;
  h.add(body);
  if (h.value() != stored) return std::nullopt;

  Reader rd(body);
  char magic[4];
  std::uint8_t version = 0;
  if (!rd.bytes(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0) return std::nullopt;
  if (!rd.get(version) || version != kFeatureBlobVersion) return std::nullopt;

  FeatureSet f;
  std::uint32_t n = 0;
  if (!rd.get(n) || n > rd.remaining()) return std::nullopt;
  f.extractor.resize(n);
  if (!rd.bytes(f.extractor.data(), n)) return std::nullopt;

  constexpr std::size_t kKeypointBytes = 5 * sizeof(float) + 2 * sizeof(std::int32_t);
  if (!rd.get(n) || n > rd.remaining() / kKeypointBytes) return std::nullopt;
  f.keypoints.resize(n);
  for (cv::KeyPoint& k : f.keypoints) {
    std::int32_t octave = 0, class_id = 0;
    if (!rd.get(k.pt.x) || !rd.get(k.pt.y) || !rd.get(k.size) || !rd.get(k.angle) || !rd.get(k.response) ||
        !rd.get(octave) || !rd.get(class_id))
      return std::nullopt;
    k.octave = octave;
    k.class_id = class_id;
  }
  if (!rd.get(n) || n > rd.remaining() / sizeof(std::int32_t)) return std::nullopt;
  f.sub_image.resize(n);
  for (int& s : f.sub_image) {
    std::int32_t v = 0;
    if (!rd.get(v)) return std::nullopt;
    s = v;
  }
  if (!getMat(rd, f.descriptors) || !getMat(rd, f.colour)) return std::nullopt;
  if (rd.remaining() != 0) return std::nullopt;
  return f;
}

}  // namespace hl
