#pragma once
// Opening datasets of any supported format, and decoding one snapshot's images.
//
//   hl::Dataset ds = hl::loadDataset("datasets/lab-stereo");     // auto-detects the format
//   hl::LoadOptions o;  o.format = "bielefeld";  o.spacing_m = 0.3;
//   hl::Dataset grid = hl::loadDataset("vardy/original", o);     // forced format, with options
//   std::vector<hl::View> views = hl::loadViews(ds, ds.snapshots.front());
//   hl::ValidationReport r = hl::validateDataset(ds);            // decodes every image
//   for (const std::string& w : ds.warnings) std::cerr << "warning: " << w << '\n';

#include <filesystem>
#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "dataset/import_options.h"
#include "dataset/view.h"
#include "jobs/progress.h"

namespace hl {

// Reads metadata and the snapshot table; checks that every referenced file exists inside
// the dataset folder and that image headers agree with the view specs, then the data's
// consistency (checkConsistency: errors throw, the rest land in Dataset::warnings). Throws
// DatasetError. Never writes to the folder. `format` "" or "auto" detects; any name of
// datasetFormats() forces it. `ctx` reports progress over the snapshots and cancels (Cancelled).
Dataset loadDataset(const std::filesystem::path& path, const std::string& format = "auto");
Dataset loadDataset(const std::filesystem::path& path, const LoadOptions& options, const JobContext& ctx = {});

// The format names loadDataset accepts (besides "auto"), in detection order.
std::vector<std::string> datasetFormats();
// The format auto-detection picks for a folder, or "" when none fits.
std::string detectFormat(const std::filesystem::path& path);

// Decodes the images of one snapshot (one View per dataset view). Throws DatasetError
// naming the file when an image is corrupt, of the wrong size or type, or its depth is invalid.
std::vector<View> loadViews(const Dataset& ds, const Snapshot& snap);

// A panorama as it looks after the robot turned by `turn` (rad, CCW), rounded to whole columns
// (--rotate-views; image and depth). Other view kinds are left as they are.
void turnPanorama(View& view, double turn);

struct ValidationReport {
  std::vector<std::string> errors;  // each names file, line or field
  int images_checked = 0;
  bool ok() const { return errors.empty(); }
};

// Decodes every image of every snapshot; collects all problems instead of stopping at the first.
ValidationReport validateDataset(const Dataset& ds, const JobContext& ctx = {});

}  // namespace hl
