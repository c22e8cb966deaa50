// CSV tables: the strict reader, BoB's database_entries.csv and the native snapshots.csv.
// Only DatasetError may come out; anything else (a crash, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "util/csv.h"
#include "util/errors.h"
#include "dataset/import_bob.h"
#include "dataset/native_format.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const hl::CsvTable t = hl::parseCsv(text, "fuzz.csv");
    for (const auto& row : t.rows)
      for (int c = 0; c < static_cast<int>(t.header.size()); ++c) {
        (void)hl::csvOptionalNumber(t, row, c, "f");
        (void)hl::csvOptionalInt(t, row, c, "f");
      }
  } catch (const hl::DatasetError&) {
  }
  for (bool grid : {false, true}) {
    try {
      (void)hl::parseBobEntries(text, "database_entries.csv", grid);
    } catch (const hl::DatasetError&) {
    }
  }
  try {
    hl::Dataset meta;
    meta.views.push_back(hl::ViewSpec::makePinhole("cam", hl::ViewKind::Rgbd, hl::pinholeFromFov(8, 6, 1.0)));
    hl::GridLayout g;
    g.nx = g.ny = 3;
    meta.grid = g;
    (void)hl::parseNativeCsv(text, meta, "snapshots.csv");
  } catch (const hl::DatasetError&) {
  }
  return 0;
}
