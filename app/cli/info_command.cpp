// hominglab-cli info DATASET: summary plus a full validation (every image decoded).
#include <algorithm>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "dataset/load.h"
#include "geometry/angles.h"
#include "parse.h"
#include "util/errors.h"
#include "util/number_format.h"

namespace hl::cli {

namespace {

std::string depthText(const ViewSpec& v) {
  switch (v.depth.kind) {
    case DepthEncoding::Kind::None: return "no depth";
    case DepthEncoding::Kind::Depth16: return "depth16 (" + std::to_string(v.depth.scale) + " m/unit)";
    case DepthEncoding::Kind::Disparity16: return "disparity16";
  }
  return "";
}

void printSummary(const Dataset& ds, std::ostream& o) {
  o << "dataset   " << ds.name << "\n";
  o << "folder    " << ds.root.string() << "\n";
  o << "format    " << ds.format << " (version " << ds.format_version << ")\n";
  if (!ds.description.empty()) o << "about     " << ds.description << "\n";
  o << "views     " << ds.views.size() << "\n";
  for (const auto& v : ds.views) {
    const auto s = v.imageSize();
    o << "  " << std::left << std::setw(10) << v.name << std::setw(13) << toString(v.kind) << s.width << " x "
      << s.height << ", " << depthText(v);
    if (v.kind == ViewKind::StereoStrip) o << ", " << v.strip.sub_images.size() << " sub-images";
    if (v.kind == ViewKind::Panorama)
      o << (v.panorama.elevation.defined() ? ", elevation model" : ", no elevation model");
    o << "\n";
  }
  if (ds.grid)
    o << "grid      " << ds.grid->nx << " x " << ds.grid->ny << " cells, spacing " << ds.grid->spacing.x() << " x "
      << ds.grid->spacing.y() << " m, origin (" << ds.grid->origin.x() << ", " << ds.grid->origin.y() << ") m\n";
  std::map<std::string, int> sets;
  int gt = 0, imu = 0, compass = 0, sonar = 0;
  for (const auto& s : ds.snapshots) {
    ++sets[s.set.empty() ? "(none)" : s.set];
    gt += s.ground_truth.has_value();
    imu += s.imu.has_value();
    compass += s.compass.has_value();
    sonar += s.sonar.has_value();
  }
  o << "snapshots " << ds.snapshots.size() << "\n";
  for (const auto& name : ds.sets()) o << "  set " << std::left << std::setw(14) << name << sets[name] << "\n";
  if (sets.count("(none)")) o << "  set " << std::left << std::setw(14) << "(none)" << sets["(none)"] << "\n";
  const auto n = ds.snapshots.size();
  o << "sensors   ground truth " << gt << "/" << n << ", IMU " << imu << "/" << n << ", compass " << compass << "/" << n
    << ", sonar " << sonar << "/" << n << "\n";
  if (!ds.warnings.empty()) o << "warnings  " << ds.warnings.size() << "\n";
  for (const std::string& w : ds.warnings) o << "  " << w << "\n";
}

// One row per snapshot: what the dataset holds, in the units of the files.
void printTable(const Dataset& ds, std::ostream& o) {
  o << "\n"
    << std::left << std::setw(14) << "id" << std::setw(10) << "set" << std::right << std::setw(8) << "x [m]"
    << std::setw(8) << "y [m]" << std::setw(10) << "hdg [deg]" << std::setw(11) << "roll [deg]" << std::setw(12)
    << "pitch [deg]" << std::setw(14) << "compass [deg]" << std::setw(15) << "min sonar [m]"
    << "\n";
  const std::string none = "-";
  for (const auto& s : ds.snapshots) {
    const auto& g = s.ground_truth;
    double sonar_min = 0;
    if (s.sonar) sonar_min = *std::min_element(s.sonar->begin(), s.sonar->end());
    o << std::left << std::setw(14) << s.id << std::setw(10) << (s.set.empty() ? none : s.set) << std::right
      << std::setw(8) << (g ? formatFixed(g->x, 2) : none) << std::setw(8) << (g ? formatFixed(g->y, 2) : none)
      << std::setw(10) << (g ? formatFixed(rad2deg(g->heading), 1) : none) << std::setw(11)
      << (s.imu ? formatFixed(rad2deg(s.imu->roll), 1) : none) << std::setw(12)
      << (s.imu ? formatFixed(rad2deg(s.imu->pitch), 1) : none) << std::setw(14)
      << (s.compass ? formatFixed(rad2deg(*s.compass), 1) : none) << std::setw(15)
      << (s.sonar ? formatFixed(sonar_min, 2) : none) << "\n";
  }
}

// The same description as JSON (--json): numbers in the files' units (m, deg), absent values null.
nlohmann::json infoJson(const Dataset& ds, bool table) {
  using nlohmann::json;
  json views = json::array();
  for (const auto& v : ds.views) {
    const auto s = v.imageSize();
    json j{{"name", v.name},
           {"kind", toString(v.kind)},
           {"width", s.width},
           {"height", s.height},
           {"depth", depthText(v)}};
    if (v.kind == ViewKind::StereoStrip) j["sub_images"] = v.strip.sub_images.size();
    views.push_back(j);
  }
  json sets = json::object();
  int gt = 0, imu = 0, compass = 0, sonar = 0;
  for (const auto& s : ds.snapshots) {
    sets[s.set] = sets.value(s.set, 0) + 1;
    gt += s.ground_truth.has_value();
    imu += s.imu.has_value();
    compass += s.compass.has_value();
    sonar += s.sonar.has_value();
  }
  json j{{"dataset", ds.name},
         {"folder", ds.root.string()},
         {"format", ds.format},
         {"format_version", ds.format_version},
         {"about", ds.description},
         {"views", views},
         {"grid", nullptr},
         {"snapshots", ds.snapshots.size()},
         {"sets", sets},
         {"sensors", {{"ground_truth", gt}, {"imu", imu}, {"compass", compass}, {"sonar", sonar}}},
         {"warnings", ds.warnings}};
  if (ds.grid)
    j["grid"] = {{"nx", ds.grid->nx},
                 {"ny", ds.grid->ny},
                 {"spacing_m", {ds.grid->spacing.x(), ds.grid->spacing.y()}},
                 {"origin_m", {ds.grid->origin.x(), ds.grid->origin.y()}}};
  if (table) {
    json rows = json::array();
    for (const auto& s : ds.snapshots) {
      json r{{"id", s.id},           {"set", s.set},           {"x_m", nullptr},
             {"y_m", nullptr},       {"heading_deg", nullptr}, {"roll_deg", nullptr},
             {"pitch_deg", nullptr}, {"compass_deg", nullptr}, {"sonar_m", nullptr}};
      if (const auto& g = s.ground_truth) {
        r["x_m"] = g->x;
        r["y_m"] = g->y;
        r["heading_deg"] = rad2deg(g->heading);
      }
      if (s.imu) {
        r["roll_deg"] = rad2deg(s.imu->roll);
        r["pitch_deg"] = rad2deg(s.imu->pitch);
      }
      if (s.compass) r["compass_deg"] = rad2deg(*s.compass);
      if (s.sonar) r["sonar_m"] = *s.sonar;
      rows.push_back(r);
    }
    j["table"] = rows;
  }
  return j;
}

}  // namespace

int runInfo(const std::vector<std::string>& args, Io io) {
  CLI::App app{
      "Describe a dataset and validate it: every file is checked and every image decoded.\n"
      "Exit 0 if valid, 2 if invalid (the reasons name file, line and field)."};
  app.name(args.empty() ? "info" : args[0]);
  std::string path;
  LoadFlags flags;
  bool quick = false, table = false, json = false;
  app.add_option("DATASET", path, "dataset folder")->required();
  addLoadOptions(app, flags);
  app.add_flag("--quick", quick, "check files and headers only, do not decode every image");
  app.add_flag("--table", table, "also print one row per snapshot (pose, IMU, compass, nearest sonar)");
  app.add_flag("--json", json, "print the description and the validation as one JSON object");
  if (auto rc = parseArgs(app, args, io)) return *rc;

  Dataset ds;
  try {
    ds = loadDataset(path, flags.options(), JobContext(io.cancel, {}));
  } catch (...) {
    return reportException(app.get_name(), io);
  }
  if (!json) {
    printSummary(ds, io.out);
    if (table) printTable(ds, io.out);
  }
  if (quick) {
    if (json)
      io.out << jsonText(infoJson(ds, table));
    else
      io.out << "valid     files and headers checked (--quick: images not decoded)\n";
    return kExitOk;
  }
  ValidationReport r;
  try {
    r = validateDataset(ds, JobContext(io.cancel, {}));
  } catch (const Cancelled&) {
    io.err << "interrupted\n";
    return kExitInterrupted;
  }
  if (json) {
    nlohmann::json j = infoJson(ds, table);
    j["valid"] = r.ok();
    j["errors"] = r.errors;
    j["images_checked"] = r.images_checked;
    io.out << jsonText(j);
    return r.ok() ? kExitOk : kExitBadInput;
  }
  if (!r.ok()) {
    io.out << "invalid   " << r.errors.size() << " problem(s):\n";
    for (const auto& e : r.errors) io.out << "  " << e << "\n";
    return kExitBadInput;
  }
  io.out << "valid     " << r.images_checked << " images decoded\n";
  return kExitOk;
}

}  // namespace hl::cli
