#include "dataset/import_pan_stack.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "dataset/image_io.h"
#include "dataset/import_pattern.h"
#include "dataset/import_registry.h"
#include "dataset/import_side_yaml.h"
#include "dataset/safe_path.h"
#include "geometry/angles.h"
#include "util/csv.h"
#include "util/errors.h"

namespace hl {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPanStackSide = "panstack.yaml";

FilePattern pattern(const YamlCtx& y, const YAML::Node& root, const std::string& key) {
  const YAML::Node n = y.required(root, key, key);
  try {
    FilePattern p = parseFilePattern(y.text(n, key), {"x", "y", "pan", "k"}, key);
    if (!p.has("x") || !p.has("y") || (p.has("pan") == p.has("k")))
      y.fail(n, key, "the pattern needs {x}, {y} and one of {pan} or {k}");
    return p;
  } catch (const std::invalid_argument& e) {
    y.fail(n, key, e.what());
  }
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? std::string(1, kFileListSeparator) : "") + v[i];
  return s;
}

}  // namespace

bool isPanStackDatabase(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / kPanStackSide, ec);
}

namespace {

Dataset loadPanStack(const fs::path& dir, const LoadOptions&) {
  const fs::path side = dir / kPanStackSide;
  const YamlCtx y{side};
  const YAML::Node root = readSideYaml(y);
  y.onlyKeys(root, {"image", "depth", "pans_deg", "intrinsics", "depth_encoding", "grid", "mount"}, "");
  if (const YAML::Node g = root["grid"]) y.onlyKeys(g, {"spacing_m", "origin_m", "heading_deg"}, "grid");
  if (const YAML::Node m = root["mount"]) y.onlyKeys(m, {"position_m", "tilt_deg"}, "mount");
  const FilePattern img = pattern(y, root, "image"), dep = pattern(y, root, "depth");
  if (img.has("pan") != dep.has("pan")) y.fail(root["depth"], "depth", "image and depth patterns need the same fields");
  std::vector<double> pans = y.numbers(y.required(root, "pans_deg", "pans_deg"), "pans_deg", 1, 32);
  const PinholeIntrinsics k = sideIntrinsics(y, y.required(root, "intrinsics", "intrinsics"), "intrinsics", true);
  const DepthEncoding enc = sideDepth(y, y.required(root, "depth_encoding", "depth_encoding"), "depth_encoding");
  const YAML::Node gn = y.required(root, "grid", "grid");
  GridLayout g;
  g.spacing = sideSpacing(y, y.required(gn, "spacing_m", "grid.spacing_m"), "grid.spacing_m");
  if (gn["origin_m"]) {
    const auto o = y.numbers(gn["origin_m"], "grid.origin_m", 2, 2);
    g.origin = {o[0], o[1]};
  }
  const double heading = wrap(deg2rad(y.optionalNumber(gn, "heading_deg", "grid.heading_deg").value_or(0.0)));
  for (size_t a = 0; a < pans.size(); ++a)
    for (size_t b = 0; b < a; ++b)
      if (std::abs(pans[a] - pans[b]) < 1e-9) y.fail(root["pans_deg"], "pans_deg", "pan angles must be distinct");

  std::vector<double> pans_rad;
  for (double p : pans) pans_rad.push_back(deg2rad(p));
  ViewSpec v = ViewSpec::makeStereoStrip("strip", k, pans_rad);
  v.depth = enc;
  if (const YAML::Node m = root["mount"]) {
    if (!m.IsMap()) y.fail(m, "mount", "expected a mapping {position_m, tilt_deg}");
    if (m["position_m"]) {
      const auto p = y.numbers(m["position_m"], "mount.position_m", 3, 3);
      v.mount.position = {p[0], p[1], p[2]};
    }
    v.mount.tilt = deg2rad(y.optionalNumber(m, "tilt_deg", "mount.tilt_deg").value_or(0.0));
  }

  // Cells from the image files present; fields keep the text they had in the name.
  struct Cell {
    std::map<size_t, std::map<std::string, std::string>> by_pan;
  };
  std::map<std::pair<int, int>, Cell> cells;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const auto m = img.match(name);
    if (!m) continue;
    const auto x = parseInteger(m->at("x")), yy = parseInteger(m->at("y"));
    if (!x || !yy || *x < 0 || *yy < 0 || *x > 100000 || *yy > 100000)
      throw DatasetError(dir / name, 0, "image", "cell indices in the name must be integers 0..100000");
    std::optional<size_t> pan;
    if (img.has("k")) {
      const auto kk = parseInteger(m->at("k"));
      if (kk && *kk >= 0 && static_cast<size_t>(*kk) < pans.size()) pan = static_cast<size_t>(*kk);
    } else if (const auto p = parseNumber(m->at("pan"))) {
      for (size_t a = 0; a < pans.size(); ++a)
        if (std::abs(*p - pans[a]) < 1e-6) pan = a;
    }
    if (!pan)
      throw DatasetError(dir / name, 0, img.has("k") ? "k" : "pan",
                         "pan in the name is not one of pans_deg in " + std::string(kPanStackSide));
    cells[{static_cast<int>(*x), static_cast<int>(*yy)}].by_pan[*pan] = *m;
  }
  if (cells.empty()) throw DatasetError(side, 0, "image", "no file matches the image pattern '" + img.text + "'");

