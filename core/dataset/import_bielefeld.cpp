#include "dataset/import_bielefeld.h"

#include <algorithm>
#include <map>

#include "dataset/image_io.h"
#include "dataset/import_side_yaml.h"
#include "geometry/angles.h"
#include "util/csv.h"
#include "util/errors.h"

namespace hl {

namespace fs = std::filesystem;

namespace {

constexpr const char* kSide = "grid.yaml";
constexpr int kMaxIndex = 100000;

std::optional<int> index(const std::string& s) {
  if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  const int v = std::stoi(s);
  return v <= kMaxIndex ? std::optional<int>(v) : std::nullopt;
}

struct Found {
  BielefeldName name;
  std::string file;
};

std::vector<Found> scan(const fs::path& dir) {
  std::vector<Found> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (auto b = parseBielefeldName(n)) out.push_back({*b, n});
  }
  std::sort(out.begin(), out.end(), [](const Found& a, const Found& b) {
    return std::tie(a.name.suffix, a.name.j, a.name.i) < std::tie(b.name.suffix, b.name.j, b.name.i);
  });
  return out;
}

}  // namespace

std::optional<BielefeldName> parseBielefeldName(const std::string& name) {
  if (name.size() < 7 || name.size() > 255 || name.compare(name.size() - 4, 4, ".pgm") != 0) return std::nullopt;
  std::string stem = name.substr(0, name.size() - 4);
  BielefeldName b;
  const bool cv = stem.rfind("cv_", 0) == 0;
  if (cv) stem = stem.substr(3);
  std::vector<std::string> parts;
  for (size_t at = 0;;) {
    const size_t u = stem.find('_', at);
    parts.push_back(stem.substr(at, u == std::string::npos ? std::string::npos : u - at));
    if (u == std::string::npos) break;
    at = u + 1;
  }
  if (parts.size() != (cv ? 3u : 2u)) return std::nullopt;
  const auto i = index(parts[0]), j = index(parts[1]);
  if (!i || !j) return std::nullopt;
  b.i = *i;
  b.j = *j;
  if (cv) {
    b.suffix = parts[2];
    if (b.suffix.empty()) return std::nullopt;
    for (char c : b.suffix)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') return std::nullopt;
  }
  return b;
}

bool isBielefeldDatabase(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (parseBielefeldName(e.path().filename().string())) return true;
  return false;
}

namespace {

Dataset loadBielefeld(const fs::path& dir, const LoadOptions& opt) {
  const auto files = scan(dir);
  if (files.empty()) throw DatasetError(dir, 0, "", "no <i>_<j>.pgm or cv_<i>_<j>_<suffix>.pgm panoramas here");
  Dataset ds;
  ds.root = dir;
  ds.table = dir;  // image errors name the image file in their message
  const std::string folder = fs::absolute(dir).lexically_normal().filename().string();
  ds.name = folder.empty() ? "bielefeld" : folder;
  ds.description = "Bielefeld-style panorama grid";

  GridLayout g;
  double heading = 0.0;
  ElevationModel elevation;
  std::optional<Eigen::Vector2d> spacing;
  std::error_code ec;
  const fs::path side = dir / kSide;
  // The side file is parsed before images are probed, so that the image size can be checked.
  ImageHeader first;
  try {
    first = probeImage(dir / files.front().file);
  } catch (const DatasetError& e) {
    throw DatasetError(dir / files.front().file, 0, "header", e.message());
  }
  if (fs::exists(side, ec)) {
    const YamlCtx y{side};
    const YAML::Node root = readSideYaml(y);
    y.onlyKeys(root, {"spacing_m", "origin_m", "heading_deg", "elevation"}, "");
    if (root["spacing_m"]) spacing = sideSpacing(y, root["spacing_m"], "spacing_m");
    if (root["origin_m"]) {
      const auto o = y.numbers(root["origin_m"], "origin_m", 2, 2);
      g.origin = {o[0], o[1]};
    }
    if (root["heading_deg"]) heading = wrap(deg2rad(y.number(root["heading_deg"], "heading_deg")));
    if (const YAML::Node e = root["elevation"]) {
      y.onlyKeys(e, {"top_deg", "bottom_deg"}, "elevation");
      const double top = y.number(y.required(e, "top_deg", "elevation.top_deg"), "elevation.top_deg");
      const double bottom = y.number(y.required(e, "bottom_deg", "elevation.bottom_deg"), "elevation.bottom_deg");
      if (!(top > bottom) || top > 90 || bottom < -90) y.fail(e, "elevation", "need -90 <= bottom_deg < top_deg <= 90");
      elevation = ElevationModel::linear(deg2rad(top), deg2rad(bottom), first.height);
    }
  }
  if (opt.spacing_m) spacing = Eigen::Vector2d(*opt.spacing_m, *opt.spacing_m);
  if (!spacing)
    throw DatasetError(side, 0, "spacing_m",
                       "the cell spacing is unknown: pass --spacing METRES or write grid.yaml with 'spacing_m: 0.3'");
  g.spacing = *spacing;
  for (const Found& f : files) {
    g.nx = std::max(g.nx, f.name.i + 1);
    g.ny = std::max(g.ny, f.name.j + 1);
  }
  ds.grid = g;
  ds.views.push_back(ViewSpec::makePanorama("pano", first.width, first.height, elevation));
  for (const Found& f : files) {
    Snapshot s;
    s.id = (f.name.suffix.empty() ? std::string("g") : f.name.suffix) + "_" + std::to_string(f.name.i) + "_" +
           std::to_string(f.name.j);
    s.set = f.name.suffix.empty() ? kSetCurrent : f.name.suffix;
    s.cell = GridCell{f.name.i, f.name.j};
    Pose p;
    const Eigen::Vector2d xy = g.position(*s.cell);
    p.x = xy.x();
    p.y = xy.y();
    p.heading = heading;
    s.ground_truth = p;
    s.views.push_back({f.file, ""});
    ds.snapshots.push_back(std::move(s));
  }
  return ds;
}

}  // namespace

Dataset loadBielefeldDatabase(const fs::path& dir, const LoadOptions& opt) {
  return catchYaml(YamlCtx{dir / kSide}, [&] { return loadBielefeld(dir, opt); });
}

}  // namespace hl
