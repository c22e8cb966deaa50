#include "experiments/playback/playback_trials.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "experiments/experiments.h"
#include "features/extractor.h"
#include "homing/preset.h"
#include "util/csv.h"
#include "util/errors.h"
#include "util/number_format.h"
#include "util/random.h"

namespace hl {

namespace {

constexpr const char* kRowsName = "experiment rows";

// Mean of `field` over the steps after the first; nullopt for a run of one step.
std::optional<double> cycleMeanMs(const PlaybackRun& run, double PlaybackStep::*field) {
  if (run.steps.size() < 2) return std::nullopt;
  double sum = 0.0;
  for (size_t k = 1; k < run.steps.size(); ++k) sum += run.steps[k].*field;
  return sum / static_cast<double>(run.steps.size() - 1) * 1e3;
}

std::string optionalMs(const std::optional<double>& v) { return v ? formatFixed(*v, 4) : ""; }

long long toMm(double metres) { return std::llround(metres * 1e3); }

std::string pathText(const std::vector<Eigen::Vector2d>& path) {
  std::string s;
  for (const auto& p : path) {
    if (!s.empty()) s += ';';
    s += std::to_string(toMm(p.x())) + ":" + std::to_string(toMm(p.y()));
  }
  return s;
}

std::string viewsText(const std::vector<TrialView>& views) {
  std::string s;
  for (const auto& v : views) {
    if (!s.empty()) s += ';';
    s += std::to_string(toMm(v.position.x())) + ":" + std::to_string(toMm(v.position.y())) + ":" +
         (v.collided ? "1" : "0");
  }
  return s;
}

// "a:b[:c];..." into groups of integers, each of `arity` values.
std::vector<std::vector<long long>> parseGroups(const std::string& text, size_t arity, int line,
                                                const std::string& field) {
  std::vector<std::vector<long long>> out;
  if (trim(text).empty()) return out;
  std::stringstream groups(text);
  std::string group;
  while (std::getline(groups, group, ';')) {
    std::vector<long long> values;
    std::stringstream parts(group);
    std::string part;
    while (std::getline(parts, part, ':')) {
      const auto v = parseInteger(part);
      if (!v) throw DatasetError(kRowsName, line, field, "'" + part + "' is not an integer");
      values.push_back(*v);
    }
    if (values.size() != arity)
      throw DatasetError(kRowsName, line, field, "'" + group + "' needs " + std::to_string(arity) + " values");
    out.push_back(std::move(values));
  }
  return out;
}

double mmToM(long long mm) { return static_cast<double>(mm) * 1e-3; }

}  // namespace

std::string TrialOptions::check() const {
  if (trials < 1) return "trials must be >= 1";
  if (view_width < 16 || view_height < 16) return "view size must be at least 16 x 16";
  if (max_steps < 1) return "max_steps must be >= 1";
  if (!(motion_noise >= 0.0 && motion_noise <= 0.5)) return "motion_noise must be in [0, 0.5]";
  if (!(reach_radius > 0.0)) return "reach_radius must be > 0";
  if (preset.empty()) return "preset must not be empty";
  const auto names = extractorNames();
  if (std::find(names.begin(), names.end(), extractor) == names.end()) return "unknown extractor '" + extractor + "'";
  return "";
}

void checkTrialOptions(const TrialOptions& o) {
  HomingOptions probe;
  try {
    applyNamedPreset(o.preset, probe);  // fail before any trial runs
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("--preset: ") + e.what());
  }
  if (const std::string e = o.check(); !e.empty()) throw std::invalid_argument(e);
}

std::pair<int, int> unitOf(const std::string& name, int unit, int trials, size_t conditions) {
  if (unit < 0 || unit >= trials * static_cast<int>(conditions))
    throw std::invalid_argument(name + ": unit " + std::to_string(unit) + " is outside [0, " +
                                std::to_string(trials * static_cast<int>(conditions)) + ")");
  return {unit / trials, unit % trials};
}

std::uint64_t trialSeed(const TrialOptions& o, int trial) {
  return hashCombine(o.seed, static_cast<std::uint64_t>(trial));
}

PlaybackOptions trialPlaybackOptions(const TrialOptions& o, const std::string& method, int trial) {
  PlaybackOptions p;
  p.method = method;
  applyNamedPreset(o.preset, p.homing);
  p.max_steps = o.max_steps;
  p.motion.turn_sigma = o.motion_noise;
  p.motion.drive_sigma = o.motion_noise;
  p.seed = trialSeed(o, trial);
  p.reach_radius = o.reach_radius;
  p.features.extractor.name = o.extractor;
  if (const std::string e = p.check(); !e.empty()) throw std::invalid_argument("playback options: " + e);
  return p;
}