  Dataset ds;
  ds.root = dir;
  ds.table = side;
  const std::string folder = fs::absolute(dir).lexically_normal().filename().string();
  ds.name = folder.empty() ? "pan-stack" : folder;
  ds.description = "pan-stacked grid database (" + std::to_string(pans.size()) + " pans per cell)";
  for (const auto& [xy, c] : cells) {
    g.nx = std::max(g.nx, xy.first + 1);
    g.ny = std::max(g.ny, xy.second + 1);
  }
  ds.grid = g;
  ds.views.push_back(v);
  // Row-major in y then x, as grids are usually listed.
  std::vector<std::pair<int, int>> order;
  for (const auto& [xy, c] : cells) order.push_back(xy);
  std::sort(order.begin(), order.end(),
            [](auto a, auto b) { return std::tie(a.second, a.first) < std::tie(b.second, b.first); });
  for (const auto& xy : order) {
    const Cell& c = cells[xy];
    std::vector<std::string> images, depths;
    for (size_t a = 0; a < pans.size(); ++a) {
      std::map<std::string, std::string> f;
      if (auto it = c.by_pan.find(a); it != c.by_pan.end()) {
        f = it->second;
      } else {
        f = c.by_pan.begin()->second;
        f["pan"] = formatNumber(pans[a]);
        f["k"] = std::to_string(a);
        throw DatasetError(dir / img.format(f), 0, "image",
                           "cell (" + std::to_string(xy.first) + ", " + std::to_string(xy.second) +
                               ") has no image at pan " + formatNumber(pans[a]) + " deg");
      }
      images.push_back(img.format(f));
      depths.push_back(dep.format(f));
    }
    Snapshot s;
    s.id = "g_" + std::to_string(xy.first) + "_" + std::to_string(xy.second);
    s.set = kSetCurrent;
    s.cell = GridCell{xy.first, xy.second};
    Pose p;
    const Eigen::Vector2d w = g.position(*s.cell);
    p.x = w.x();
    p.y = w.y();
    p.heading = heading;
    s.ground_truth = p;
    s.views.push_back({join(images), join(depths)});
    ds.snapshots.push_back(std::move(s));
  }
  return ds;
}

}  // namespace

Dataset loadPanStackDatabase(const fs::path& dir, const LoadOptions& opt) {
  return catchYaml(YamlCtx{dir / kPanStackSide}, [&] { return loadPanStack(dir, opt); });
}

void checkPanStackFiles(const Dataset& ds, const Snapshot& s) {
  const ViewSpec& v = ds.views.front();
  const auto images = splitFileList(s.views[0].image), depths = splitFileList(s.views[0].depth);
  for (size_t a = 0; a < images.size(); ++a) {
    const PinholeIntrinsics& k = v.strip.sub_images[a];
    for (int d = 0; d < 2; ++d) {
      const std::string& name = d ? depths[a] : images[a];
      const std::string field = d ? "depth" : "image";
      const fs::path p = resolveInside(ds.root, name, ds.table, 0, field);
      ImageHeader h;
      try {
        h = probeImage(p);
      } catch (const DatasetError& e) {
        throw DatasetError(p, 0, e.field(), "snapshot " + s.id + ": " + e.message());
      }
      if (h.width != k.width || h.height != k.height)
        throw DatasetError(p, 0, "size",
                           std::to_string(h.width) + " x " + std::to_string(h.height) + ", intrinsics in " +
                               ds.table.filename().string() + " say " + std::to_string(k.width) + " x " +
                               std::to_string(k.height));
      if (d && (h.bit_depth != 16 || h.channels != 1))
        throw DatasetError(p, 0, "type", "depth must be a 16-bit single-channel image");
    }
  }
}

std::vector<View> decodePanStack(const Dataset& ds, const Snapshot& s) {
  View out;
  out.spec = ds.views.front();
  const auto images = splitFileList(s.views[0].image), depths = splitFileList(s.views[0].depth);
  std::vector<cv::Mat> imgs, deps;
  bool colour = false;
  for (size_t a = 0; a < images.size(); ++a) {
    const PinholeIntrinsics& k = out.spec.strip.sub_images[a];
    const cv::Size size(k.width, k.height);
    const fs::path ip = resolveInside(ds.root, images[a], ds.table, 0, "image");
    cv::Mat im = readImage(ip);
    if (im.size() != size) throw DatasetError(ip, 0, "size", "image size disagrees with the intrinsics");
    colour = colour || im.channels() == 3;
    imgs.push_back(im);
    deps.push_back(readDepth(resolveInside(ds.root, depths[a], ds.table, 0, "depth"), out.spec.depth, size));
  }
  if (colour)
    for (auto& im : imgs)
      if (im.channels() == 1) cv::cvtColor(im, im, cv::COLOR_GRAY2BGR);
  cv::hconcat(imgs, out.image);
  cv::hconcat(deps, out.depth);
  return {out};
}

}  // namespace hl
