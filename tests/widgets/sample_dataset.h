#pragma once
// A small native dataset written with the real writer: views "pano" (colour, no depth)
// and "strip" (grey stereo strip of 5 x 24x18, with depth), snapshots s0.. with varied readings
// (s0 has every reading, s1 none but ground truth, others some).
//
//   hl::test::TempDir tmp;
//   auto dir = hl::test::writeSampleDataset(tmp.path() / "lab", 3);

#include <filesystem>

#include "dataset/dataset.h"
#include "dataset/view.h"

namespace hl::test {

inline constexpr int kPanoWidth = 72, kPanoHeight = 16;
inline constexpr int kStripWidth = 120, kStripHeight = 18;

Dataset sampleMeta();
// Synthetic images for snapshot `k`: the strip's depth is 1 + 0.05 u metres, with no reading in rows 0-2.
std::vector<View> sampleViews(const Dataset& meta, int k);
Snapshot sampleSnapshot(int k);
std::filesystem::path writeSampleDataset(const std::filesystem::path& dest, int snapshots);

}  // namespace hl::test