Eigen::Vector2d uniformIn(Rng& rng, const Eigen::AlignedBox2d& box) {
  const double x = rng.uniform(box.min().x(), box.max().x());
  const double y = rng.uniform(box.min().y(), box.max().y());
  return {x, y};
}

WorldEnvironment trialEnvironment(const std::string& world, const ViewSpec& spec) {
  WorldEnvironmentOptions e;
  e.noise.imu_sigma = deg2rad(0.5);
  e.noise.sonar_sigma = 0.02;
  e.noise.compass_sigma = deg2rad(2.0);
  e.render.threads = 1;
  return WorldEnvironment(makeWorld(world, 1), spec, e);
}

TrialRow trialRow(const std::string& condition, int trial, const PlaybackRun& run, double reach_radius) {
  TrialRow r;
  r.condition = condition;
  r.trial = trial;
  r.method = run.method;
  r.home = run.home;
  r.start = run.start;
  r.final_pose = run.final_pose;
  r.error_mm = run.final_error * 1e3;
  r.steps = static_cast<int>(run.steps.size());
  r.path_length_m = run.path_length;
  r.collisions = run.collisions;
  r.stop_reason = run.stop_reason;
  r.reached = run.final_error <= reach_radius;
  double matches = 0.0;
  for (const auto& s : run.steps) {
    matches += s.matches;
    r.views.push_back({Eigen::Vector2d(s.pose.x, s.pose.y), s.collided});
  }
  r.mean_matches = run.steps.empty() ? 0.0 : matches / static_cast<double>(run.steps.size());
  for (const auto& p : run.path) r.path.emplace_back(p.x, p.y);
  r.initial_ms = run.initial_seconds * 1e3;
  r.step_ms = cycleMeanMs(run, &PlaybackStep::seconds);
  r.extract_ms = cycleMeanMs(run, &PlaybackStep::extract_seconds);
  r.match_ms = cycleMeanMs(run, &PlaybackStep::match_seconds);
  r.klt_ms = cycleMeanMs(run, &PlaybackStep::track_seconds);
  r.method_ms = cycleMeanMs(run, &PlaybackStep::method_seconds);
  return r;
}

TrialRow runTrial(const Environment& env, const std::string& condition, int trial, const Pose& home_pose,
                  const Pose& start, const PlaybackOptions& options, double reach_radius, const JobContext& ctx) {
  // The home's sensor noise has its own stream, so the run's stream (options.seed) is the
  // same for every condition of a trial.
  Rng rng(hashCombine(options.seed, 0x686f6d65ULL));
  const Observation home = env.observe(home_pose, rng);
  const PlaybackRun run = runPlayback(env, home, home_pose, start, options, nullptr, ctx);
  return trialRow(condition, trial, run, reach_radius);
}

std::vector<std::string> trialCsvColumns() {
  return {"condition",         "trial",        "method",    "home_x_m",          "home_y_m",   "home_heading_deg",
          "home_roll_deg",     "start_x_m",    "start_y_m", "start_heading_deg", "final_x_m",  "final_y_m",
          "final_heading_deg", "error_mm",     "steps",     "path_length_m",     "collisions", "stop_reason",
          "reached",           "mean_matches", "path_mm",   "views_mm",          "initial_ms", "step_ms",
          "extract_ms",        "match_ms",     "klt_ms",    "method_ms"};
}

std::vector<std::string> trialTimingColumns() {
  return {"initial_ms", "step_ms", "extract_ms", "match_ms", "klt_ms", "method_ms"};
}

std::string trialCsvHeader() {
  std::string s;
  for (const auto& c : trialCsvColumns()) s += (s.empty() ? "" : ",") + c;
  return s + "\n";
}

