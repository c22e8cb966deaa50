// Image headers (PNG, PGM/PPM, JPEG) as probeImageBytes reads them before any decoding, and
// small PNGs and JPEGs through decodePng and decodeJpeg (libpng and libjpeg, our error handlers).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "dataset/image_io.h"
#include "dataset/jpeg_decode.h"
#include "dataset/png_decode.h"
#include "util/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const hl::ImageHeader h = hl::probeImageBytes(std::string(reinterpret_cast<const char*>(data), size), "fuzz.img");
    // Whatever is accepted is within the stated limits.
    if (h.width <= 0 || h.height <= 0 || h.width > hl::kMaxImageSide || h.height > hl::kMaxImageSide ||
        static_cast<long long>(h.width) * h.height > hl::kMaxImagePixels)
      std::abort();
    if ((h.format == "png" || h.format == "jpeg") && static_cast<long long>(h.width) * h.height <= (1 << 16)) {
      const std::string bytes(reinterpret_cast<const char*>(data), size);
      const cv::Mat m = h.format == "png" ? hl::decodePng(bytes, "fuzz.png") : hl::decodeJpeg(bytes, "fuzz.jpg");
      if (m.cols != h.width || m.rows != h.height) std::abort();  // the header probe and the decoder agree
    }
  } catch (const hl::DatasetError&) {
  }
  return 0;
}
