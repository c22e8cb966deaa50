// TUM lists ("timestamp filename") with association by nearest time, and the generic
// whitespace/comma table reader under them.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "util/errors.h"
#include "dataset/import_text.h"
#include "dataset/import_tum.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto l = hl::parseTumFileList(text, "rgb.txt");
    for (const auto& f : l) {
      const long i = hl::nearestInTime(l, f.t + 0.001, 0.02);
      if (i < 0 || static_cast<size_t>(i) >= l.size()) std::abort();  // itself is within the gap
    }
  } catch (const hl::DatasetError&) {
  }
  for (bool commas : {false, true}) {
    try {
      for (const auto& r : hl::parseTextTable(text, "t.txt", 1, 16, commas))
        for (size_t i = 0; i < r.fields.size(); ++i) {
          try {
            (void)hl::rowNumber("t.txt", r, i, "f");
          } catch (const hl::DatasetError&) {
          }
        }
    } catch (const hl::DatasetError&) {
    }
  }
  return 0;
}
