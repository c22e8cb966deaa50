// File-name patterns: the first line is the pattern, the second a file name to match; the
// Bielefeld name parser and IMU axis strings get the raw input too.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "dataset/import_bielefeld.h"
#include "dataset/import_imu.h"
#include "dataset/import_pattern.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const size_t nl = text.find('\n');
  const std::string pat = text.substr(0, nl), name = nl == std::string::npos ? "" : text.substr(nl + 1);
  try {
    const hl::FilePattern p = hl::parseFilePattern(pat, {"x", "y", "pan", "k"}, "image");
    if (auto m = p.match(name)) {
      // Formatting the fields read from a name gives a name that matches again.
      if (!p.match(p.format(*m))) std::abort();
    }
    (void)p.format({{"x", "12"}, {"y", "-3"}, {"pan", "25.5"}});
  } catch (const std::invalid_argument&) {
  }
  (void)hl::parseBielefeldName(text);
  try {
    (void)hl::parseImuAxes(text);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
