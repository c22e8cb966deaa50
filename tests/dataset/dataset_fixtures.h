#pragma once
// A small native dataset with every view kind, written by NativeWriter, for tests to read
// back and to break in controlled ways.

#include <filesystem>

#include "dataset/dataset.h"

namespace hl::test {

// Writes 3 snapshots (home, current, a route one) with a panorama, a stereo strip, an rgbd
// view and a mono view; returns the dataset folder (dir / "ds").
std::filesystem::path writeSmallDataset(const std::filesystem::path& dir);
Dataset smallDatasetMeta();

}  // namespace hl::test
