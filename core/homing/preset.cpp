#include "homing/preset.h"

#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include "dataset/errors.h"
#include "dataset/yaml_util.h"
#include "homing/registry.h"

namespace hl {

namespace {

using Setter = std::function<void(HomingOptions&, const YamlCtx&, const YAML::Node&, const std::string& field)>;

struct Field {
  std::string section, key;
  Setter set;
};

template <class Ref>
Setter number(Ref ref) {
  return
      [ref](HomingOptions& o, const YamlCtx& y, const YAML::Node& n, const std::string& f) { ref(o) = y.number(n, f); };
}
template <class Ref>
Setter degrees(Ref ref) {
  return [ref](HomingOptions& o, const YamlCtx& y, const YAML::Node& n, const std::string& f) {
    ref(o) = deg2rad(y.number(n, f));
  };
}
template <class Ref>
Setter integer(Ref ref) {
  return [ref](HomingOptions& o, const YamlCtx& y, const YAML::Node& n, const std::string& f) {
    ref(o) = y.integer(n, f, std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
  };
}
template <class Ref>
Setter seed(Ref ref) {
  return [ref](HomingOptions& o, const YamlCtx& y, const YAML::Node& n, const std::string& f) {
    ref(o) = static_cast<std::uint64_t>(y.integer(n, f, 0, std::numeric_limits<int>::max()));
  };
}
template <class Ref>
Setter flag(Ref ref) {
  return [ref](HomingOptions& o, const YamlCtx& y, const YAML::Node& n, const std::string& f) {
    ref(o) = y.boolean(n, f);
  };
}
template <class Ref, class Parse>
Setter choice(Ref ref, Parse parse, const char* allowed) {
  return [ref, parse, allowed](HomingOptions& o, const YamlCtx& y, const YAML::Node& n, const std::string& f) {
    const std::string s = y.text(n, f);
    const auto v = parse(s);
    if (!v) y.fail(n, f, "expected one of " + std::string(allowed) + ", got '" + s + "'");
    ref(o) = *v;
  };
}

#define HL_REF(expr) \
  [](HomingOptions & o) -> auto& { return expr; }

void addHsv(std::vector<Field>& t, const std::string& s, std::function<HsvOptions&(HomingOptions&)> h) {
  t.push_back({s, "g_a", number([h](HomingOptions& o) -> double& { return h(o).g_a; })});
  t.push_back({s, "g_d", number([h](HomingOptions& o) -> double& { return h(o).g_d; })});
  t.push_back({s, "tol_deg", degrees([h](HomingOptions& o) -> double& { return h(o).tol; })});
  t.push_back({s, "dtol_m", number([h](HomingOptions& o) -> double& { return h(o).dtol; })});
  t.push_back({s, "stop_rule",
               choice([h](HomingOptions& o) -> StopRule& { return h(o).stop_rule; }, stopRuleFromString,
                      "both-within, paper")});
  t.push_back(
      {s, "aggregate",
       choice([h](HomingOptions& o) -> Aggregate& { return h(o).aggregate; }, aggregateFromString, "mean, median")});
  t.push_back({s, "outlier_rejection",
               choice([h](HomingOptions& o) -> OutlierRejection& { return h(o).outlier_rejection; },
                      outlierRejectionFromString, "none, ransac")});
  t.push_back({s, "min_matches", integer([h](HomingOptions& o) -> int& { return h(o).min_matches; })});
  t.push_back({s, "ransac_iterations", integer([h](HomingOptions& o) -> int& { return h(o).ransac.iterations; })});
  t.push_back({s, "ransac_threshold_m", number([h](HomingOptions& o) -> double& { return h(o).ransac.threshold; })});
  t.push_back(
      {s, "ransac_threshold_per_m", number([h](HomingOptions& o) -> double& { return h(o).ransac.threshold_per_m; })});
  t.push_back({s, "ransac_seed", seed([h](HomingOptions& o) -> std::uint64_t& { return h(o).ransac.seed; })});
}

void addGoedemeRansac(std::vector<Field>& t, const std::string& s,
                      std::function<GoedemeRansacOptions&(HomingOptions&)> r) {
  t.push_back({s, "iterations", integer([r](HomingOptions& o) -> int& { return r(o).iterations; })});
  t.push_back({s, "inlier_tolerance", number([r](HomingOptions& o) -> double& { return r(o).inlier_tolerance; })});
  t.push_back({s, "min_elevation_deg", degrees([r](HomingOptions& o) -> double& { return r(o).min_elevation; })});
  t.push_back({s, "min_parallax_deg", degrees([r](HomingOptions& o) -> double& { return r(o).min_parallax; })});
  t.push_back({s, "seed", seed([r](HomingOptions& o) -> std::uint64_t& { return r(o).seed; })});
  t.push_back({s, "min_matches", integer([r](HomingOptions& o) -> int& { return r(o).min_matches; })});
  t.push_back({s, "min_inliers", integer([r](HomingOptions& o) -> int& { return r(o).min_inliers; })});
}

const std::vector<Field>& fields() {
  static const std::vector<Field> table = [] {
    std::vector<Field> t;
    addHsv(t, "hsv", [](HomingOptions& o) -> HsvOptions& { return o.hsv; });
    addHsv(t, "rhsv", [](HomingOptions& o) -> HsvOptions& { return o.rhsv.hsv; });
    t.push_back({"rhsv", "tilt_model", choice(HL_REF(o.rhsv.tilt_model), tiltModelFromString, "level, paper-eq6")});
    t.push_back({"rhsv", "near_filter", flag(HL_REF(o.rhsv.near_filter))});
    t.push_back({"rhsv", "near_start_m", number(HL_REF(o.rhsv.near_start))});
    t.push_back({"rhsv", "g_c", number(HL_REF(o.rhsv.g_c))});
    t.push_back({"rhsv", "sonar_d0_m", number(HL_REF(o.rhsv.sonar.d0))});
    t.push_back({"rhsv", "sonar_valley_floor_m", number(HL_REF(o.rhsv.sonar.valley_floor))});
    t.push_back({"rhsv", "sonar_min_valley_width_deg", degrees(HL_REF(o.rhsv.sonar.min_valley_width))});
    t.push_back({"rhsv", "sonar_side_clearance_deg", degrees(HL_REF(o.rhsv.sonar.side_clearance))});
    t.push_back({"argyros", "max_pairs", integer([](HomingOptions& o) -> long long& { return o.argyros.max_pairs; })});
    t.push_back({"argyros", "seed", seed(HL_REF(o.argyros.seed))});
    t.push_back({"argyros", "min_matches", integer(HL_REF(o.argyros.min_matches))});
    addGoedemeRansac(t, "goedeme-ransac", [](HomingOptions& o) -> GoedemeRansacOptions& { return o.goedeme_ransac; });
    addGoedemeRansac(t, "goedeme-ekf", [](HomingOptions& o) -> GoedemeRansacOptions& { return o.goedeme_ekf.ransac; });
    t.push_back({"goedeme-ekf", "bearing_sigma_deg", degrees(HL_REF(o.goedeme_ekf.map.bearing_sigma))});
    t.push_back({"goedeme-ekf", "goal_bearing_sigma_deg", degrees(HL_REF(o.goedeme_ekf.goal.bearing_sigma))});
    t.push_back({"goedeme-ekf", "accel_sigma", number(HL_REF(o.goedeme_ekf.map.accel_sigma))});
    t.push_back({"goedeme-ekf", "turn_sigma_deg", degrees(HL_REF(o.goedeme_ekf.map.turn_sigma))});
    t.push_back({"goedeme-ekf", "initial_speed", number(HL_REF(o.goedeme_ekf.map.initial_speed))});
    t.push_back({"goedeme-ekf", "initial_speed_sigma", number(HL_REF(o.goedeme_ekf.map.initial_speed_sigma))});
    t.push_back({"goedeme-ekf", "init_distance_sigma", number(HL_REF(o.goedeme_ekf.init_distance_sigma))});
    t.push_back({"goedeme-ekf", "goal_distance_sigma", number(HL_REF(o.goedeme_ekf.goal_distance_sigma))});
    t.push_back({"goedeme-ekf", "goal_angle_sigma_deg", degrees(HL_REF(o.goedeme_ekf.goal_angle_sigma))});
    t.push_back({"goedeme-ekf", "goal_iterations", integer(HL_REF(o.goedeme_ekf.goal.iterations))});
    t.push_back({"goedeme-ekf", "update_iterations", integer(HL_REF(o.goedeme_ekf.map.update_iterations))});
    t.push_back({"alv", "min_matches", integer(HL_REF(o.alv.min_matches))});
    t.push_back({"predsearch", "search_step_deg", degrees(HL_REF(o.predsearch.search_step))});
    t.push_back({"predsearch", "delta_m", number(HL_REF(o.predsearch.delta))});
    t.push_back({"predsearch", "distance_m", number(HL_REF(o.predsearch.distance))});
    t.push_back(
        {"predsearch", "cost", choice(HL_REF(o.predsearch.cost), predSearchCostFromString, "squared, absolute")});
    t.push_back({"predsearch", "min_matches", integer(HL_REF(o.predsearch.min_matches))});
    t.push_back({"gradient", "kernel_k_deg", degrees(HL_REF(o.gradient.kernel_k))});
    t.push_back({"gradient", "min_matches", integer(HL_REF(o.gradient.min_matches))});
    t.push_back({"rigid", "iterations", integer(HL_REF(o.rigid.ransac.iterations))});
    t.push_back({"rigid", "threshold_m", number(HL_REF(o.rigid.ransac.threshold))});
    t.push_back({"rigid", "threshold_per_m", number(HL_REF(o.rigid.ransac.threshold_per_m))});
    t.push_back({"rigid", "seed", seed(HL_REF(o.rigid.ransac.seed))});
    t.push_back({"rigid", "level", flag(HL_REF(o.rigid.level))});
    t.push_back({"rigid", "min_matches", integer(HL_REF(o.rigid.min_matches))});
    t.push_back({"rigid", "min_inliers", integer(HL_REF(o.rigid.min_inliers))});
    return t;
  }();
  return table;
}

#undef HL_REF

// check() of one section.
std::string checkSection(const std::string& section, const HomingOptions& o) {
  if (section == "gradient") return o.gradient.check();
  return checkMethodOptions(section, o);
}

}  // namespace

std::vector<std::string> presetKeys() {
  std::vector<std::string> keys;
  for (const auto& f : fields()) keys.push_back(f.section + "." + f.key);
  return keys;
}

void applyPresetText(const std::string& text, const std::filesystem::path& file, HomingOptions& options) {
  const YamlCtx y{file};
  const YAML::Node root = y.parse(text);
  if (!root.IsMap()) y.fail(root, "", "expected a mapping at the top level");
  const std::string format = y.text(y.required(root, "format", "format"), "format");
  if (format != "hominglab-preset")
    y.fail(root["format"], "format", "expected 'hominglab-preset', got '" + format + "'");
  const int version = y.integer(y.required(root, "version", "version"), "version", 1, 1000);
  if (version != 1)
    y.fail(root["version"], "version", "unsupported version " + std::to_string(version) + " (this build reads 1)");
  HomingOptions o = options;  // all or nothing: `options` changes only if the whole file is valid
  for (const auto& kv : root) {
    const std::string section = kv.first.as<std::string>();
    if (section == "format" || section == "version" || section == "name" || section == "description") continue;
    bool known_section = false;
    for (const auto& f : fields()) known_section = known_section || f.section == section;
    if (!known_section) y.fail(kv.first, section, "unknown section (expected a method name or 'gradient')");
    if (!kv.second.IsMap()) y.fail(kv.second, section, "expected a mapping of option keys");
    for (const auto& entry : kv.second) {
      const std::string key = entry.first.as<std::string>();
      const std::string field = section + "." + key;
      const Field* match = nullptr;
      for (const auto& f : fields())
        if (f.section == section && f.key == key) match = &f;
      if (!match) y.fail(entry.first, field, "unknown option");
      match->set(o, y, entry.second, field);
    }
    if (const std::string e = checkSection(section, o); !e.empty()) y.fail(kv.first, section, e);
  }
  options = o;
}

void applyPreset(const std::filesystem::path& file, HomingOptions& options) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DatasetError(file, 0, "", "cannot open preset file");
  std::ostringstream ss;
  ss << in.rdbuf();
  applyPresetText(ss.str(), file, options);
}

void applyNamedPreset(const std::string& name_or_file, HomingOptions& options) {
  const auto& builtin = builtinPresets();
  if (auto it = builtin.find(name_or_file); it != builtin.end()) {
    applyPresetText(it->second, "preset " + name_or_file, options);
    return;
  }
  if (!std::filesystem::exists(name_or_file)) {
    std::string names;
    for (const auto& [n, text] : builtin) names += (names.empty() ? "" : ", ") + n;
    throw DatasetError(name_or_file, 0, "", "no such preset file, and not a built-in preset (" + names + ")");
  }
  applyPreset(name_or_file, options);
}

HomingOptions loadPreset(const std::filesystem::path& file) {
  HomingOptions o;
  applyPreset(file, o);
  return o;
}

}  // namespace hl
