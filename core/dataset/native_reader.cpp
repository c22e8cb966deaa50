// Opening a native dataset folder.
#include <fstream>
#include <sstream>

#include "dataset/import_text.h"
#include "dataset/native_format.h"
#include "util/errors.h"

namespace hl {

namespace fs = std::filesystem;

bool isNativeDataset(const fs::path& dir) {
  std::error_code ec;
  const fs::path y = dir / "dataset.yaml";
  if (!fs::is_regular_file(y, ec)) return false;
  std::ifstream f(y);
  std::string line;
  for (int i = 0; i < 20 && std::getline(f, line); ++i)
    if (line.rfind("format: hominglab-dataset", 0) == 0) return true;
  return false;
}

Dataset loadNativeDataset(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw DatasetError(dir, 0, "", "not a folder");
  const fs::path yaml = dir / "dataset.yaml", csv = dir / "snapshots.csv";
  Dataset ds = parseNativeYaml(readTextFile(yaml), yaml);
  ds.root = dir;
  ds.table = csv;
  ds.snapshots = parseNativeCsv(readTextFile(csv), ds, csv);
  return ds;
}

}  // namespace hl
