// snapshots.csv of the native format: one row per snapshot, units in the column names.
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "dataset/native_format.h"
#include "geometry/angles.h"
#include "util/csv.h"
#include "util/errors.h"
#include "util/yaml_util.h"

namespace hl {

namespace {

// Fixed columns, in the order the writer emits them. View columns follow.
const std::vector<std::string>& fixedColumns() {
  static const std::vector<std::string> cols = [] {
    std::vector<std::string> c = {"id",          "set",          "gt_x_m",       "gt_y_m",        "gt_heading_deg",
                                  "gt_roll_deg", "gt_pitch_deg", "imu_roll_deg", "imu_pitch_deg", "compass_deg",
                                  "timestamp_s", "grid_i",       "grid_j"};
    for (int k = 1; k <= kSonarCount; ++k)
      c.push_back("sonar" + std::string(k < 10 ? "0" : "") + std::to_string(k) + "_m");
    return c;
  }();
  return cols;
}

std::string sonarColumn(int k) { return fixedColumns()[13 + static_cast<size_t>(k)]; }

}  // namespace

std::vector<Snapshot> parseNativeCsv(const std::string& text, const Dataset& meta, const std::filesystem::path& file) {
  const CsvTable t = parseCsv(text, file);
  // Header: known columns only (a typo must not silently drop a sensor).
  std::set<std::string> known(fixedColumns().begin(), fixedColumns().end());
  for (const auto& v : meta.views) {
    known.insert(v.name + "_image");
    known.insert(v.name + "_depth");
  }
  for (const auto& h : t.header)
    if (!known.count(h))
      throw DatasetError(file, 1, h, "unknown column (a typo? see datasets/README.md for the columns)");
  auto col = [&](const std::string& name) { return t.column(name); };
  if (col("id") < 0) throw DatasetError(file, 1, "id", "required column is missing");
  for (const auto& v : meta.views) {
    if (col(v.name + "_image") < 0)
      throw DatasetError(file, 1, v.name + "_image", "required column for view '" + v.name + "' is missing");
    if (v.has_depth() && col(v.name + "_depth") < 0)
      throw DatasetError(file, 1, v.name + "_depth", "view '" + v.name + "' declares depth but the column is missing");
  }
  if (t.rows.empty()) throw DatasetError(file, 0, "", "the dataset has no snapshots");

  std::vector<Snapshot> out;
  std::map<std::string, int> seen;  // id -> line
  for (const CsvRow& row : t.rows) {
    Snapshot s;
    s.line = row.line;
    s.id = csvText(row, col("id"));
    if (s.id.empty()) throw DatasetError(file, row.line, "id", "id is empty");
    if (auto [it, fresh] = seen.emplace(s.id, row.line); !fresh)
      throw DatasetError(file, row.line, "id",
                         "duplicate id '" + s.id + "' (first on line " + std::to_string(it->second) + ")");
    s.set = csvText(row, col("set"));
    auto num = [&](const std::string& c) { return csvOptionalNumber(t, row, col(c), c); };
    const auto x = num("gt_x_m"), y = num("gt_y_m"), h = num("gt_heading_deg");
    if (x || y || h) {
      if (!x || !y || !h)
        throw DatasetError(file, row.line,
                           !x   ? "gt_x_m"
                           : !y ? "gt_y_m"
                                : "gt_heading_deg",
                           "ground truth needs gt_x_m, gt_y_m and gt_heading_deg together");
      Pose p;
      p.x = *x;
      p.y = *y;
      p.heading = wrap(deg2rad(*h));
      p.tilt.roll = deg2rad(num("gt_roll_deg").value_or(0.0));
      p.tilt.pitch = deg2rad(num("gt_pitch_deg").value_or(0.0));
      s.ground_truth = p;
    }
    const auto r = num("imu_roll_deg"), p = num("imu_pitch_deg");
    if (r.has_value() != p.has_value())
      throw DatasetError(file, row.line, r ? "imu_pitch_deg" : "imu_roll_deg", "IMU needs roll and pitch together");
    if (r) {
      if (std::abs(*r) > 90 || std::abs(*p) > 90)
        throw DatasetError(file, row.line, std::abs(*r) > 90 ? "imu_roll_deg" : "imu_pitch_deg",
                           "tilt beyond 90 degrees");
      s.imu = Tilt{deg2rad(*r), deg2rad(*p)};
    }
    if (auto c = num("compass_deg")) s.compass = wrap(deg2rad(*c));
    s.timestamp = num("timestamp_s");
    const auto gi = csvOptionalInt(t, row, col("grid_i"), "grid_i"),
               gj = csvOptionalInt(t, row, col("grid_j"), "grid_j");
    if (gi.has_value() != gj.has_value())
      throw DatasetError(file, row.line, gi ? "grid_j" : "grid_i", "grid cell needs grid_i and grid_j together");
    if (gi) {
      if (meta.grid && (*gi < 0 || *gj < 0 || *gi >= meta.grid->nx || *gj >= meta.grid->ny))
        throw DatasetError(file, row.line, "grid_i",
                           "cell (" + std::to_string(*gi) + ", " + std::to_string(*gj) + ") is outside the " +
                               std::to_string(meta.grid->nx) + " x " + std::to_string(meta.grid->ny) +
                               " grid of dataset.yaml");
      s.cell = GridCell{*gi, *gj};
    }
    int sonar_count = 0;
    SonarRanges ranges{};
    for (int k = 0; k < kSonarCount; ++k) {
      if (auto v = num(sonarColumn(k))) {
        if (*v < 0) throw DatasetError(file, row.line, sonarColumn(k), "sonar range is negative");
        ranges[static_cast<size_t>(k)] = *v;
        ++sonar_count;
      }
    }
    if (sonar_count != 0 && sonar_count != kSonarCount)
      throw DatasetError(file, row.line, "sonar01_m", "either all 16 sonar ranges or none");
    if (sonar_count) s.sonar = ranges;
    for (const auto& v : meta.views) {
      ViewFiles f;
      f.image = csvText(row, col(v.name + "_image"));
      if (f.image.empty()) throw DatasetError(file, row.line, v.name + "_image", "image file name is empty");
      if (v.has_depth()) {
        f.depth = csvText(row, col(v.name + "_depth"));
        if (f.depth.empty()) throw DatasetError(file, row.line, v.name + "_depth", "depth file name is empty");
      }
      s.views.push_back(f);
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::string nativeCsv(const Dataset& ds) {
  std::ostringstream o;
  std::vector<std::string> header = fixedColumns();
  for (const auto& v : ds.views) {
    header.push_back(v.name + "_image");
    if (v.has_depth()) header.push_back(v.name + "_depth");
  }
  for (size_t i = 0; i < header.size(); ++i) o << (i ? "," : "") << header[i];
  o << "\n";
  auto opt = [](const std::optional<double>& v, double scale = 1.0) {
    return v ? formatNumber(*v * scale) : std::string();
  };
  for (const auto& s : ds.snapshots) {
    std::vector<std::string> f;
    f.push_back(csvEscape(s.id));
    f.push_back(csvEscape(s.set));
    const auto& g = s.ground_truth;
    f.push_back(g ? formatNumber(g->x) : "");
    f.push_back(g ? formatNumber(g->y) : "");
    f.push_back(g ? formatDegrees(g->heading) : "");
    f.push_back(g ? formatDegrees(g->tilt.roll) : "");
    f.push_back(g ? formatDegrees(g->tilt.pitch) : "");
    f.push_back(s.imu ? formatDegrees(s.imu->roll) : "");
    f.push_back(s.imu ? formatDegrees(s.imu->pitch) : "");
    f.push_back((s.compass ? formatDegrees(*s.compass) : std::string()));
    f.push_back(opt(s.timestamp));
    f.push_back(s.cell ? std::to_string(s.cell->i) : "");
    f.push_back(s.cell ? std::to_string(s.cell->j) : "");
    // Sonar to the micrometre: far below any sonar's resolution, and readable.
    for (int k = 0; k < kSonarCount; ++k)
      f.push_back(s.sonar ? formatNumber(std::round((*s.sonar)[static_cast<size_t>(k)] * 1e6) / 1e6) : "");
    for (size_t v = 0; v < ds.views.size(); ++v) {
      f.push_back(v < s.views.size() ? csvEscape(s.views[v].image) : "");
      if (ds.views[v].has_depth()) f.push_back(v < s.views.size() ? csvEscape(s.views[v].depth) : "");
    }
    for (size_t i = 0; i < f.size(); ++i) o << (i ? "," : "") << f[i];
    o << "\n";
  }
  return o.str();
}

}  // namespace hl
