#include "dataset/safe_path.h"

#include "util/errors.h"

namespace hl {

namespace fs = std::filesystem;

fs::path resolveInside(const fs::path& root, const std::string& name, const fs::path& file, int line,
                       const std::string& field) {
  if (name.empty()) throw DatasetError(file, line, field, "file name is empty");
  if (name.find('\0') != std::string::npos) throw DatasetError(file, line, field, "file name contains a NUL byte");
  const fs::path rel(name);
  if (rel.is_absolute() || rel.has_root_name() || rel.has_root_directory())
    throw DatasetError(file, line, field,
                       "absolute path '" + name + "' is not allowed; names are relative to the dataset folder");
  for (const auto& part : rel)
    if (part == "..") throw DatasetError(file, line, field, "path '" + name + "' leads out of the dataset folder");
  const fs::path full = root / rel;
  std::error_code ec;
  if (fs::exists(full, ec)) {
    // Links are fine as long as the final target stays inside the dataset folder.
    const fs::path real_root = fs::weakly_canonical(root, ec);
    const fs::path real = fs::weakly_canonical(full, ec);
    if (ec) throw DatasetError(file, line, field, "cannot resolve '" + name + "': " + ec.message());
    const fs::path rel_real = real.lexically_relative(real_root);
    if (rel_real.empty() || *rel_real.begin() == "..")
      throw DatasetError(file, line, field,
                         "'" + name + "' is a link to '" + real.string() + "', outside the dataset folder");
  }
  return full;
}

}  // namespace hl
