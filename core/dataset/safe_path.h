#pragma once
// File names read from dataset tables must stay inside the dataset folder: no absolute
// paths, no "..", no symbolic links leading out.
//
//   std::filesystem::path p = hl::resolveInside(root, "img/0001.png", csv, 12, "strip_image");

#include <filesystem>
#include <string>

namespace hl {

// Returns root / name after checking it. Throws DatasetError (naming `file`, `line`,
// `field`) for empty, absolute or escaping names, and for links that resolve outside root.
// The file need not exist (missing files are reported by the caller, with context).
std::filesystem::path resolveInside(const std::filesystem::path& root, const std::string& name,
                                    const std::filesystem::path& file, int line, const std::string& field);

}  // namespace hl
