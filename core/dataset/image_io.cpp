#include "dataset/image_io.h"

#include "util/atomic_file.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "dataset/jpeg_decode.h"
#include "dataset/png_decode.h"
#include "util/errors.h"

namespace hl {

namespace fs = std::filesystem;

namespace {

uint32_t be32(const std::string& b, size_t at) {
  return (uint32_t(uint8_t(b[at])) << 24) | (uint32_t(uint8_t(b[at + 1])) << 16) | (uint32_t(uint8_t(b[at + 2])) << 8) |
         uint32_t(uint8_t(b[at + 3]));
}
uint16_t be16(const std::string& b, size_t at) { return uint16_t((uint8_t(b[at]) << 8) | uint8_t(b[at + 1])); }

void checkSize(const ImageHeader& h, const fs::path& name) {
  if (h.width <= 0 || h.height <= 0)
    throw DatasetError(name, 0, "header",
                       "image has no pixels (" + std::to_string(h.width) + " x " + std::to_string(h.height) + ")");
  if (h.width > kMaxImageSide || h.height > kMaxImageSide ||
      static_cast<long long>(h.width) * h.height > kMaxImagePixels)
    throw DatasetError(name, 0, "header",
                       "image is " + std::to_string(h.width) + " x " + std::to_string(h.height) +
                           ", above the limit of " + std::to_string(kMaxImageSide) + " per side and " +
                           std::to_string(kMaxImagePixels) + " pixels; refusing to decode it");
}

ImageHeader probePng(const std::string& b, const std::string& tail, const fs::path& name) {
  if (b.size() < 33) throw DatasetError(name, 0, "header", "PNG file is truncated (no complete IHDR chunk)");
  if (be32(b, 8) != 13 || b.compare(12, 4, "IHDR") != 0) throw DatasetError(name, 0, "header", "PNG has no IHDR chunk");
  ImageHeader h;
  h.format = "png";
  const uint32_t w = be32(b, 16), hh = be32(b, 20);
  h.width = w > 0x7fffffffu ? -1 : static_cast<int>(w);
  h.height = hh > 0x7fffffffu ? -1 : static_cast<int>(hh);
  h.bit_depth = uint8_t(b[24]);
  switch (uint8_t(b[25])) {
    case 0: h.channels = 1; break;
    case 2: h.channels = 3; break;
    case 3: h.channels = 3; break;  // palette
    case 4: h.channels = 2; break;
    case 6: h.channels = 4; break;
    default: throw DatasetError(name, 0, "header", "PNG colour type " + std::to_string(uint8_t(b[25])) + " is invalid");
  }
  checkSize(h, name);
  // A complete PNG ends with an IEND chunk; its absence means the file was cut short.
  if (tail.size() < 8 || tail.compare(tail.size() - 8, 4, "IEND") != 0)
    throw DatasetError(name, 0, "data", "PNG file is truncated (no IEND chunk at the end)");
  return h;
}

ImageHeader probeNetpbm(const std::string& b, uintmax_t file_size, const fs::path& name) {
  ImageHeader h;
  const char kind = b[1];
  h.format = (kind == '5' || kind == '2') ? "pgm" : "ppm";
  h.channels = h.format == "pgm" ? 1 : 3;
  size_t pos = 2;
  long long vals[3] = {0, 0, 0};
  for (long long& v : vals) {
    // Skip whitespace and comments.
    while (pos < b.size() && (std::isspace(uint8_t(b[pos])) || b[pos] == '#')) {
      if (b[pos] == '#')
        while (pos < b.size() && b[pos] != '\n') ++pos;
      else
        ++pos;
    }
    if (pos >= b.size()) throw DatasetError(name, 0, "header", "PGM/PPM header is truncated");
    if (!std::isdigit(uint8_t(b[pos]))) throw DatasetError(name, 0, "header", "PGM/PPM header field is not a number");
    v = 0;
    while (pos < b.size() && std::isdigit(uint8_t(b[pos]))) {
      v = v * 10 + (b[pos] - '0');
      if (v > 1000000000LL) throw DatasetError(name, 0, "header", "PGM/PPM header number is absurdly large");
      ++pos;
    }
  }
  h.width = static_cast<int>(vals[0]);
  h.height = static_cast<int>(vals[1]);
  if (vals[2] < 1 || vals[2] > 65535)
    throw DatasetError(name, 0, "maxval", "PGM/PPM maxval must be 1..65535, got " + std::to_string(vals[2]));
  h.bit_depth = vals[2] > 255 ? 16 : 8;
  checkSize(h, name);
  if (kind == '5' || kind == '6') {
    if (pos >= b.size() || !std::isspace(uint8_t(b[pos])))
      throw DatasetError(name, 0, "header", "PGM/PPM header is truncated");
    ++pos;  // exactly one whitespace byte before the raster
    const long long need = static_cast<long long>(h.width) * h.height * h.channels * (h.bit_depth / 8);
    const long long have = static_cast<long long>(file_size) - static_cast<long long>(pos);
    if (have < need)
      throw DatasetError(
          name, 0, "data",
          "PGM/PPM raster is truncated: " + std::to_string(have) + " of " + std::to_string(need) + " bytes");
  }
  return h;
}

ImageHeader probeJpeg(const std::string& b, const fs::path& name) {
  size_t pos = 2;
  while (pos + 9 < b.size()) {
    if (uint8_t(b[pos]) != 0xFF) throw DatasetError(name, 0, "header", "JPEG marker expected");
    const uint8_t m = uint8_t(b[pos + 1]);
    if (m == 0xFF) {
      ++pos;
      continue;
    }
    const uint16_t len = be16(b, pos + 2);
    const bool sof = m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC;
    if (sof) {
      ImageHeader h;
      h.format = "jpeg";
      h.bit_depth = uint8_t(b[pos + 4]);
      h.height = be16(b, pos + 5);
      h.width = be16(b, pos + 7);
      h.channels = pos + 9 < b.size() ? uint8_t(b[pos + 9]) : 0;
      checkSize(h, name);
      return h;
    }
    if (len < 2) throw DatasetError(name, 0, "header", "JPEG segment length is invalid");
    pos += 2 + len;
  }
  throw DatasetError(name, 0, "header", "JPEG file is truncated (no frame header)");
}

std::string readAll(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw DatasetError(path, 0, "", "file does not exist");
  if (!fs::is_regular_file(path, ec)) throw DatasetError(path, 0, "", "not a regular file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw DatasetError(path, 0, "", "cannot open the file for reading");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

namespace {

ImageHeader probe(const std::string& head, uintmax_t file_size, const std::string& tail, const fs::path& name) {
  const std::string& b = head;
  if (b.size() < 8)
    throw DatasetError(name, 0, "header", "file is too short to be an image (" + std::to_string(b.size()) + " bytes)");
  if (b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return probePng(b, tail, name);
  if (b[0] == 'P' && (b[1] == '5' || b[1] == '6' || b[1] == '2' || b[1] == '3')) return probeNetpbm(b, file_size, name);
  if (uint8_t(b[0]) == 0xFF && uint8_t(b[1]) == 0xD8) return probeJpeg(b, name);
  throw DatasetError(name, 0, "header", "not a PNG, PGM/PPM or JPEG image");
}

}  // namespace

namespace {

// A JPEG cut short decodes without an error (libjpeg fills the rest grey and warns), so the
// whole marker structure is walked: segments by their lengths, entropy-coded data up to the
// next marker that is neither a stuffed byte nor a restart, until the end-of-image marker.
void checkJpegComplete(const std::string& b, const fs::path& name) {
  size_t pos = 2;  // after SOI
  const size_t n = b.size();
  auto truncated = [&](const std::string& where) {
    return DatasetError(name, 0, "data",
                        "JPEG file is truncated (" + where + " at byte " + std::to_string(pos) + " of " +
                            std::to_string(n) + ", no end-of-image marker)");
  };
  while (pos + 1 < n) {
    if (uint8_t(b[pos]) != 0xFF)
      throw DatasetError(name, 0, "data", "JPEG marker expected at byte " + std::to_string(pos));
    const uint8_t m = uint8_t(b[pos + 1]);
    if (m == 0xFF) {  // fill byte
      ++pos;
      continue;
    }
    if (m == 0xD9) return;                        // EOI
    if (m == 0x01 || (m >= 0xD0 && m <= 0xD7)) {  // markers without a length
      pos += 2;
      continue;
    }
    if (pos + 3 >= n) throw truncated("a segment header");
    const size_t len = be16(b, pos + 2);
    if (len < 2) throw DatasetError(name, 0, "data", "JPEG segment length is invalid at byte " + std::to_string(pos));
    if (pos + 2 + len > n) throw truncated("a segment");
    pos += 2 + len;
    if (m != 0xDA) continue;
    // Entropy-coded data after SOS: runs until 0xFF followed by a byte other than 0x00 (a
    // stuffed 0xFF) or a restart marker.
    while (pos + 1 < n) {
      if (uint8_t(b[pos]) == 0xFF) {
        const uint8_t next = uint8_t(b[pos + 1]);
        if (next != 0x00 && !(next >= 0xD0 && next <= 0xD7) && next != 0xFF) break;
      }
      ++pos;
    }
    if (pos + 1 >= n) throw truncated("the image data");
  }
  throw truncated("the end of the file");
}

}  // namespace

ImageHeader probeImageBytes(const std::string& b, const fs::path& name) {
  const ImageHeader h = probe(b, b.size(), b.size() >= 12 ? b.substr(b.size() - 12) : b, name);
  if (h.format == "jpeg") checkJpegComplete(b, name);  // the whole file is at hand here
  return h;
}

// Reads only the first 64 KiB and the last 12 bytes: enough for every header and for
// PNG's end marker, so probing a large dataset stays cheap.
ImageHeader probeImage(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw DatasetError(path, 0, "", "file does not exist");
  if (!fs::is_regular_file(path, ec)) throw DatasetError(path, 0, "", "not a regular file");
  const uintmax_t size = fs::file_size(path, ec);
  std::ifstream f(path, std::ios::binary);
  if (!f || ec) throw DatasetError(path, 0, "", "cannot open the file for reading");
  std::string head(static_cast<size_t>(std::min<uintmax_t>(size, 65536)), '\0');
  f.read(head.data(), static_cast<std::streamsize>(head.size()));
  std::string tail(static_cast<size_t>(std::min<uintmax_t>(size, 12)), '\0');
  f.seekg(static_cast<std::streamoff>(size - tail.size()));
  f.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  if (!f) throw DatasetError(path, 0, "", "cannot read the file");
  return probe(head, size, tail, path);
}

namespace {

cv::Mat decode(const fs::path& path, ImageHeader& h) {
  const std::string bytes = readAll(path);
  h = probeImageBytes(bytes, path);  // refuses absurd sizes before decoding
  cv::Mat buf(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  cv::Mat img;
  try {
    if (h.format == "png")
      img = decodePng(bytes, path);
    else if (h.format == "jpeg")
      img = decodeJpeg(bytes, path);
    else
      img = cv::imdecode(buf, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw DatasetError(path, 0, "data", std::string("image cannot be decoded: ") + e.what());
  }
  if (img.empty()) throw DatasetError(path, 0, "data", "image cannot be decoded (corrupt data)");
  if (img.cols != h.width || img.rows != h.height)
    throw DatasetError(path, 0, "data", "decoded size disagrees with the header");
  return img;
}

}  // namespace

cv::Mat readImage(const fs::path& path) {
  ImageHeader h;
  cv::Mat img = decode(path, h);
  if (img.depth() == CV_16U) img.convertTo(img, CV_8U, 1.0 / 257.0);
  if (img.depth() != CV_8U) throw DatasetError(path, 0, "type", "expected an 8- or 16-bit image");
  if (img.channels() == 4) cv::cvtColor(img, img, cv::COLOR_BGRA2BGR);
  if (img.channels() == 2) cv::extractChannel(img, img, 0);
  return img;
}

cv::Mat decodeDepth(const cv::Mat& raw, const DepthEncoding& enc) {
  cv::Mat out(raw.size(), CV_32FC1);
  for (int r = 0; r < raw.rows; ++r) {
    const uint16_t* in = raw.ptr<uint16_t>(r);
    float* o = out.ptr<float>(r);
    for (int c = 0; c < raw.cols; ++c) {
      if (in[c] == 0) {
        o[c] = 0.0f;
      } else if (enc.kind == DepthEncoding::Kind::Disparity16) {
        o[c] = static_cast<float>(enc.focal * enc.baseline / (in[c] * enc.scale));
      } else {
        o[c] = static_cast<float>(in[c] * enc.scale);
      }
    }
  }
  return out;
}

cv::Mat encodeDepth(const cv::Mat& metres, const DepthEncoding& enc) {
  CV_Assert(metres.type() == CV_32FC1);
  cv::Mat out(metres.size(), CV_16UC1);
  for (int r = 0; r < metres.rows; ++r) {
    const float* in = metres.ptr<float>(r);
    uint16_t* o = out.ptr<uint16_t>(r);
    for (int c = 0; c < metres.cols; ++c) {
      const double m = in[c];
      if (!(m > 0) || !std::isfinite(m)) {
        o[c] = 0;
        continue;
      }
      const double units =
          enc.kind == DepthEncoding::Kind::Disparity16 ? enc.focal * enc.baseline / m / enc.scale : m / enc.scale;
      o[c] = static_cast<uint16_t>(std::clamp(std::lround(units), 1L, 65535L));
    }
  }
  return out;
}

cv::Mat readDepth(const fs::path& path, const DepthEncoding& enc, cv::Size expected) {
  if (enc.kind == DepthEncoding::Kind::None)
    throw DatasetError(path, 0, "depth", "the view declares no depth encoding");
  ImageHeader h;
  cv::Mat raw = decode(path, h);
  if (raw.type() != CV_16UC1)
    throw DatasetError(path, 0, "type",
                       "depth must be a 16-bit single-channel image, got " + std::to_string(h.bit_depth) +
                           "-bit with " + std::to_string(raw.channels()) + " channel(s)");
  if (!expected.empty() && raw.size() != expected)
    throw DatasetError(path, 0, "size",
                       "depth is " + std::to_string(raw.cols) + " x " + std::to_string(raw.rows) + ", the view needs " +
                           std::to_string(expected.width) + " x " + std::to_string(expected.height));
  return decodeDepth(raw, enc);
}

std::string encodePng(const cv::Mat& image, const std::string& what) {
  const std::vector<int> params = {cv::IMWRITE_PNG_COMPRESSION, 9};
  std::vector<uint8_t> buf;
  if (!cv::imencode(".png", image, buf, params)) throw std::runtime_error("cannot encode PNG for " + what);
  return std::string(buf.begin(), buf.end());
}

void writePng(const fs::path& path, const cv::Mat& image) { writeFileAtomic(path, encodePng(image, path.string())); }

}  // namespace hl
