#include "dataset/load.h"

#include "dataset/errors.h"
#include "dataset/image_io.h"
#include "dataset/native_format.h"
#include "dataset/safe_path.h"

namespace hl {

namespace fs = std::filesystem;

namespace {

std::string sizeText(int w, int h) { return std::to_string(w) + " x " + std::to_string(h); }

// Every referenced file exists inside the folder and its header agrees with the view spec.
void checkFiles(const Dataset& ds) {
  for (const Snapshot& s : ds.snapshots) {
    if (s.views.size() != ds.views.size())
      throw DatasetError(ds.table, s.line, "", "snapshot '" + s.id + "' does not list a file for every view");
    for (size_t i = 0; i < ds.views.size(); ++i) {
      const ViewSpec& spec = ds.views[i];
      const cv::Size want = spec.imageSize();
      const fs::path img = resolveInside(ds.root, s.views[i].image, ds.table, s.line, spec.name + "_image");
      ImageHeader h;
      try {
        h = probeImage(img);
      } catch (const DatasetError& e) {
        throw DatasetError(ds.table, s.line, spec.name + "_image", e.what());
      }
      if (h.width != want.width || h.height != want.height)
        throw DatasetError(ds.table, s.line, spec.name + "_image",
                           img.string() + " is " + sizeText(h.width, h.height) + ", view '" + spec.name + "' needs " +
                               sizeText(want.width, want.height));
      if (!spec.has_depth()) continue;
      const fs::path dep = resolveInside(ds.root, s.views[i].depth, ds.table, s.line, spec.name + "_depth");
      try {
        h = probeImage(dep);
      } catch (const DatasetError& e) {
        throw DatasetError(ds.table, s.line, spec.name + "_depth", e.what());
      }
      if (h.width != want.width || h.height != want.height)
        throw DatasetError(ds.table, s.line, spec.name + "_depth",
                           dep.string() + " is " + sizeText(h.width, h.height) + ", its image is " +
                               sizeText(want.width, want.height));
      if (h.bit_depth != 16 || h.channels != 1)
        throw DatasetError(ds.table, s.line, spec.name + "_depth",
                           dep.string() + " must be a 16-bit single-channel image, it is " +
                               std::to_string(h.bit_depth) + "-bit with " + std::to_string(h.channels) + " channel(s)");
    }
  }
}

}  // namespace

std::vector<std::string> datasetFormats() { return {"native"}; }

Dataset loadDataset(const fs::path& path, const std::string& format) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw DatasetError(path, 0, "", "does not exist");
  if (!fs::is_directory(path, ec)) throw DatasetError(path, 0, "", "is not a folder; a dataset is a folder");
  Dataset ds;
  if (format == "native" || ((format.empty() || format == "auto") && isNativeDataset(path))) {
    ds = loadNativeDataset(path);
  } else if (format.empty() || format == "auto") {
    throw DatasetError(path, 0, "", "no supported dataset found here (expected dataset.yaml of the native format)");
  } else {
    throw DatasetError(path, 0, "--format", "unknown format '" + format + "'");
  }
  checkFiles(ds);
  return ds;
}

std::vector<View> loadViews(const Dataset& ds, const Snapshot& s) {
  std::vector<View> out;
  for (size_t i = 0; i < ds.views.size() && i < s.views.size(); ++i) {
    const ViewSpec& spec = ds.views[i];
    View v;
    v.spec = spec;
    const fs::path img = resolveInside(ds.root, s.views[i].image, ds.table, s.line, spec.name + "_image");
    v.image = readImage(img);
    if (v.image.size() != spec.imageSize())
      throw DatasetError(img, 0, "size",
                         "image is " + sizeText(v.image.cols, v.image.rows) + ", view '" + spec.name + "' needs " +
                             sizeText(spec.imageSize().width, spec.imageSize().height));
    if (spec.has_depth()) {
      const fs::path dep = resolveInside(ds.root, s.views[i].depth, ds.table, s.line, spec.name + "_depth");
      v.depth = readDepth(dep, spec.depth, spec.imageSize());
    }
    out.push_back(std::move(v));
  }
  return out;
}

ValidationReport validateDataset(const Dataset& ds, const JobContext& ctx) {
  ValidationReport r;
  const size_t n = ds.snapshots.size();
  for (size_t i = 0; i < n; ++i) {
    ctx.throwIfCancelled();
    try {
      const auto views = loadViews(ds, ds.snapshots[i]);
      for (const auto& v : views) r.images_checked += v.depth.empty() ? 1 : 2;
    } catch (const std::exception& e) {
      r.errors.push_back(e.what());
    }
    ctx.report(double(i + 1) / double(n), "checking images");
  }
  return r;
}

}  // namespace hl
