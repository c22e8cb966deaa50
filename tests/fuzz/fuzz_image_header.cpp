// Image headers (PNG, PGM/PPM, JPEG) as probeImageBytes reads them before any decoding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "util/errors.h"
#include "dataset/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const hl::ImageHeader h = hl::probeImageBytes(std::string(reinterpret_cast<const char*>(data), size), "fuzz.img");
    // Whatever is accepted is within the stated limits.
    if (h.width <= 0 || h.height <= 0 || h.width > hl::kMaxImageSide || h.height > hl::kMaxImageSide ||
        static_cast<long long>(h.width) * h.height > hl::kMaxImagePixels)
      std::abort();
  } catch (const hl::DatasetError&) {
  }
  return 0;
}
