#include "homing/preset_fields.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "dataset/csv.h"
#include "dataset/errors.h"
#include "dataset/yaml_util.h"
#include "homing/registry.h"

namespace hl {

namespace {

using Kind = PresetFieldKind;
constexpr int kIntMin = std::numeric_limits<int>::min();
constexpr int kIntMax = std::numeric_limits<int>::max();

template <class T>
T as(const PresetFieldValue& v, const std::string& name) {
  if (const T* p = std::get_if<T>(&v)) return *p;
  throw std::invalid_argument(name + ": wrong value type for this field");
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Each builder takes a generic accessor `[](auto& o) -> auto& { return o.x.y; }`, which serves
// both get (const) and set. Plain numbers whose key ends in _m are Metres (the file convention;
// "_per_m" is a rate, not a length).
template <class Ref>
PresetField real(const std::string& s, const std::string& k, Ref ref) {
  PresetField f{s, k, endsWith(k, "_m") && !endsWith(k, "_per_m") ? Kind::Metres : Kind::Number, {}, 0, 0, {}, {}};
  f.get = [ref](const HomingOptions& o) -> PresetFieldValue { return ref(o); };
  f.set = [ref, n = f.name()](HomingOptions& o, const PresetFieldValue& v) { ref(o) = as<double>(v, n); };
  return f;
}

template <class Ref>
PresetField degrees(const std::string& s, const std::string& k, Ref ref) {
  PresetField f = real(s, k, ref);
  f.kind = Kind::Degrees;  // stored in radians; only the text is in degrees
  return f;
}

template <class Ref>
PresetField integer(const std::string& s, const std::string& k, Ref ref, int min = kIntMin, int max = kIntMax) {
  PresetField f{s, k, Kind::Integer, {}, min, max, {}, {}};
  f.get = [ref](const HomingOptions& o) -> PresetFieldValue { return static_cast<long long>(ref(o)); };
  f.set = [ref, min, max, n = f.name()](HomingOptions& o, const PresetFieldValue& v) {
    const long long i = as<long long>(v, n);
    if (i < min || i > max)
      throw std::invalid_argument(n + ": must be between " + std::to_string(min) + " and " + std::to_string(max));
    using T = std::remove_reference_t<decltype(ref(o))>;
    ref(o) = static_cast<T>(i);
  };
  return f;
}

template <class Ref>
PresetField seed(const std::string& s, const std::string& k, Ref ref) {
  return integer(s, k, ref, 0, kIntMax);
}

template <class Ref>
PresetField flag(const std::string& s, const std::string& k, Ref ref) {
  PresetField f{s, k, Kind::Flag, {}, 0, 0, {}, {}};
  f.get = [ref](const HomingOptions& o) -> PresetFieldValue { return static_cast<bool>(ref(o)); };
  f.set = [ref, n = f.name()](HomingOptions& o, const PresetFieldValue& v) { ref(o) = as<bool>(v, n); };
  return f;
}

// `parse` is the enum's fromString; `choices` its names in enum order.
template <class Ref, class Parse>
PresetField choice(const std::string& s, const std::string& k, Ref ref, Parse parse, std::vector<std::string> choices) {
  PresetField f{s, k, Kind::Choice, std::move(choices), 0, 0, {}, {}};
  f.get = [ref](const HomingOptions& o) -> PresetFieldValue { return toString(ref(o)); };
  f.set = [ref, parse, n = f.name()](HomingOptions& o, const PresetFieldValue& v) {
    const std::string text = as<std::string>(v, n);
    const auto e = parse(text);
    if (!e) throw std::invalid_argument(n + ": unknown choice '" + text + "'");
    ref(o) = *e;
  };
  return f;
}

#define HL_REF(expr) \
  [](auto& o) -> auto& { return expr; }
#define HL_SUB(expr) \
  [sub](auto& o) -> auto& { return sub(o).expr; }

template <class Sub>
void addHsv(std::vector<PresetField>& t, const std::string& s, Sub sub) {
  t.push_back(real(s, "g_a", HL_SUB(g_a)));
  t.push_back(real(s, "g_d", HL_SUB(g_d)));
  t.push_back(degrees(s, "tol_deg", HL_SUB(tol)));
  t.push_back(real(s, "dtol_m", HL_SUB(dtol)));
  t.push_back(choice(s, "stop_rule", HL_SUB(stop_rule), stopRuleFromString, {"both-within", "paper"}));
  t.push_back(choice(s, "aggregate", HL_SUB(aggregate), aggregateFromString, {"mean", "median"}));
  t.push_back(
      choice(s, "outlier_rejection", HL_SUB(outlier_rejection), outlierRejectionFromString, {"none", "ransac"}));
  t.push_back(integer(s, "min_matches", HL_SUB(min_matches)));
  t.push_back(integer(s, "ransac_iterations", HL_SUB(ransac.iterations)));
  t.push_back(real(s, "ransac_threshold_m", HL_SUB(ransac.threshold)));
  t.push_back(real(s, "ransac_threshold_per_m", HL_SUB(ransac.threshold_per_m)));
  t.push_back(seed(s, "ransac_seed", HL_SUB(ransac.seed)));
}

template <class Sub>
void addGoedemeRansac(std::vector<PresetField>& t, const std::string& s, Sub sub) {
  t.push_back(integer(s, "iterations", HL_SUB(iterations)));
  t.push_back(real(s, "inlier_tolerance", HL_SUB(inlier_tolerance)));
  t.push_back(degrees(s, "min_elevation_deg", HL_SUB(min_elevation)));
  t.push_back(degrees(s, "min_parallax_deg", HL_SUB(min_parallax)));
  t.push_back(seed(s, "seed", HL_SUB(seed)));
  t.push_back(integer(s, "min_matches", HL_SUB(min_matches)));
  t.push_back(integer(s, "min_inliers", HL_SUB(min_inliers)));
}

std::vector<PresetField> makeTable() {
  std::vector<PresetField> t;
  addHsv(t, "hsv", HL_REF(o.hsv));
  addHsv(t, "rhsv", HL_REF(o.rhsv.hsv));
  t.push_back(choice("rhsv", "tilt_model", HL_REF(o.rhsv.tilt_model), tiltModelFromString, {"level", "paper-eq6"}));
  t.push_back(flag("rhsv", "near_filter", HL_REF(o.rhsv.near_filter)));
  t.push_back(real("rhsv", "near_start_m", HL_REF(o.rhsv.near_start)));
  t.push_back(real("rhsv", "g_c", HL_REF(o.rhsv.g_c)));
  t.push_back(real("rhsv", "sonar_d0_m", HL_REF(o.rhsv.sonar.d0)));
  t.push_back(real("rhsv", "sonar_valley_floor_m", HL_REF(o.rhsv.sonar.valley_floor)));
  t.push_back(degrees("rhsv", "sonar_min_valley_width_deg", HL_REF(o.rhsv.sonar.min_valley_width)));
  t.push_back(degrees("rhsv", "sonar_side_clearance_deg", HL_REF(o.rhsv.sonar.side_clearance)));
  t.push_back(
      choice("rhsv", "sonar_clearance", HL_REF(o.rhsv.sonar.clearance), sonarClearanceFromString, {"angular", "body"}));
  t.push_back(real("rhsv", "sonar_robot_radius_m", HL_REF(o.rhsv.sonar.robot_radius)));
  t.push_back(real("rhsv", "sonar_margin_m", HL_REF(o.rhsv.sonar.margin)));
  t.push_back(integer("argyros", "max_pairs", HL_REF(o.argyros.max_pairs)));
  t.push_back(seed("argyros", "seed", HL_REF(o.argyros.seed)));
  t.push_back(integer("argyros", "min_matches", HL_REF(o.argyros.min_matches)));
  addGoedemeRansac(t, "goedeme-ransac", HL_REF(o.goedeme_ransac));
  addGoedemeRansac(t, "goedeme-ekf", HL_REF(o.goedeme_ekf.ransac));
  t.push_back(degrees("goedeme-ekf", "bearing_sigma_deg", HL_REF(o.goedeme_ekf.map.bearing_sigma)));
  t.push_back(degrees("goedeme-ekf", "goal_bearing_sigma_deg", HL_REF(o.goedeme_ekf.goal.bearing_sigma)));
  t.push_back(real("goedeme-ekf", "accel_sigma", HL_REF(o.goedeme_ekf.map.accel_sigma)));
  t.push_back(degrees("goedeme-ekf", "turn_sigma_deg", HL_REF(o.goedeme_ekf.map.turn_sigma)));
  t.push_back(real("goedeme-ekf", "initial_speed", HL_REF(o.goedeme_ekf.map.initial_speed)));
  t.push_back(real("goedeme-ekf", "initial_speed_sigma", HL_REF(o.goedeme_ekf.map.initial_speed_sigma)));
  t.push_back(real("goedeme-ekf", "init_distance_sigma", HL_REF(o.goedeme_ekf.init_distance_sigma)));
  t.push_back(real("goedeme-ekf", "goal_distance_sigma", HL_REF(o.goedeme_ekf.goal_distance_sigma)));
  t.push_back(degrees("goedeme-ekf", "goal_angle_sigma_deg", HL_REF(o.goedeme_ekf.goal_angle_sigma)));
  t.push_back(integer("goedeme-ekf", "goal_iterations", HL_REF(o.goedeme_ekf.goal.iterations)));
  t.push_back(integer("goedeme-ekf", "update_iterations", HL_REF(o.goedeme_ekf.map.update_iterations)));
  t.push_back(integer("alv", "min_matches", HL_REF(o.alv.min_matches)));
  t.push_back(degrees("predsearch", "search_step_deg", HL_REF(o.predsearch.search_step)));
  t.push_back(real("predsearch", "delta_m", HL_REF(o.predsearch.delta)));
  t.push_back(real("predsearch", "distance_m", HL_REF(o.predsearch.distance)));
  t.push_back(
      choice("predsearch", "cost", HL_REF(o.predsearch.cost), predSearchCostFromString, {"squared", "absolute"}));
  t.push_back(integer("predsearch", "min_matches", HL_REF(o.predsearch.min_matches)));
  t.push_back(degrees("gradient", "kernel_k_deg", HL_REF(o.gradient.kernel_k)));
  t.push_back(integer("gradient", "min_matches", HL_REF(o.gradient.min_matches)));
  t.push_back(integer("rigid", "iterations", HL_REF(o.rigid.ransac.iterations)));
  t.push_back(real("rigid", "threshold_m", HL_REF(o.rigid.ransac.threshold)));
  t.push_back(real("rigid", "threshold_per_m", HL_REF(o.rigid.ransac.threshold_per_m)));
  t.push_back(seed("rigid", "seed", HL_REF(o.rigid.ransac.seed)));
  t.push_back(flag("rigid", "level", HL_REF(o.rigid.level)));
  t.push_back(integer("rigid", "min_matches", HL_REF(o.rigid.min_matches)));
  t.push_back(integer("rigid", "min_inliers", HL_REF(o.rigid.min_inliers)));
  return t;
}

#undef HL_SUB
#undef HL_REF

// Shortest decimal degrees d with deg2rad(d) == radians (formatDegrees' rounded text when it
// reads back exactly, else a neighbouring double of rad2deg(radians)).
std::string degreesText(double radians) {
  const std::string rounded = formatDegrees(radians);
  if (const auto d = parseNumber(rounded); d && deg2rad(*d) == radians) return rounded;
  const double centre = rad2deg(radians);
  double lo = centre, hi = centre;
  for (int k = 0; k < 16; ++k) {
    if (deg2rad(hi) == radians) return formatNumber(hi + 0.0);
    if (deg2rad(lo) == radians) return formatNumber(lo + 0.0);
    hi = std::nextafter(hi, std::numeric_limits<double>::infinity());
    lo = std::nextafter(lo, -std::numeric_limits<double>::infinity());
  }
  return formatNumber(centre + 0.0);  // not reachable from any decimal degrees: nearest
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

}  // namespace

const std::vector<PresetField>& presetFields() {
  static const std::vector<PresetField> table = makeTable();
  return table;
}

std::vector<std::string> presetSections() {
  std::vector<std::string> out;
  for (const auto& f : presetFields())
    if (out.empty() || out.back() != f.section) out.push_back(f.section);
  return out;
}

const PresetField& presetField(const std::string& section_key) {
  for (const auto& f : presetFields())
    if (f.name() == section_key) return f;
  throw std::invalid_argument("unknown preset field '" + section_key + "'");
}

std::string checkPresetSection(const std::string& section, const HomingOptions& o) {
  if (section == "gradient") return o.gradient.check();
  return checkMethodOptions(section, o);
}

PresetFieldValue parsePresetValue(const PresetField& f, const std::string& text, const std::filesystem::path& file,
                                  int line) {
  const YamlCtx y{file};
  const YAML::Node n(text);  // a plain scalar: the same readers as a file's values
  const std::string name = f.name();
  try {
    switch (f.kind) {
      case Kind::Number:
      case Kind::Metres: return y.number(n, name);
      case Kind::Degrees: return deg2rad(y.number(n, name));
      case Kind::Integer: return static_cast<long long>(y.integer(n, name, f.min, f.max));
      case Kind::Flag: return y.boolean(n, name);
      case Kind::Choice: {
        const std::string s = y.text(n, name);
        for (const auto& c : f.choices)
          if (c == s) return s;
        std::string allowed;
        for (const auto& c : f.choices) allowed += (allowed.empty() ? "" : ", ") + c;
        y.fail(n, name, "expected one of " + allowed + ", got '" + s + "'");
      }
    }
  } catch (const DatasetError& e) {
    throw DatasetError(e.file(), line, e.field(), e.message());  // the node made here has no line
  }
  throw std::logic_error("parsePresetValue: unhandled kind");
}

std::string formatPresetValue(const PresetField& f, const PresetFieldValue& v) {
  if (const double* d = std::get_if<double>(&v)) return f.kind == Kind::Degrees ? degreesText(*d) : formatNumber(*d);
  if (const long long* i = std::get_if<long long>(&v)) return std::to_string(*i);
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  return std::get<std::string>(v);
}

std::string presetValue(const HomingOptions& o, const std::string& section_key) {
  const PresetField& f = presetField(section_key);
  return formatPresetValue(f, f.get(o));
}

void setPresetValue(HomingOptions& o, const std::string& section_key, const std::string& text) {
  const PresetField& f = presetField(section_key);
  f.set(o, parsePresetValue(f, text, "option", 0));
}

std::string presetText(const HomingOptions& o, const std::string& name, const std::string& description) {
  std::ostringstream out;
  out << "format: hominglab-preset\nversion: 1\nname: " << quoted(name) << "\ndescription: " << quoted(description)
      << "\n";
  std::string section;
  for (const auto& f : presetFields()) {
    if (f.section != section) {
      section = f.section;
      out << "\n" << section << ":\n";
    }
    out << "  " << f.key << ": " << formatPresetValue(f, f.get(o)) << "\n";
  }
  return out.str();
}

}  // namespace hl
