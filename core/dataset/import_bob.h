#pragma once
// BoB robotics ImageDatabase (grid and route databases), read in place.
//
//   hl::Dataset ds = hl::loadDataset("bob-example_grid");   // detected by database_entries.csv
//
// Conventions (checked against the example route: the direction of travel between
// successive entries matches): BoB headings are degrees clockwise from the world +Y axis,
// so heading = 90 deg - Heading [degrees], counter-clockwise from +X as everywhere here.
// Positions are millimetres (divided by 1000); Z [mm] becomes Pose::z. Unwrapped panoramas
// (isPanoramic, or needsUnwrapping 0 with width >= 3 x height, as the ant-world renders
// are) become a `panorama` view with the centre column looking forward and no elevation
// model (BoB does not record the vertical field of view). Grid databases form the set
// "current" with ids g_<x>_<y>[_<z>]; routes form one set named after the folder, with
// ids r_00000, r_00001, ... in file order. Empty or "nan" pose fields (BoB writes NaN for
// unknown poses) mean "no ground truth"; extra user columns are ignored.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "dataset/import_options.h"

namespace hl {

struct BobMetadata {
  bool grid = false;                 // metadata.type
  std::array<double, 3> begin_mm{};  // grid.beginAtMM
  std::array<double, 3> separation_mm{};
  std::array<int, 3> size{};  // grid.size
  int width = 0, height = 0;  // camera.resolution
  bool panoramic = false, needs_unwrapping = false, greyscale = false;
};

struct BobEntry {
  int line = 0;
  std::optional<Pose> pose;  // already converted (m, rad CCW from +X)
  std::string file;
  std::optional<std::array<int, 3>> cell;
};

BobMetadata parseBobMetadata(const std::string& text, const std::filesystem::path& file);
std::vector<BobEntry> parseBobEntries(const std::string& text, const std::filesystem::path& file, bool grid);

bool isBobDatabase(const std::filesystem::path& dir);
Dataset loadBobDatabase(const std::filesystem::path& dir, const LoadOptions& options);

}  // namespace hl
