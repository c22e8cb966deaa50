#include "dataset/load.h"

#include <cmath>

#include <opencv2/core.hpp>

#include "dataset/consistency.h"
#include "dataset/image_io.h"
#include "dataset/import_registry.h"
#include "dataset/safe_path.h"
#include "geometry/angles.h"
#include "util/errors.h"
#include "util/random.h"

namespace hl {

namespace fs = std::filesystem;

namespace {

std::string sizeText(int w, int h) { return std::to_string(w) + " x " + std::to_string(h); }

}  // namespace

std::vector<std::string> splitFileList(const std::string& s) {
  std::vector<std::string> out;
  size_t b = 0;
  while (true) {
    const size_t e = s.find(kFileListSeparator, b);
    out.push_back(s.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if (e == std::string::npos) break;
    b = e + 1;
  }
  return out;
}

// The referenced file exists inside the folder and its header agrees with the view spec.
void checkPlainView(const Dataset& ds, const Snapshot& s, size_t i) {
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
  if (!spec.has_depth()) return;
  const fs::path dep = resolveInside(ds.root, s.views[i].depth, ds.table, s.line, spec.name + "_depth");
  try {
    h = probeImage(dep);
  } catch (const DatasetError& e) {
    throw DatasetError(ds.table, s.line, spec.name + "_depth", e.what());
  }
  if (h.width != want.width || h.height != want.height)
    throw DatasetError(
        ds.table, s.line, spec.name + "_depth",
        dep.string() + " is " + sizeText(h.width, h.height) + ", its image is " + sizeText(want.width, want.height));
  if (h.bit_depth != 16 || h.channels != 1)
    throw DatasetError(ds.table, s.line, spec.name + "_depth",
                       dep.string() + " must be a 16-bit single-channel image, it is " + std::to_string(h.bit_depth) +
                           "-bit with " + std::to_string(h.channels) + " channel(s)");
}

View loadPlainView(const Dataset& ds, const Snapshot& s, size_t i) {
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
  return v;
}

std::vector<std::string> datasetFormats() {
  std::vector<std::string> out;
  for (const auto& i : importers()) out.push_back(i.name);
  return out;
}

std::string detectFormat(const fs::path& path) {
  for (const auto& i : importers())
    if (i.detect(path)) return i.name;
  return "";
}

namespace {

// Columns rolled so that column u of the result is column u - k of `m` (k taken modulo the width).
cv::Mat rollColumns(const cv::Mat& m, int k) {
  const int w = m.cols;
  k = ((k % w) + w) % w;
  if (m.empty() || k == 0) return m;
  cv::Mat out(m.size(), m.type());
  m.colRange(w - k, w).copyTo(out.colRange(0, k));
  m.colRange(0, w - k).copyTo(out.colRange(k, w));
  return out;
}

// --rotate-views: a whole number of columns of the first view, drawn per snapshot.
void turnViews(Dataset& ds, unsigned long long seed) {
  for (const ViewSpec& v : ds.views)
    if (v.kind != ViewKind::Panorama)
      throw DatasetError(ds.table, 0, "--rotate-views",
                         "view '" + v.name + "' is a " + toString(v.kind) + "; only panoramas can be turned");
  const int columns = ds.views.empty() ? 0 : ds.views.front().panorama.width;
  if (columns <= 0) return;
  for (size_t k = 0; k < ds.snapshots.size(); ++k) {
    Snapshot& s = ds.snapshots[k];
    Rng rng(hashCombine(seed, k));
    s.view_turn = rng.below(columns) * kTwoPi / columns;
    if (s.ground_truth) s.ground_truth->heading = wrap(s.ground_truth->heading + s.view_turn);
    if (s.compass) s.compass = wrap(*s.compass + s.view_turn);
  }
}

}  // namespace

Dataset loadDataset(const fs::path& path, const std::string& format) {
  LoadOptions o;
  o.format = format;
  return loadDataset(path, o);
}

Dataset loadDataset(const fs::path& path, const LoadOptions& opt, const JobContext& ctx) {
  if (const std::string p = opt.check(); !p.empty()) throw DatasetError(path, 0, "options", p);
  std::error_code ec;
  if (!fs::exists(path, ec)) throw DatasetError(path, 0, "", "does not exist");
  if (!fs::is_directory(path, ec)) throw DatasetError(path, 0, "", "is not a folder; a dataset is a folder");
  const Importer* imp = nullptr;
  if (opt.format.empty() || opt.format == "auto") {
    for (const auto& i : importers())
      if (i.detect(path)) {
        imp = &i;
        break;
      }
    if (!imp) {
      std::string list;
      for (const auto& f : datasetFormats()) list += (list.empty() ? "" : ", ") + f;
      throw DatasetError(
          path, 0, "",
          "no supported dataset found here (formats: " + list + "; the native format has dataset.yaml; see --format)");
    }
  } else {
    imp = findImporter(opt.format);
    if (!imp) {
      std::string list;
      for (const auto& f : datasetFormats()) list += (list.empty() ? "" : ", ") + f;
      throw DatasetError(path, 0, "--format", "unknown format '" + opt.format + "' (known: " + list + ")");
    }
  }
  Dataset ds = imp->load(path, opt);
  ds.format = imp->name;
  if (ds.root.empty()) ds.root = path;
  if (ds.snapshots.empty())
    throw DatasetError(ds.table.empty() ? path : ds.table, 0, "", "the dataset has no snapshots");
  // Grids derived from file names (pan stacks, Bielefeld) meet the same limit as declared ones.
  if (ds.grid)
    if (const std::string p = gridSizeProblem({ds.grid->nx, ds.grid->ny}); !p.empty())
      throw DatasetError(ds.table.empty() ? path : ds.table, 0, "grid", p);
  for (const auto& v : ds.views)
    if (const std::string p = v.check(); !p.empty()) throw DatasetError(ds.table, 0, v.name, p);
  for (const Snapshot& s : ds.snapshots)
    if (s.views.size() != ds.views.size())
      throw DatasetError(ds.table, s.line, "", "snapshot '" + s.id + "' does not list a file for every view");
  const size_t n = ds.snapshots.size();
  for (size_t k = 0, permille = 0; k < n; ++k) {
    ctx.throwIfCancelled();
    const Snapshot& s = ds.snapshots[k];
    if (imp->checkFiles)
      imp->checkFiles(ds, s);
    else
      for (size_t i = 0; i < ds.views.size(); ++i) checkPlainView(ds, s, i);
    // At most a thousand reports, however many snapshots (the GUI queues each one).
    if (const size_t now = (k + 1) * 1000 / n; now != permille) {  // the last is 1000: always reported
      permille = now;
      ctx.report(double(k + 1) / double(n), "checking files");
    }
  }
  checkConsistency(ds);
  if (opt.ignore_compass)
    for (Snapshot& s : ds.snapshots) s.compass.reset();
  if (opt.rotate_views) turnViews(ds, opt.rotate_seed);
  if (opt.imu_from_truth || opt.compass_from_truth) {
    bool any = false;
    for (Snapshot& s : ds.snapshots) {
      if (!s.ground_truth) continue;
      any = true;
      if (opt.imu_from_truth) s.imu = s.ground_truth->tilt;
      if (opt.compass_from_truth) s.compass = s.ground_truth->heading;
    }
    if (!any)
      throw DatasetError(ds.table.empty() ? path : ds.table, 0,
                         opt.compass_from_truth ? "--compass-from-truth" : "--imu-from-truth",
                         "no snapshot has ground truth to take the sensor from");
  }
  return ds;
}

// The view after the robot turned by `turn` (rad, CCW): a world bearing seen at b is then seen at
// b - turn, so a clockwise panorama's columns move right by turn / step, a counter-clockwise one's left.
void turnPanorama(View& v, double turn) {
  if (v.spec.kind != ViewKind::Panorama || v.image.empty()) return;
  const int w = v.image.cols;
  const int k = static_cast<int>(std::lround(turn * w / kTwoPi));
  const int shift = v.spec.panorama.clockwise ? k : -k;
  v.image = rollColumns(v.image, shift);
  if (!v.depth.empty()) v.depth = rollColumns(v.depth, shift);
}

std::vector<View> loadViews(const Dataset& ds, const Snapshot& s) {
  std::vector<View> out;
  if (const Importer* imp = findImporter(ds.format); imp && imp->decode)
    out = imp->decode(ds, s);
  else
    for (size_t i = 0; i < ds.views.size() && i < s.views.size(); ++i) out.push_back(loadPlainView(ds, s, i));
  if (s.view_turn != 0.0)
    for (View& v : out) turnPanorama(v, s.view_turn);
  return out;
}

ValidationReport validateDataset(const Dataset& ds, const JobContext& ctx) {
  ValidationReport r;
  const size_t n = ds.snapshots.size();
  for (size_t i = 0; i < n; ++i) {
    ctx.throwIfCancelled();
    try {
      const auto views = loadViews(ds, ds.snapshots[i]);
      for (const auto& v : views) {
        r.images_checked += v.depth.empty() ? 1 : 2;
        // Importers compute some depth maps; none may leak NaN or negative values.
        if (!v.depth.empty()) {
          cv::Mat bad = (v.depth != v.depth) | (v.depth < 0);
          if (cv::countNonZero(bad) > 0)
            r.errors.push_back(ds.table.string() + ": snapshot '" + ds.snapshots[i].id + "' view '" + v.spec.name +
                               "': depth has NaN or negative values");
        }
      }
    } catch (const std::exception& e) {
      r.errors.push_back(e.what());
    }
    ctx.report(double(i + 1) / double(n), "checking images");
  }
  return r;
}

std::string LoadOptions::check() const {
  if (ignore_compass && compass_from_truth) return "--ignore-compass and --compass-from-truth exclude each other";
  if (spacing_m && !(*spacing_m > 0 && std::isfinite(*spacing_m)))
    return "--spacing must be a positive number of metres";
  if (intrinsics) {
    const auto& k = *intrinsics;
    if (!(k.fx > 0) || !std::isfinite(k.fx) || !std::isfinite(k.fy) || k.fy == 0 || !std::isfinite(k.cx) ||
        !std::isfinite(k.cy))
      return "--intrinsics needs a positive fx, a non-zero fy (negative when image rows run upwards, as in "
             "ICL-NUIM) and finite cx, cy";
  }
  if (depth_scale_m && !(*depth_scale_m > 0 && std::isfinite(*depth_scale_m)))
    return "--depth-scale must be a positive number of metres per unit";
  if (baseline_m && !(*baseline_m > 0 && std::isfinite(*baseline_m)))
    return "--baseline must be a positive number of metres";
  if (!(max_time_gap_s > 0) || !std::isfinite(max_time_gap_s)) return "--max-gap must be a positive number of seconds";
  return "";
}

}  // namespace hl
