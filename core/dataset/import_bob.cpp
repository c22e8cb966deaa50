#include "dataset/import_bob.h"

#include <cmath>
#include <map>

#include "dataset/import_opencv_yaml.h"
#include "dataset/import_side_yaml.h"
#include "dataset/import_text.h"
#include "geometry/angles.h"
#include "util/csv.h"
#include "util/errors.h"

namespace hl {

namespace fs = std::filesystem;

namespace {

constexpr const char* kEntries = "database_entries.csv";
constexpr const char* kMetadata = "database_metadata.yaml";

// BoB writes NaN (as "nan") for unknown values and pandas writes empty fields.
std::optional<double> bobNumber(const CsvTable& t, const CsvRow& row, int col, const std::string& field) {
  if (col < 0) return std::nullopt;
  const std::string s = trim(csvText(row, col));
  if (s.empty() || s == "nan" || s == "NaN" || s == "-nan") return std::nullopt;
  return csvOptionalNumber(t, row, col, field);
}

}  // namespace

namespace {
BobMetadata parseMetadata(const YamlCtx& y, const std::string& text);
}  // namespace

BobMetadata parseBobMetadata(const std::string& text, const fs::path& file) {
  const YamlCtx y{file};
  return catchYaml(y, [&] { return parseMetadata(y, text); });
}

namespace {

BobMetadata parseMetadata(const YamlCtx& y, const std::string& text) {
  const fs::path& file = y.file;
  const YAML::Node root = parseOpenCvYaml(text, y);
  if (!root.IsMap()) throw DatasetError(file, 1, "", "expected a YAML mapping at the top level");
  const YAML::Node m = y.required(root, "metadata", "metadata");
  BobMetadata md;
  const std::string type = y.text(y.required(m, "type", "metadata.type"), "metadata.type");
  if (type != "grid" && type != "route")
    y.fail(m["type"], "metadata.type", "expected grid or route, got '" + type + "'");
  md.grid = type == "grid";
  if (md.grid) {
    const YAML::Node g = y.required(m, "grid", "metadata.grid");
    const auto b = y.numbers(y.required(g, "beginAtMM", "grid.beginAtMM"), "grid.beginAtMM", 3, 3);
    const auto s = y.numbers(y.required(g, "separationMM", "grid.separationMM"), "grid.separationMM", 3, 3);
    const YAML::Node sz = y.required(g, "size", "grid.size");
    if (!sz.IsSequence() || sz.size() != 3) y.fail(sz, "grid.size", "expected [nx, ny, nz]");
    for (size_t k = 0; k < 3; ++k) {
      md.begin_mm[k] = b[k];
      md.separation_mm[k] = s[k];
      md.size[k] = y.integer(sz[k], "grid.size[" + std::to_string(k) + "]", 1, 100000);
      if (md.separation_mm[k] < 0) y.fail(g["separationMM"], "grid.separationMM", "separations must not be negative");
      if (md.size[k] > 1 && !(md.separation_mm[k] > 0))
        y.fail(g["separationMM"], "grid.separationMM",
               "axis " + std::to_string(k) + " has " + std::to_string(md.size[k]) + " cells but no separation");
    }
    if (const std::string p = gridSizeProblem({md.size[0], md.size[1], md.size[2]}); !p.empty())
      y.fail(sz, "grid.size", p);
  }
  const YAML::Node cam = y.required(m, "camera", "metadata.camera");
  const YAML::Node res = y.required(cam, "resolution", "camera.resolution");
  if (!res.IsSequence() || res.size() != 2) y.fail(res, "camera.resolution", "expected [width, height]");
  md.width = y.integer(res[0], "camera.resolution[0]", 1, 16384);
  md.height = y.integer(res[1], "camera.resolution[1]", 1, 16384);
  if (cam["isPanoramic"]) md.panoramic = openCvBool(y, cam["isPanoramic"], "camera.isPanoramic");
  if (m["needsUnwrapping"]) md.needs_unwrapping = openCvBool(y, m["needsUnwrapping"], "metadata.needsUnwrapping");
  if (m["isGreyscale"]) md.greyscale = openCvBool(y, m["isGreyscale"], "metadata.isGreyscale");
  return md;
}

}  // namespace

std::vector<BobEntry> parseBobEntries(const std::string& text, const fs::path& file, bool grid) {
  const CsvTable t = parseCsv(text, file);
  const char* required[] = {"X [mm]", "Y [mm]", "Z [mm]", "Heading [degrees]", "Filename"};
  for (const char* c : required)
    if (t.column(c) < 0) throw DatasetError(file, 1, c, "required column is missing");
  const char* grid_cols[] = {"Grid X", "Grid Y", "Grid Z"};
  if (grid)
    for (const char* c : grid_cols)
      if (t.column(c) < 0) throw DatasetError(file, 1, c, "a grid database needs this column");
  if (t.rows.empty()) throw DatasetError(file, 0, "", "the database has no entries");
  std::vector<BobEntry> out;
  std::map<std::string, int> files;
  std::map<std::array<int, 3>, int> cells;
  for (const CsvRow& row : t.rows) {
    BobEntry e;
    e.line = row.line;
    e.file = csvText(row, t.column("Filename"));
    if (e.file.empty()) throw DatasetError(file, row.line, "Filename", "file name is empty");
    if (auto [it, fresh] = files.emplace(e.file, row.line); !fresh)
      throw DatasetError(file, row.line, "Filename",
                         "duplicate file '" + e.file + "' (first on line " + std::to_string(it->second) + ")");
    const auto x = bobNumber(t, row, t.column("X [mm]"), "X [mm]");
    const auto yv = bobNumber(t, row, t.column("Y [mm]"), "Y [mm]");
    const auto z = bobNumber(t, row, t.column("Z [mm]"), "Z [mm]");
    const auto h = bobNumber(t, row, t.column("Heading [degrees]"), "Heading [degrees]");
    const auto pitch = bobNumber(t, row, t.column("Pitch [degrees]"), "Pitch [degrees]");
    const auto roll = bobNumber(t, row, t.column("Roll [degrees]"), "Roll [degrees]");
    if (x || yv || h) {
      if (!x || !yv || !h)
        throw DatasetError(file, row.line,
                           !x    ? "X [mm]"
                           : !yv ? "Y [mm]"
                                 : "Heading [degrees]",
                           "a pose needs X, Y and Heading together");
      Pose p;
      p.x = *x / 1000.0;
      p.y = *yv / 1000.0;
      p.z = z.value_or(0.0) / 1000.0;
      p.heading = wrap(deg2rad(90.0 - *h));
      // BoB's own Pose3 order (yaw, pitch, roll); taken with our signs, unverified for real data.
      if (pitch) p.tilt.pitch = deg2rad(*pitch);
      if (roll) p.tilt.roll = deg2rad(*roll);
      if (std::abs(p.tilt.pitch) > kPi / 2 || std::abs(p.tilt.roll) > kPi / 2)
        throw DatasetError(file, row.line, "Pitch [degrees]", "tilt beyond 90 degrees");
      e.pose = p;
    }
    if (grid) {
      std::array<int, 3> c{};
      for (size_t k = 0; k < 3; ++k) {
        const auto v = csvOptionalInt(t, row, t.column(grid_cols[k]), grid_cols[k]);
        if (!v) throw DatasetError(file, row.line, grid_cols[k], "grid index is required in a grid database");
        if (*v < 0) throw DatasetError(file, row.line, grid_cols[k], "grid index must not be negative");
        c[k] = *v;
      }
      if (auto [it, fresh] = cells.emplace(c, row.line); !fresh)
        throw DatasetError(file, row.line, "Grid X",
                           "duplicate grid cell (" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " +
                               std::to_string(c[2]) + ") (first on line " + std::to_string(it->second) + ")");
      e.cell = c;
    }
    out.push_back(std::move(e));
  }
  return out;
}

bool isBobDatabase(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / kEntries, ec) && fs::is_regular_file(dir / kMetadata, ec);
}

