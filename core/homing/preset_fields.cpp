#include "homing/preset_fields.h"

#include <sstream>

#include "homing/registry.h"
#include "util/option_builders.h"

namespace hl {

namespace {

constexpr long long kIntMax = std::numeric_limits<int>::max();
const char* const kTable41 = "Fang & Lyons 2018, Table 4.1";
const char* const kFang = "Fang & Lyons 2018";
const char* const kGoedeme = "Goedemé et al. 2005";
const char* const kBearingOnly = "Schroeter & Newman 2008";
const char* const kOurs = "HomingLab";

#define HL_SUB(expr) \
  [sub](auto& o) -> auto& { return sub(o).expr; }

template <class Sub>
void addHsv(OptionTable<HomingOptions>& t, const std::string& s, Sub sub) {
  OptionTableBuilder<HomingOptions> b(t, s);
  b.number("g_a", HL_SUB(g_a), {.help = "rotation gain: turn g_a times the homing angle", .source = kTable41});
  b.number("g_d", HL_SUB(g_d), {.help = "translation gain: drive g_d times the homing distance", .source = kTable41});
  b.degrees("tol_deg", HL_SUB(tol),
            {.help = "rotation tolerance of the stop rule", .source = "Fang & Lyons 2018, Table 4.1 (printed 150)"});
  b.metres("dtol_m", HL_SUB(dtol), {.help = "distance tolerance of the stop rule (250 mm)", .source = kTable41});
  b.enumeration("stop_rule", HL_SUB(stop_rule), stopRuleFromString, {"both-within", "paper"},
                {.help = "both-within: stop when angle and distance are inside; paper: the printed loop condition",
                 .source = "Fang & Lyons 2018, Algorithm 1"});
  b.enumeration("aggregate", HL_SUB(aggregate), aggregateFromString, {"mean", "median"},
                {.help = "how the per-match vectors are combined (the paper: mean)", .source = kFang});
  b.enumeration("outlier_rejection", HL_SUB(outlier_rejection), outlierRejectionFromString, {"none", "ransac"},
                {.help = "ransac: keep only matches of the best rigid motion (the paper: none)", .source = kOurs});
  b.integer("min_matches", HL_SUB(min_matches), {.help = "fewer usable matches give too-few-matches", .source = kOurs},
            0);
  b.integer("ransac_iterations", HL_SUB(ransac.iterations),
            {.help = "RANSAC samples (outlier_rejection ransac)", .source = kOurs});
  b.metres("ransac_threshold_m", HL_SUB(ransac.threshold),
           {.help = "RANSAC inlier residual at zero range", .source = kOurs});
  b.number("ransac_threshold_per_m", HL_SUB(ransac.threshold_per_m),
           {.help = "RANSAC inlier residual growth per metre of range (stereo depth error)",
            .source = kOurs,
            .unit = "m per m"});
  b.metres("ransac_min_separation_m", HL_SUB(ransac.min_separation),
           {.help = "a RANSAC sample's two points must be this far apart", .source = kOurs});
  b.integer("ransac_seed", HL_SUB(ransac.seed), {.help = "RANSAC sampling seed", .source = kOurs}, 0, kIntMax);
}

template <class Sub>
void addGoedemeRansac(OptionTable<HomingOptions>& t, const std::string& s, Sub sub) {
  OptionTableBuilder<HomingOptions> b(t, s);
  b.integer("iterations", HL_SUB(iterations),
            {.help = "RANSAC samples; every pair when there are fewer", .source = "Goedemé et al. 2005, IV-A"});
  b.number("inlier_tolerance", HL_SUB(inlier_tolerance),
           {.help = "largest |cross(w_k, g)| of an inlier (weighted ratio difference)", .source = kOurs});
  b.degrees("min_elevation_deg", HL_SUB(min_elevation),
            {.help = "features nearer the horizon give no usable ratio", .source = kOurs});
  b.degrees("min_parallax_deg", HL_SUB(min_parallax),
            {.help = "triangulating a map feature needs this angle between its rays", .source = kOurs});
  b.integer("seed", HL_SUB(seed), {.help = "RANSAC sampling seed", .source = kOurs}, 0, kIntMax);
  b.integer("min_matches", HL_SUB(min_matches),
            {.help = "fewer matches with elevations give too-few-matches", .source = kOurs}, 0);
  b.integer("min_inliers", HL_SUB(min_inliers),
            {.help = "fewer inliers (the sample included) give degenerate", .source = kOurs}, 0);
}

const char* const kZeil = "Zeil, Hofmann & Chahl 2003";
const char* const kMoellerVardy = "Möller & Vardy 2006";
const char* const kMinWarping = "Möller, Krzykawski & Gerstmayr 2010";
const char* const kFranz = "Franz, Schölkopf, Mallot & Bülthoff 1998";

// The panorama preparation every whole-image method has (core/holistic/panorama.h).
template <class Sub>
void addPrep(OptionTableBuilder<HomingOptions>& b, Sub sub) {
  b.integer("width", HL_SUB(width),
            {.help = "columns the panoramas are resized to (0: the view's own)", .source = kOurs}, 0, 4096);
  b.integer("height", HL_SUB(height), {.help = "rows they are resized to (0: keep the aspect ratio)", .source = kOurs},
            0, 4096);
  b.number("sky_rows", HL_SUB(sky_rows), {.help = "share of the rows masked from the top (sky)", .source = kZeil}, 0.0,
           0.95);
  b.number("ground_rows", HL_SUB(ground_rows),
           {.help = "share of the rows masked from the bottom (ground)", .source = kZeil}, 0.0, 0.95);
}

void addHolistic(OptionTable<HomingOptions>& t) {
  const std::vector<std::string> metrics{"absolute", "rms", "correlation"};
  OptionTableBuilder<HomingOptions> r(t, "ridf");
  addPrep(
      r, [](auto& o) -> auto& { return o.ridf.prep; });
  r.enumeration("metric", HL_OPTION(o.ridf.metric), idfMetricFromString, metrics,
                {.help = "image difference: mean absolute, RMS, or 1 - correlation", .source = kZeil});
  OptionTableBuilder<HomingOptions> d(t, "did");
  addPrep(
      d, [](auto& o) -> auto& { return o.did.prep; });
  d.enumeration("metric", HL_OPTION(o.did.metric), idfMetricFromString, metrics,
                {.help = "image difference: mean absolute, RMS, or 1 - correlation", .source = kZeil});
  d.flag("use_compass", HL_OPTION(o.did.use_compass),
         {.help = "align by the views' compasses when both have one (else by the RIDF)", .source = kZeil});
  d.enumeration("ridf_metric", HL_OPTION(o.did.ridf_metric), idfMetricFromString, metrics,
                {.help = "image difference of the RIDF alignment", .source = kZeil});
  d.metres("test_step_m", HL_OPTION(o.did.test_step),
           {.help = "playback in a world: length of the two test steps (ahead and to the left)", .source = kZeil});
  OptionTableBuilder<HomingOptions> m(t, "mfdid");
  addPrep(
      m, [](auto& o) -> auto& { return o.mfdid.prep; });
  m.flag("use_compass", HL_OPTION(o.mfdid.use_compass),
         {.help = "align by the views' compasses when both have one (else by the RIDF)", .source = kMoellerVardy});
  m.enumeration("ridf_metric", HL_OPTION(o.mfdid.ridf_metric), idfMetricFromString, metrics,
                {.help = "image difference of the RIDF alignment", .source = kZeil});
  OptionTableBuilder<HomingOptions> f(t, "warping");
  addPrep(
      f, [](auto& o) -> auto& { return o.warping.prep; });
  f.integer("direction_steps", HL_OPTION(o.warping.search.direction_steps),
            {.help = "candidate travel directions", .source = kFranz}, 4, 4096);
  f.integer("compass_steps", HL_OPTION(o.warping.search.compass_steps),
            {.help = "candidate heading changes", .source = kFranz}, 4, 4096);
  f.integer("distance_steps", HL_OPTION(o.warping.search.distance_steps),
            {.help = "candidate ratios of travel to landmark distance", .source = kFranz}, 1, 1000);
  f.number("max_ratio", HL_OPTION(o.warping.search.max_ratio),
           {.help = "largest ratio of travel to landmark distance", .source = kFranz}, 0.01, 0.99);
  OptionTableBuilder<HomingOptions> w(t, "minwarping");
  addPrep(
      w, [](auto& o) -> auto& { return o.minwarping.prep; });
  w.integer("direction_steps", HL_OPTION(o.minwarping.search.direction_steps),
            {.help = "candidate travel directions (divides width)", .source = kMinWarping}, 4, 4096);
  w.integer("compass_steps", HL_OPTION(o.minwarping.search.compass_steps),
            {.help = "candidate heading changes (divides width)", .source = kMinWarping}, 4, 4096);
  w.integer("scale_planes", HL_OPTION(o.minwarping.search.scale_planes),
            {.help = "vertical magnifications searched, log-spaced", .source = kMinWarping}, 1, 64);
  w.number("max_scale", HL_OPTION(o.minwarping.search.max_scale),
           {.help = "largest magnification (and 1 / the smallest)", .source = kMinWarping}, 1.0, 10.0);
}

#undef HL_SUB

void addRhsv(OptionTable<HomingOptions>& t) {
  OptionTableBuilder<HomingOptions> b(t, "rhsv");
  b.enumeration("tilt_model", HL_OPTION(o.rhsv.tilt_model), tiltModelFromString, {"level", "paper-eq6"},
                {.help = "level: level both views by their IMU tilt; paper-eq6: the printed formulas",
                 .source = "Fang & Lyons 2018, eq. 6"});
  b.flag("near_filter", HL_OPTION(o.rhsv.near_filter),
         {.help = "keep only features nearer than the shrinking D_c", .source = "Fang & Lyons 2018, eqs. 8-9"});
  b.metres("near_start_m", HL_OPTION(o.rhsv.near_start),
           {.help = "D_c at the first step: nearest features kept", .source = "Fang & Lyons 2018 (D0)"});
  b.number("g_c", HL_OPTION(o.rhsv.g_c),
           {.help = "near-filter gain: D_c = g_c |d| after the first step", .source = kTable41});
  b.metres("sonar_d0_m", HL_OPTION(o.rhsv.sonar.d0),
           {.help = "obstacles farther than this are ignored (D0)", .source = "Fang & Lyons 2018, Table 4.1, eq. 10"});
  b.metres("sonar_valley_floor_m", HL_OPTION(o.rhsv.sonar.valley_floor),
           {.help = "histogram bins at or below this are free", .source = kOurs});
  b.degrees("sonar_min_valley_width_deg", HL_OPTION(o.rhsv.sonar.min_valley_width),
            {.help = "narrower free runs are not navigable (pi/4)", .source = "Fang & Lyons 2018, sec. 3.2"});
  b.degrees("sonar_side_clearance_deg", HL_OPTION(o.rhsv.sonar.side_clearance),
            {.help = "free space needed each side of a heading (pi/8)", .source = "Fang & Lyons 2018, sec. 3.2"});
  b.enumeration("sonar_clearance", HL_OPTION(o.rhsv.sonar.clearance), sonarClearanceFromString, {"angular", "body"},
                {.help = "angular: the paper's fixed widths; body: obstacles enlarged by the robot's radius (VFH+)",
                 .source = kFang});
  b.metres("sonar_robot_radius_m", HL_OPTION(o.rhsv.sonar.robot_radius),
           {.help = "body clearance: the robot's disc (Pioneer 3-AT about 0.25 m)", .source = kOurs});
  b.metres("sonar_margin_m", HL_OPTION(o.rhsv.sonar.margin),
           {.help = "body clearance: extra room beyond the radius", .source = kOurs});
}

void addGoedemeEkf(OptionTable<HomingOptions>& t) {
  addGoedemeRansac(t, "goedeme-ekf", HL_OPTION(o.goedeme_ekf.ransac));
  OptionTableBuilder<HomingOptions> b(t, "goedeme-ekf");
  const std::string ekf = "Goedemé et al. 2005, IV-B";
  b.degrees("bearing_sigma_deg", HL_OPTION(o.goedeme_ekf.map.bearing_sigma),
            {.help = "noise of one tracked bearing (local map EKF)", .source = ekf});
  b.degrees("goal_bearing_sigma_deg", HL_OPTION(o.goedeme_ekf.goal.bearing_sigma),
            {.help = "noise of one goal-view bearing (goal EKF)", .source = ekf});
  b.number("accel_sigma", HL_OPTION(o.goedeme_ekf.map.accel_sigma),
           {.help = "random acceleration of the motion model", .source = kOurs, .unit = "map units/s²"});
  b.degrees("turn_sigma_deg", HL_OPTION(o.goedeme_ekf.map.turn_sigma),
            {.help = "random turn beyond the commanded one, per second", .source = kOurs});
  b.number("initial_speed", HL_OPTION(o.goedeme_ekf.map.initial_speed),
           {.help = "speed the map EKF starts from", .source = kOurs, .unit = "map units/s"});
  b.number("initial_speed_sigma", HL_OPTION(o.goedeme_ekf.map.initial_speed_sigma),
           {.help = "its std", .source = kOurs, .unit = "map units/s"});
  b.number("init_distance_sigma", HL_OPTION(o.goedeme_ekf.init_distance_sigma),
           {.help = "relative std of triangulated feature distances", .source = kOurs});
  b.number("goal_distance_sigma", HL_OPTION(o.goedeme_ekf.goal_distance_sigma),
           {.help = "relative std of the initial goal distance", .source = kOurs});
  b.degrees("goal_angle_sigma_deg", HL_OPTION(o.goedeme_ekf.goal_angle_sigma),
            {.help = "std of the initial goal bearing and heading", .source = kOurs});
  b.integer("goal_iterations", HL_OPTION(o.goedeme_ekf.goal.iterations),
            {.help = "iterated-EKF relinearisations of the goal update", .source = kOurs});
  b.integer("update_iterations", HL_OPTION(o.goedeme_ekf.map.update_iterations),
            {.help = "1: the plain EKF of the paper; more: an iterated EKF", .source = ekf});
}

void addBearingOnly(OptionTable<HomingOptions>& t) {
  OptionTableBuilder<HomingOptions> alv(t, "alv");
  alv.integer("min_matches", HL_OPTION(o.alv.min_matches),
              {.help = "fewer matches with bearings give too-few-matches", .source = kOurs}, 0);
  OptionTableBuilder<HomingOptions> p(t, "predsearch");
  p.degrees("search_step_deg", HL_OPTION(o.predsearch.search_step),
            {.help = "spacing of the candidate directions", .source = kBearingOnly});
  p.metres("delta_m", HL_OPTION(o.predsearch.delta),
           {.help = "predicted displacement (the paper: 10 to 40 cm)", .source = kBearingOnly});
  p.metres("distance_m", HL_OPTION(o.predsearch.distance),
           {.help = "assumed equal landmark distance D", .source = kBearingOnly});
  p.enumeration("cost", HL_OPTION(o.predsearch.cost), predSearchCostFromString, {"squared", "absolute"},
                {.help = "sum of squared or absolute bearing differences", .source = kBearingOnly});
  p.integer("min_matches", HL_OPTION(o.predsearch.min_matches),
            {.help = "fewer matches with bearings give too-few-matches", .source = kOurs}, 0);
  OptionTableBuilder<HomingOptions> g(t, "gradient");
  g.degrees("kernel_k_deg", HL_OPTION(o.gradient.kernel_k),
            {.help = "grad-kw kernel width (weight 0.5 at this bearing difference)", .source = kBearingOnly});
  g.integer("min_matches", HL_OPTION(o.gradient.min_matches),
            {.help = "fewer matches with bearings give too-few-matches", .source = kOurs}, 0);
}

void addRigid(OptionTable<HomingOptions>& t) {
  OptionTableBuilder<HomingOptions> b(t, "rigid");
  b.integer("iterations", HL_OPTION(o.rigid.ransac.iterations),
            {.help = "RANSAC samples; every pair when there are fewer", .source = kOurs});
  b.metres("min_separation_m", HL_OPTION(o.rigid.ransac.min_separation),
           {.help = "a sample's two points must be this far apart", .source = kOurs});
  b.integer("seed", HL_OPTION(o.rigid.ransac.seed), {.help = "RANSAC sampling seed", .source = kOurs}, 0, kIntMax);
  b.metres("noise_sigma_m", HL_OPTION(o.rigid.noise.sigma_m),
           {.help = "point noise floor, both along and across the ray", .source = kOurs});
  b.number("noise_sigma_per_m2", HL_OPTION(o.rigid.noise.sigma_per_m2),
           {.help = "point noise along the ray per squared metre of range", .source = kOurs, .unit = "m per m²"});
  b.degrees("noise_bearing_sigma_deg", HL_OPTION(o.rigid.noise.bearing_sigma),
            {.help = "point noise across the ray", .source = kOurs});
  b.number("gate", HL_OPTION(o.rigid.gate),
           {.help = "inlier: squared Mahalanobis residual at most this (chi-square, 2 dof, 99 %)", .source = kOurs});
  b.flag("level", HL_OPTION(o.rigid.level), {.help = "level both views by their IMU tilt", .source = kOurs});
  b.integer("min_matches", HL_OPTION(o.rigid.min_matches),
            {.help = "fewer usable matches give too-few-matches", .source = kOurs}, 0);
  b.integer("min_inliers", HL_OPTION(o.rigid.min_inliers), {.help = "fewer inliers give degenerate", .source = kOurs},
            0);
}

OptionTable<HomingOptions> makeTable() {
  OptionTable<HomingOptions> t;
  addHsv(t, "hsv", HL_OPTION(o.hsv));
  addHsv(t, "rhsv", HL_OPTION(o.rhsv.hsv));
  addRhsv(t);
  OptionTableBuilder<HomingOptions> a(t, "argyros");
  a.integer("max_pairs", HL_OPTION(o.argyros.max_pairs),
            {.help = "match pairs used at most; more are sampled", .source = kOurs}, 1);
  a.integer("seed", HL_OPTION(o.argyros.seed), {.help = "pair sampling seed", .source = kOurs}, 0, kIntMax);
  a.integer("min_matches", HL_OPTION(o.argyros.min_matches),
            {.help = "fewer matches with bearings give too-few-matches", .source = kOurs}, 0);
  addGoedemeRansac(t, "goedeme-ransac", HL_OPTION(o.goedeme_ransac));
  addGoedemeEkf(t);
  addBearingOnly(t);
  addRigid(t);
  addHolistic(t);
  return t;
}

}  // namespace

const OptionTable<HomingOptions>& presetFields() {
  static const OptionTable<HomingOptions> table = makeTable();
  return table;
}

std::vector<std::string> presetSections() {
  std::vector<std::string> out;
  for (const auto& f : presetFields())
    if (out.empty() || out.back() != f.section) out.push_back(f.section);
  return out;
}

const PresetField& presetField(const std::string& section_key) { return option(presetFields(), section_key); }

std::string checkPresetSection(const std::string& section, const HomingOptions& o) {
  if (section == "gradient") return o.gradient.check();
  return checkMethodOptions(section, o);
}

std::string presetValue(const HomingOptions& o, const std::string& section_key) {
  return optionText(presetFields(), o, section_key);
}

void setPresetValue(HomingOptions& o, const std::string& section_key, const std::string& text) {
  setOptionText(presetFields(), o, section_key, text);
}

std::string methodOptionsFingerprint(const std::string& method, const HomingOptions& o) {
  const std::string section = methodInfo(method).options;
  std::string out = method + "{";
  for (const auto& f : presetFields())
    if (f.section == section) out += f.key + "=" + formatOptionValue(f, f.get(o)) + ";";
  return out + "}";
}

namespace {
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

std::string presetText(const HomingOptions& o, const std::string& name, const std::string& description) {
  std::ostringstream out;
  out << "format: hominglab-preset\nversion: 1\nname: " << quoted(name) << "\ndescription: " << quoted(description)
      << "\n"
      << optionsYamlText(optionValues(presetFields(), o));
  return out.str();
}

}  // namespace hl
