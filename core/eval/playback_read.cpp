#include "eval/playback_read.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

#include "dataset/import_text.h"
#include "geometry/angles.h"
#include "util/csv.h"
#include "util/errors.h"

namespace hl {

namespace {

using Json = nlohmann::ordered_json;

// ---- trajectory.csv ----

struct Columns {
  const CsvTable& t;
  int column(const std::string& name) const {
    const int c = t.column(name);
    if (c < 0) throw DatasetError(t.file, 1, name, "column is missing");
    return c;
  }
  double number(const CsvRow& r, const std::string& name) const { return csvNumber(t, r, column(name), name); }
  std::optional<double> optional(const CsvRow& r, const std::string& name) const {
    return csvOptionalNumber(t, r, column(name), name);
  }
  std::optional<double> optionalDeg(const CsvRow& r, const std::string& name) const {
    const auto v = optional(r, name);
    return v ? std::optional<double>(deg2rad(*v)) : std::nullopt;
  }
  int integer(const CsvRow& r, const std::string& name) const {
    const auto v = csvOptionalInt(t, r, column(name), name);
    if (!v) throw DatasetError(t.file, r.line, name, "value is required but empty");
    return *v;
  }
  double seconds(const CsvRow& r, const std::string& name) const { return number(r, name) * 1e-3; }
};

HomingStatus parseStatus(const CsvTable& t, const CsvRow& r, int col) {
  const std::string s = csvText(r, col);
  for (const HomingStatus st : {HomingStatus::Ok, HomingStatus::TooFewMatches, HomingStatus::Degenerate})
    if (toString(st) == s) return st;
  throw DatasetError(t.file, r.line, "status", "expected ok, too-few-matches or degenerate, got '" + s + "'");
}

std::optional<SonarRanges> parseSonar(const CsvTable& t, const CsvRow& r, int col) {
  const std::string s = csvText(r, col);
  if (s.empty()) return std::nullopt;
  std::vector<std::string> parts;
  size_t begin = 0;
  for (size_t end; (end = s.find(';', begin)) != std::string::npos; begin = end + 1)
    parts.push_back(s.substr(begin, end - begin));
  parts.push_back(s.substr(begin));
  if (parts.size() != static_cast<size_t>(kSonarCount))
    throw DatasetError(
        t.file, r.line, "sonar_m",
        "expected " + std::to_string(kSonarCount) + " values joined by ';', got " + std::to_string(parts.size()));
  SonarRanges out{};
  for (size_t k = 0; k < parts.size(); ++k) {
    const auto v = parseNumber(parts[k]);
    if (!v) throw DatasetError(t.file, r.line, "sonar_m", "expected a finite number, got '" + parts[k] + "'");
    out[k] = *v;
  }
  return out;
}

Pose csvPose(const Columns& c, const CsvRow& r, const std::string& prefix, const Pose& start) {
  Pose p = start;  // roll, pitch and height: the start's, kept by runPlayback for the whole run
  p.x = c.number(r, prefix + "x_m");
  p.y = c.number(r, prefix + "y_m");
  p.heading = deg2rad(c.number(r, prefix + "heading_deg"));
  return p;
}

std::vector<PlaybackStep> readSteps(const std::filesystem::path& file, const Pose& start) {
  const CsvTable t = parseCsv(readTextFile(file), file);
  const Columns c{t};
  std::vector<PlaybackStep> steps;
  for (const CsvRow& r : t.rows) {
    PlaybackStep s;
    s.step = c.integer(r, "step");
    s.pose = csvPose(c, r, "", start);
    s.odometry = csvPose(c, r, "odom_", start);
    s.source = csvText(r, c.column("source"));
    HomingVector& v = s.vector;
    v.status = parseStatus(t, r, c.column("status"));
    v.used = c.integer(r, "used");
    s.matches = c.integer(r, "matches");
    const auto direction = c.optionalDeg(r, "direction_deg");
    if (v.ok() && !direction) throw DatasetError(t.file, r.line, "direction_deg", "required when status is ok");
    v.direction = direction.value_or(0.0);
    v.distance = c.optional(r, "distance_m");
    v.relative_distance = c.optional(r, "relative_distance");
    v.heading_change = c.optionalDeg(r, "heading_change_deg");
    s.rotate = deg2rad(c.number(r, "rotate_deg"));
    s.drive = c.number(r, "drive_m");
    s.travel = c.optionalDeg(r, "travel_deg");
    const int collided = c.integer(r, "collided");
    if (collided != 0 && collided != 1) throw DatasetError(t.file, r.line, "collided", "expected 0 or 1");
    s.collided = collided == 1;
    s.error = c.number(r, "error_m");
    s.extract_seconds = c.seconds(r, "extract_ms");
    s.match_seconds = c.seconds(r, "match_ms");
    s.track_seconds = c.seconds(r, "track_ms");
    s.method_seconds = c.seconds(r, "method_ms");
    s.seconds = c.seconds(r, "step_ms");
    v.seconds = s.method_seconds;
    s.sonar = parseSonar(t, r, c.column("sonar_m"));
    steps.push_back(std::move(s));
  }
  return steps;
}

// ---- run.json ----

int lineAt(const std::string& text, size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

struct JsonDoc {
  std::filesystem::path file;
  std::string text;
  Json root;

  // Line of "a.b.c": each key searched after the previous one (the writer puts one per line).
  int lineOf(const std::string& path) const {
    size_t pos = 0;
    for (size_t begin = 0;;) {
      const size_t dot = path.find('.', begin);
      pos = text.find("\"" + path.substr(begin, dot - begin) + "\"", pos);
      if (pos == std::string::npos) return 0;
      if (dot == std::string::npos) return lineAt(text, pos);
      begin = dot + 1;
    }
  }
  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw DatasetError(file, lineOf(path), path, message);
  }
  const Json& at(const Json& parent, const std::string& parent_path, const std::string& key) const {
    const std::string path = parent_path.empty() ? key : parent_path + "." + key;
    if (!parent.is_object() || !parent.contains(key)) fail(path, "missing");
    return parent[key];
  }
  double number(const Json& parent, const std::string& parent_path, const std::string& key) const {
    const Json& v = at(parent, parent_path, key);
    if (!v.is_number()) fail(parent_path.empty() ? key : parent_path + "." + key, "expected a number");
    return v.get<double>();
  }
  long long integer(const Json& parent, const std::string& key) const {
    const Json& v = at(parent, "", key);
    if (!v.is_number_integer()) fail(key, "expected an integer");
    return v.get<long long>();
  }
  std::string str(const std::string& key) const {
    const Json& v = at(root, "", key);
    if (!v.is_string()) fail(key, "expected a string");
    return v.get<std::string>();
  }
  Pose pose(const std::string& key) const {
    const Json& p = at(root, "", key);
    if (!p.is_object()) fail(key, "expected an object");
    Pose out;
    out.x = number(p, key, "x_m");
    out.y = number(p, key, "y_m");
    out.heading = deg2rad(number(p, key, "heading_deg"));
    out.tilt.roll = deg2rad(number(p, key, "roll_deg"));
    out.tilt.pitch = deg2rad(number(p, key, "pitch_deg"));
    return out;
  }
};

JsonDoc readJson(const std::filesystem::path& dir) {
  JsonDoc d{dir / "run.json", readTextFile(dir / "run.json"), {}};
  try {
    d.root = Json::parse(d.text);
  } catch (const Json::parse_error& e) {
    throw DatasetError(d.file, lineAt(d.text, e.byte > 0 ? e.byte - 1 : 0), "",
                       std::string("JSON syntax error: ") + e.what());
  }
  if (!d.root.is_object()) throw DatasetError(d.file, 1, "", "expected a JSON object");
  return d;
}

}  // namespace

PlaybackRun readPlaybackRun(const std::filesystem::path& dir) {
  const JsonDoc j = readJson(dir);
  PlaybackRun run;
  run.method = j.str("method");
  run.environment = j.str("environment");
  run.home = j.pose("home");
  run.start = j.pose("start");
  run.final_pose = j.pose("final");
  run.final_error = j.number(j.root, "", "final_error_m");
  run.path_length = j.number(j.root, "", "path_length_m");
  const long long collisions = j.integer(j.root, "collisions");
  if (collisions < 0 || collisions > 1000000000) j.fail("collisions", "must be a count >= 0");
  run.collisions = static_cast<int>(collisions);
  run.stop_reason = j.str("stop_reason");
  // Runs written before reach_radius_m and reached_home existed: the options' radius, else
  // the default, and reached from the final error.
  run.reach_radius = PlaybackOptions{}.reach_radius;
  if (j.root.contains("reach_radius_m")) {
    run.reach_radius = j.number(j.root, "", "reach_radius_m");
  } else if (j.root.contains("options") && j.root["options"].is_object() &&
             j.root["options"].contains("reach_radius")) {
    run.reach_radius = j.number(j.root["options"], "options", "reach_radius");
  }
  if (!(run.reach_radius > 0) || !std::isfinite(run.reach_radius)) j.fail("reach_radius_m", "must be positive");
  run.reached = run.final_error <= run.reach_radius;
  if (j.root.contains("reached_home")) {
    const Json& reached = j.root["reached_home"];
    if (!reached.is_boolean()) j.fail("reached_home", "expected true or false");
    if (reached.get<bool>() != run.reached) j.fail("reached_home", "contradicts final_error_m and reach_radius_m");
  }
  run.initial_seconds = j.number(j.root, "", "initial_ms") * 1e-3;

  run.steps = readSteps(dir / "trajectory.csv", run.start);
  if (j.integer(j.root, "steps") != static_cast<long long>(run.steps.size()))
    j.fail("steps", "says " + std::to_string(j.integer(j.root, "steps")) + " steps, trajectory.csv has " +
                        std::to_string(run.steps.size()));
  for (const PlaybackStep& s : run.steps) run.path.push_back(s.pose);
  run.path.push_back(run.final_pose);
  return run;
}

std::string readPlaybackOptionsJson(const std::filesystem::path& dir) {
  const JsonDoc j = readJson(dir);
  if (!j.root.contains("options")) return "";
  const Json& o = j.root["options"];
  if (!o.is_object()) j.fail("options", "expected an object");
  return o.dump();
}

}  // namespace hl
