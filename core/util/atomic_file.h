#pragma once
// Whole-file writes that a kill never leaves half done: the text goes to a temporary file in
// the same folder, which is then renamed over the target (atomic within one file system).
//
//   hl::writeFileAtomic("results/field.json", json);   // throws std::runtime_error naming the file

#include <filesystem>
#include <string>

namespace hl {

void writeFileAtomic(const std::filesystem::path& path, const std::string& text);

}  // namespace hl
