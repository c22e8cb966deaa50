#pragma once
// The native dataset format, version 1 (documented in datasets/README.md):
// a folder with dataset.yaml (views, layout, sensors) and snapshots.csv (one row per
// snapshot), images beside them.
//
//   hl::NativeWriter w("out/lab", meta);          // writes into hidden "out/.lab.partial-<pid>"
//   for (...) w.add(snapshot, views);             // images written as they come
//   w.commit();                                    // tables written, folder renamed into place
//   // destroyed without commit(): the partial folder is removed, nothing is left behind

#include <filesystem>
#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "dataset/view.h"

namespace hl {

inline constexpr int kNativeFormatVersion = 1;

// True if `dir` looks like a native dataset (has dataset.yaml declaring the format).
bool isNativeDataset(const std::filesystem::path& dir);

// Reads dataset.yaml and snapshots.csv (no images decoded). Throws DatasetError.
Dataset loadNativeDataset(const std::filesystem::path& dir);

// Parsers split out for tests and fuzzing: `file` only names the source in errors.
Dataset parseNativeYaml(const std::string& text, const std::filesystem::path& file);
std::vector<Snapshot> parseNativeCsv(const std::string& text, const Dataset& meta, const std::filesystem::path& file);

// Serialisers (deterministic text).
std::string nativeYaml(const Dataset& ds);
std::string nativeCsv(const Dataset& ds);

class NativeWriter {
 public:
  // `meta` gives name, views, layout and sonar config; its snapshots are ignored.
  // Refuses an existing destination unless `overwrite`, and with it anything but a folder
  // (a file, a symbolic link). Removes partial folders of `dest` left by processes that no
  // longer run (the CLI does so first, to say which).
  NativeWriter(std::filesystem::path dest, Dataset meta, bool overwrite = false);
  ~NativeWriter();
  NativeWriter(const NativeWriter&) = delete;
  NativeWriter& operator=(const NativeWriter&) = delete;

  // Writes the views' images as <id>_<view>.png and <id>_<view>_depth.png and records the row.
  // The snapshot's `views` file names are filled in by the writer.
  void add(Snapshot snap, const std::vector<View>& views);
  // Writes the tables, then renames the folder into place. After this the dataset exists.
  void commit();
  const std::filesystem::path& partialDir() const { return tmp_; }

 private:
  std::filesystem::path dest_, tmp_;
  Dataset meta_;
  bool overwrite_ = false, committed_ = false;
};

}  // namespace hl