std::string trialCsvRow(const TrialRow& r) {
  std::ostringstream o;
  o << csvEscape(r.condition) << "," << r.trial << "," << csvEscape(r.method) << ",";
  o << formatFixed(r.home.x, 4) << "," << formatFixed(r.home.y, 4) << "," << formatFixed(rad2deg(r.home.heading), 3)
    << "," << formatFixed(rad2deg(r.home.tilt.roll), 3) << ",";
  o << formatFixed(r.start.x, 4) << "," << formatFixed(r.start.y, 4) << "," << formatFixed(rad2deg(r.start.heading), 3)
    << ",";
  o << formatFixed(r.final_pose.x, 4) << "," << formatFixed(r.final_pose.y, 4) << ","
    << formatFixed(rad2deg(r.final_pose.heading), 3) << ",";
  o << formatFixed(r.error_mm, 1) << "," << r.steps << "," << formatFixed(r.path_length_m, 4) << "," << r.collisions
    << "," << csvEscape(r.stop_reason) << "," << (r.reached ? 1 : 0) << "," << formatFixed(r.mean_matches, 2) << ",";
  o << pathText(r.path) << "," << viewsText(r.views) << ",";
  o << formatFixed(r.initial_ms, 4) << "," << optionalMs(r.step_ms) << "," << optionalMs(r.extract_ms) << ","
    << optionalMs(r.match_ms) << "," << optionalMs(r.klt_ms) << "," << optionalMs(r.method_ms) << "\n";
  return o.str();
}

std::vector<TrialRow> parseTrialRows(const std::vector<std::string>& unit_texts) {
  std::string text = trialCsvHeader();
  for (const auto& t : unit_texts) {
    text += t;
    if (!t.empty() && t.back() != '\n') text += '\n';
  }
  const CsvTable table = parseCsv(text, kRowsName);
  const auto cols = trialCsvColumns();
  std::vector<int> at;
  for (const auto& c : cols) at.push_back(table.column(c));
  int k = 0;
  auto next = [&]() { return at[static_cast<size_t>(k++)]; };
  std::vector<TrialRow> out;
  for (const auto& row : table.rows) {
    k = 0;
    auto num = [&](const char* name) { return csvNumber(table, row, next(), name); };
    auto deg = [&](const char* name) { return deg2rad(num(name)); };
    auto integer = [&](const char* name) {
      const int col = next();
      const auto v = csvOptionalInt(table, row, col, name);
      if (!v) throw DatasetError(kRowsName, row.line, name, "missing");
      return *v;
    };
    TrialRow r;
    r.condition = csvText(row, next());
    r.trial = integer("trial");
    r.method = csvText(row, next());
    r.home.x = num("home_x_m");
    r.home.y = num("home_y_m");
    r.home.heading = deg("home_heading_deg");
    r.home.tilt.roll = deg("home_roll_deg");
    r.start.x = num("start_x_m");
    r.start.y = num("start_y_m");
    r.start.heading = deg("start_heading_deg");
    r.final_pose.x = num("final_x_m");
    r.final_pose.y = num("final_y_m");
    r.final_pose.heading = deg("final_heading_deg");
    r.error_mm = num("error_mm");
    r.steps = integer("steps");
    r.path_length_m = num("path_length_m");
    r.collisions = integer("collisions");
    r.stop_reason = csvText(row, next());
    r.reached = integer("reached") != 0;
    r.mean_matches = num("mean_matches");
    for (const auto& g : parseGroups(csvText(row, next()), 2, row.line, "path_mm"))
      r.path.emplace_back(mmToM(g[0]), mmToM(g[1]));
    for (const auto& g : parseGroups(csvText(row, next()), 3, row.line, "views_mm"))
      r.views.push_back({Eigen::Vector2d(mmToM(g[0]), mmToM(g[1])), g[2] != 0});
    r.initial_ms = num("initial_ms");
    r.step_ms = csvOptionalNumber(table, row, next(), "step_ms");
    r.extract_ms = csvOptionalNumber(table, row, next(), "extract_ms");
    r.match_ms = csvOptionalNumber(table, row, next(), "match_ms");
    r.klt_ms = csvOptionalNumber(table, row, next(), "klt_ms");
    r.method_ms = csvOptionalNumber(table, row, next(), "method_ms");
    out.push_back(std::move(r));
  }
  return out;
}

PlaybackRun trackRun(const TrialRow& r) {
  PlaybackRun run;
  run.method = r.method;
  run.home = r.home;
  run.start = r.start;
  run.final_pose = r.final_pose;
  run.final_error = r.error_mm * 1e-3;
  run.path_length = r.path_length_m;
  run.collisions = r.collisions;
  run.stop_reason = r.stop_reason;
  for (const auto& p : r.path) run.path.push_back(Pose{.x = p.x(), .y = p.y()});
  for (size_t k = 0; k < r.views.size(); ++k) {
    PlaybackStep s;
    s.step = static_cast<int>(k);
    s.pose = Pose{.x = r.views[k].position.x(), .y = r.views[k].position.y()};
    s.collided = r.views[k].collided;
    run.steps.push_back(std::move(s));
  }
  return run;
}

}  // namespace hl