Dataset loadBobDatabase(const fs::path& dir, const LoadOptions&) {
  const fs::path meta_file = dir / kMetadata, entries_file = dir / kEntries;
  const BobMetadata md = parseBobMetadata(readTextFile(meta_file), meta_file);
  const auto entries = parseBobEntries(readTextFile(entries_file), entries_file, md.grid);
  if (md.needs_unwrapping)
    throw DatasetError(meta_file, 0, "metadata.needsUnwrapping",
                       "raw (not unwrapped) images need an unwrapping calibration: unwrap them with the omni-raw "
                       "importer (omni.yaml) first");
  if (!md.panoramic && md.width < 3 * md.height)
    throw DatasetError(meta_file, 0, "camera.isPanoramic",
                       "only panoramic databases are supported (isPanoramic 1, or unwrapped images at least 3 times "
                       "as wide as high); this one is " +
                           std::to_string(md.width) + " x " + std::to_string(md.height));
  Dataset ds;
  ds.root = dir;
  ds.table = entries_file;
  const std::string folder = fs::absolute(dir).lexically_normal().filename().string();
  ds.name = folder.empty() ? "bob" : folder;
  ds.description = std::string("BoB robotics ImageDatabase (") + (md.grid ? "grid" : "route") + ")" +
                   (md.greyscale ? ", greyscale" : "");
  ds.views.push_back(ViewSpec::makePanorama("pano", md.width, md.height, {}));
  if (md.grid) {
    GridLayout g;
    g.origin = {md.begin_mm[0] / 1000.0, md.begin_mm[1] / 1000.0};
    g.spacing = {md.separation_mm[0] > 0 ? md.separation_mm[0] / 1000.0 : 1.0,
                 md.separation_mm[1] > 0 ? md.separation_mm[1] / 1000.0 : 1.0};
    g.nx = md.size[0];
    g.ny = md.size[1];
    ds.grid = g;
  }
  int k = 0;
  for (const BobEntry& e : entries) {
    Snapshot s;
    s.line = e.line;
    s.ground_truth = e.pose;
    s.views.push_back({e.file, ""});
    if (md.grid) {
      const auto& c = *e.cell;
      if (c[0] >= md.size[0] || c[1] >= md.size[1] || c[2] >= md.size[2])
        throw DatasetError(entries_file, e.line, "Grid X",
                           "cell (" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) +
                               ") is outside the grid.size of " + kMetadata);
      s.id =
          "g_" + std::to_string(c[0]) + "_" + std::to_string(c[1]) + (md.size[2] > 1 ? "_" + std::to_string(c[2]) : "");
      s.set = kSetCurrent;
      s.cell = GridCell{c[0], c[1]};
    } else {
      std::string n = std::to_string(k);
      s.id = "r_" + std::string(n.size() < 5 ? 5 - n.size() : 0, '0') + n;
      s.set = ds.name;
    }
    ++k;
    ds.snapshots.push_back(std::move(s));
  }
  return ds;
}

}  // namespace hl
