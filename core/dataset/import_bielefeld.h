#pragma once
// Bielefeld-style panorama grid databases (Vardy and Moeller): a folder of PGM panoramas
// named <i>_<j>.pgm (grid cell i along X, j along Y), or cv_<i>_<j>_<suffix>.pgm for
// variants, all taken at one heading. Grid size comes from the names, image size from the
// PGM headers (all must agree), cell spacing from LoadOptions::spacing_m (--spacing) or the
// side file grid.yaml:
//
//   spacing_m: 0.3             # or [dx, dy]; required unless --spacing is given
//   origin_m: [0, 0]           # world position of cell (0, 0), default [0, 0]
//   heading_deg: 0             # heading of every image (CCW from +X), default 0
//   elevation: {top_deg: 30, bottom_deg: -30}   # optional linear elevation model of the rows
//
// Plain files form the set "current" (ids g_<i>_<j>); each cv suffix forms a set of its own
// (ids <suffix>_<i>_<j>). Panoramas: centre column forward, bearing falling to the right.
//
//   hl::LoadOptions o;  o.spacing_m = 0.3;
//   hl::Dataset ds = hl::loadDataset("original", o);

#include <filesystem>
#include <optional>
#include <string>

#include "dataset/dataset.h"
#include "dataset/import_options.h"

namespace hl {

struct BielefeldName {
  int i = 0, j = 0;
  std::string suffix;  // empty for <i>_<j>.pgm
};

// Parses a file name of the layout; nullopt for other files.
std::optional<BielefeldName> parseBielefeldName(const std::string& name);

bool isBielefeldDatabase(const std::filesystem::path& dir);
Dataset loadBielefeldDatabase(const std::filesystem::path& dir, const LoadOptions& options);

}  // namespace hl
