#pragma once
// Writing any loaded dataset in the native format: every snapshot's views are decoded
// (assembled, matched or unwrapped as the importer says) and written by NativeWriter, so
// an interrupted or failed conversion leaves nothing behind.
//
//   hl::Dataset src = hl::loadDataset("../shared/datasets/bob-example_grid");
//   hl::convertToNative(src, "out/bob-grid", /*overwrite=*/false, ctx);

#include <filesystem>

#include "dataset/dataset.h"
#include "jobs/progress.h"

namespace hl {

// Throws DatasetError for unreadable input, std::runtime_error / std::invalid_argument for
// output problems (destination exists, is the source), Cancelled when ctx is cancelled.
void convertToNative(const Dataset& src, const std::filesystem::path& dest, bool overwrite, const JobContext& ctx = {});

}  // namespace hl
