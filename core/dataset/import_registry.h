#pragma once
// The table of dataset formats loadDataset() knows. Each importer reads a folder in place;
// most of them describe plain image files (and 16-bit depth files) that the generic code in
// load.cpp checks and decodes. Importers whose views are assembled, computed or unwrapped
// from the files (pan stacks, stereo pairs, raw catadioptric images) add a decoder and a
// file check of their own.
//
//   const hl::Importer* imp = hl::findImporter("bob");
//   if (imp && imp->detect(dir)) hl::Dataset ds = imp->load(dir, options);

#include <filesystem>
#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "dataset/import_options.h"
#include "dataset/view.h"

namespace hl {

struct Importer {
  const char* name;     // the --format name; Dataset::format is set to it
  const char* summary;  // one line for --help
  bool (*detect)(const std::filesystem::path& dir);
  Dataset (*load)(const std::filesystem::path& dir, const LoadOptions& options);
  // Decodes one snapshot's views; null when every view is a plain file.
  std::vector<View> (*decode)(const Dataset& ds, const Snapshot& s) = nullptr;
  // Checks the files of one snapshot (existence, headers); null for plain files.
  void (*checkFiles)(const Dataset& ds, const Snapshot& s) = nullptr;
};

// In detection order: the first importer whose detect() accepts a folder reads it.
const std::vector<Importer>& importers();
const Importer* findImporter(const std::string& name);

// The generic path for plain views, for importers that mix plain and derived views.
void checkPlainView(const Dataset& ds, const Snapshot& s, size_t view);
View loadPlainView(const Dataset& ds, const Snapshot& s, size_t view);

// Derived views keep several file names in one ViewFiles entry, joined by this character
// (which file-name patterns may not contain).
inline constexpr char kFileListSeparator = '|';
std::vector<std::string> splitFileList(const std::string& s);

}  // namespace hl
