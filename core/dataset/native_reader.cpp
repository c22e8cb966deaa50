// Opening a native dataset folder.
#include <fstream>
#include <sstream>

#include "dataset/errors.h"
#include "dataset/native_format.h"

namespace hl {

namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& p) {
  std::error_code ec;
  if (!fs::exists(p, ec)) throw DatasetError(p, 0, "", "file does not exist");
  const auto size = fs::file_size(p, ec);
  if (ec) throw DatasetError(p, 0, "", "cannot read: " + ec.message());
  if (size > 256ull * 1024 * 1024) throw DatasetError(p, 0, "", "file is larger than 256 MiB; refusing to parse it");
  std::ifstream f(p, std::ios::binary);
  if (!f) throw DatasetError(p, 0, "", "cannot open the file for reading");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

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
  Dataset ds = parseNativeYaml(readText(yaml), yaml);
  ds.root = dir;
  ds.table = csv;
  ds.snapshots = parseNativeCsv(readText(csv), ds, csv);
  return ds;
}

}  // namespace hl
