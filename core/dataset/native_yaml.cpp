// dataset.yaml of the native format: parsing (with located errors) and writing.
#include <set>
#include <sstream>

#include "dataset/native_format.h"
#include "geometry/angles.h"
#include "util/errors.h"
#include "util/yaml_util.h"

namespace hl {

namespace {

constexpr int kMaxSide = 16384;

ElevationModel parseElevation(const YamlCtx& y, const YAML::Node& n, const std::string& field, int rows) {
  const std::string model = y.text(y.required(n, "model", field + ".model"), field + ".model");
  if (model == "none") {
    y.onlyKeys(n, {"model"}, field);
    return {};
  }
  if (model == "linear") {
    y.onlyKeys(n, {"model", "top_deg", "bottom_deg"}, field);
    const double top = y.number(y.required(n, "top_deg", field + ".top_deg"), field + ".top_deg");
    const double bottom = y.number(y.required(n, "bottom_deg", field + ".bottom_deg"), field + ".bottom_deg");
    if (rows <= 0) y.fail(n, field, "a linear elevation model needs the image height");
    return ElevationModel::linear(deg2rad(top), deg2rad(bottom), rows);
  }
  if (model == "polynomial") {
    y.onlyKeys(n, {"model", "coefficients_deg"}, field);
    auto c =
        y.numbers(y.required(n, "coefficients_deg", field + ".coefficients_deg"), field + ".coefficients_deg", 1, 12);
    for (double& v : c) v = deg2rad(v);
    return ElevationModel{c};
  }
  y.fail(n, field + ".model", "expected none, linear or polynomial, got '" + model + "'");
}

// `extra`: the other keys the same mapping may hold (a sub-image's pan_deg).
PinholeIntrinsics parseIntrinsics(const YamlCtx& y, const YAML::Node& n, const std::string& f,
                                  std::vector<std::string> extra = {}) {
  for (const char* key : {"width", "height", "fx", "fy", "cx", "cy"}) extra.emplace_back(key);
  y.onlyKeys(n, extra, f);
  PinholeIntrinsics k;
  k.width = y.integer(y.required(n, "width", f + ".width"), f + ".width", 1, kMaxSide);
  k.height = y.integer(y.required(n, "height", f + ".height"), f + ".height", 1, kMaxSide);
  k.fx = y.number(y.required(n, "fx", f + ".fx"), f + ".fx");
  k.fy = y.number(y.required(n, "fy", f + ".fy"), f + ".fy");
  k.cx = y.number(y.required(n, "cx", f + ".cx"), f + ".cx");
  k.cy = y.number(y.required(n, "cy", f + ".cy"), f + ".cy");
  if (!(k.fx > 0)) y.fail(n["fx"], f + ".fx", "must be positive");
  if (k.fy == 0) y.fail(n["fy"], f + ".fy", "must not be 0 (negative when image rows run upwards)");
  return k;
}

DepthEncoding parseDepth(const YamlCtx& y, const YAML::Node& n, const std::string& f) {
  DepthEncoding d;
  const std::string enc = y.text(y.required(n, "encoding", f + ".encoding"), f + ".encoding");
  if (enc == "none") {
    y.onlyKeys(n, {"encoding"}, f);
    return d;
  }
  if (enc == "depth16") {
    y.onlyKeys(n, {"encoding", "scale_m"}, f);
    d.kind = DepthEncoding::Kind::Depth16;
    d.scale = y.number(y.required(n, "scale_m", f + ".scale_m"), f + ".scale_m");
    if (!(d.scale > 0)) y.fail(n["scale_m"], f + ".scale_m", "must be positive (metres per unit)");
    return d;
  }
  if (enc == "disparity16") {
    y.onlyKeys(n, {"encoding", "scale_px", "baseline_m", "focal_px"}, f);
    d.kind = DepthEncoding::Kind::Disparity16;
    d.scale = y.number(y.required(n, "scale_px", f + ".scale_px"), f + ".scale_px");
    d.baseline = y.number(y.required(n, "baseline_m", f + ".baseline_m"), f + ".baseline_m");
    d.focal = y.number(y.required(n, "focal_px", f + ".focal_px"), f + ".focal_px");
    if (!(d.scale > 0) || !(d.baseline > 0) || !(d.focal > 0))
      y.fail(n, f, "scale_px, baseline_m and focal_px must be positive");
    return d;
  }
  y.fail(n["encoding"], f + ".encoding", "expected none, depth16 or disparity16, got '" + enc + "'");
}

ViewSpec parseView(const YamlCtx& y, const YAML::Node& n, const std::string& f) {
  if (!n.IsMap()) y.fail(n, f, "expected a mapping");
  ViewSpec v;
  v.name = y.text(y.required(n, "name", f + ".name"), f + ".name");
  for (char c : v.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
      y.fail(n["name"], f + ".name", "view names may contain letters, digits, '-' and '_' only");
  const std::string kind = y.text(y.required(n, "kind", f + ".kind"), f + ".kind");
  const auto k = viewKindFromString(kind);
  if (!k) y.fail(n["kind"], f + ".kind", "expected panorama, stereo-strip, rgbd, mono or omni-raw, got '" + kind + "'");
  v.kind = *k;
  std::vector<std::string> keys = {"name", "kind", "mount", "depth"};
  switch (v.kind) {
    case ViewKind::Panorama:
      keys.insert(keys.end(), {"width", "height", "azimuth_left_deg", "clockwise", "elevation"});
      break;
    case ViewKind::StereoStrip: keys.emplace_back("sub_images"); break;
    case ViewKind::Rgbd:
    case ViewKind::Mono: keys.emplace_back("intrinsics"); break;
    case ViewKind::OmniRaw:
      keys.insert(keys.end(), {"width", "height", "centre_px", "r_inner_px", "r_outer_px", "elevation"});
      break;
  }
  y.onlyKeys(n, keys, f);
  if (n["mount"]) {
    const YAML::Node m = n["mount"];
    y.onlyKeys(m, {"position_m", "pan_deg", "tilt_deg"}, f + ".mount");
    if (m["position_m"]) {
      auto p = y.numbers(m["position_m"], f + ".mount.position_m", 3, 3);
      v.mount.position = {p[0], p[1], p[2]};
    }
    v.mount.pan = deg2rad(y.optionalNumber(m, "pan_deg", f + ".mount.pan_deg").value_or(0.0));
    v.mount.tilt = deg2rad(y.optionalNumber(m, "tilt_deg", f + ".mount.tilt_deg").value_or(0.0));
  }
  if (n["depth"]) v.depth = parseDepth(y, n["depth"], f + ".depth");
  switch (v.kind) {
    case ViewKind::Panorama:
      v.panorama.width = y.integer(y.required(n, "width", f + ".width"), f + ".width", 1, kMaxSide);
      v.panorama.height = y.integer(y.required(n, "height", f + ".height"), f + ".height", 1, kMaxSide);
      v.panorama.azimuth_left =
          deg2rad(y.optionalNumber(n, "azimuth_left_deg", f + ".azimuth_left_deg").value_or(180.0));
      if (n["clockwise"]) v.panorama.clockwise = y.boolean(n["clockwise"], f + ".clockwise");
      if (n["elevation"]) v.panorama.elevation = parseElevation(y, n["elevation"], f + ".elevation", v.panorama.height);
      break;
    case ViewKind::StereoStrip: {
      const YAML::Node subs = y.required(n, "sub_images", f + ".sub_images");
      if (!subs.IsSequence() || subs.size() == 0 || subs.size() > 32)
        y.fail(subs, f + ".sub_images", "expected a list of 1 to 32 sub-images");
      for (size_t i = 0; i < subs.size(); ++i) {
        const std::string sf = f + ".sub_images[" + std::to_string(i) + "]";
        v.strip.sub_images.push_back(parseIntrinsics(y, subs[i], sf, {"pan_deg"}));
        v.strip.pans.push_back(deg2rad(y.number(y.required(subs[i], "pan_deg", sf + ".pan_deg"), sf + ".pan_deg")));
      }
      break;
    }
    case ViewKind::Rgbd:
    case ViewKind::Mono:
      v.pinhole = parseIntrinsics(y, y.required(n, "intrinsics", f + ".intrinsics"), f + ".intrinsics");
      break;
    case ViewKind::OmniRaw: {
      v.omni.width = y.integer(y.required(n, "width", f + ".width"), f + ".width", 1, kMaxSide);
      v.omni.height = y.integer(y.required(n, "height", f + ".height"), f + ".height", 1, kMaxSide);
      auto c = y.numbers(y.required(n, "centre_px", f + ".centre_px"), f + ".centre_px", 2, 2);
      v.omni.cx = c[0];
      v.omni.cy = c[1];
      v.omni.r_inner = y.number(y.required(n, "r_inner_px", f + ".r_inner_px"), f + ".r_inner_px");
      v.omni.r_outer = y.number(y.required(n, "r_outer_px", f + ".r_outer_px"), f + ".r_outer_px");
      if (n["elevation"]) v.omni.elevation = parseElevation(y, n["elevation"], f + ".elevation", 0);
      break;
    }
  }
  const std::string problem = v.check();
  if (!problem.empty()) y.fail(n, f, problem);
  return v;
}

}  // namespace

namespace {

Dataset parseYaml(const std::string& text, const std::filesystem::path& file) {
  const YamlCtx y{file};
  const YAML::Node root = y.parse(text);
  if (!root.IsMap()) throw DatasetError(file, 1, "", "expected a YAML mapping at the top level");
  y.onlyKeys(root, {"format", "format_version", "name", "description", "imu_convention", "layout", "sonar", "views"},
             "");
  Dataset ds;
  ds.format = "native";
  const std::string fmt = y.text(y.required(root, "format", "format"), "format");
  if (fmt != "hominglab-dataset") y.fail(root["format"], "format", "expected 'hominglab-dataset', got '" + fmt + "'");
  ds.format_version = y.integer(y.required(root, "format_version", "format_version"), "format_version", 1, 1000);
  if (ds.format_version > kNativeFormatVersion)
    y.fail(root["format_version"], "format_version",
           "version " + std::to_string(ds.format_version) + " is newer than this program reads (" +
               std::to_string(kNativeFormatVersion) + "); update HomingLab");
  ds.name = y.text(y.required(root, "name", "name"), "name");
  if (root["description"]) ds.description = y.text(root["description"], "description");
  if (root["imu_convention"]) {
    ds.imu_convention = y.text(root["imu_convention"], "imu_convention");
    if (ds.imu_convention != kImuConventionRyRx)
      y.fail(root["imu_convention"], "imu_convention", "only 'ry-rx' (p_level = Ry(pitch) Rx(roll) p) is supported");
  }
  if (const YAML::Node l = root["layout"]; l && !l.IsNull()) {
    const std::string type = y.text(y.required(l, "type", "layout.type"), "layout.type");
    y.onlyKeys(l,
               type == "grid" ? std::vector<std::string>{"type", "origin_m", "spacing_m", "size"}
                              : std::vector<std::string>{"type"},
               "layout");
    if (type == "grid") {
      GridLayout g;
      auto o = y.numbers(y.required(l, "origin_m", "layout.origin_m"), "layout.origin_m", 2, 2);
      auto s = y.numbers(y.required(l, "spacing_m", "layout.spacing_m"), "layout.spacing_m", 2, 2);
      const YAML::Node sz = y.required(l, "size", "layout.size");
      if (!sz.IsSequence() || sz.size() != 2) y.fail(sz, "layout.size", "expected [nx, ny]");
      g.origin = {o[0], o[1]};
      g.spacing = {s[0], s[1]};
      g.nx = y.integer(sz[0], "layout.size[0]", 1, 100000);
      g.ny = y.integer(sz[1], "layout.size[1]", 1, 100000);
      if (!(s[0] > 0) || !(s[1] > 0)) y.fail(l["spacing_m"], "layout.spacing_m", "spacing must be positive");
      if (const std::string p = gridSizeProblem({g.nx, g.ny}); !p.empty()) y.fail(sz, "layout.size", p);
      ds.grid = g;
    } else if (type != "route" && type != "poses") {
      y.fail(l["type"], "layout.type", "expected grid, route or poses, got '" + type + "'");
    }
  }
  if (const YAML::Node s = root["sonar"]; s && !s.IsNull()) {
    y.onlyKeys(s, {"angles_deg", "half_beam_deg", "max_range_m"}, "sonar");
    auto a = y.numbers(y.required(s, "angles_deg", "sonar.angles_deg"), "sonar.angles_deg", kSonarCount, kSonarCount);
    for (int k = 0; k < kSonarCount; ++k) ds.sonar.angles[static_cast<size_t>(k)] = deg2rad(a[static_cast<size_t>(k)]);
    ds.sonar.half_beam = deg2rad(y.optionalNumber(s, "half_beam_deg", "sonar.half_beam_deg").value_or(15.0));
    ds.sonar.max_range = y.optionalNumber(s, "max_range_m", "sonar.max_range_m").value_or(5.0);
    if (!(ds.sonar.half_beam > 0) || !(ds.sonar.max_range > 0))
      y.fail(s, "sonar", "half beam and max range must be positive");
  }
  const YAML::Node views = y.required(root, "views", "views");
  if (!views.IsSequence() || views.size() == 0) y.fail(views, "views", "expected a list of at least one view");
  std::set<std::string> names;
  for (size_t i = 0; i < views.size(); ++i) {
    ViewSpec v = parseView(y, views[i], "views[" + std::to_string(i) + "]");
    if (!names.insert(v.name).second)
      y.fail(views[i], "views[" + std::to_string(i) + "].name", "view name '" + v.name + "' appears twice");
    ds.views.push_back(std::move(v));
  }
  return ds;
}

}  // namespace

// yaml-cpp throws its own exceptions for some shapes (a key looked up in a scalar, e.g.
// "mount: 5"); they become DatasetError like every other problem (found by fuzzing).
Dataset parseNativeYaml(const std::string& text, const std::filesystem::path& file) {
  try {
    return parseYaml(text, file);
  } catch (const YAML::Exception& e) {
    throw DatasetError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "unexpected YAML structure: " + e.msg);
  }
}

namespace {

std::string list(const std::vector<double>& v, double scale = 1.0) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + formatNumber(v[i] * scale);
  return s + "]";
}

std::string degreeList(const std::vector<double>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + formatDegrees(v[i]);
  return s + "]";
}

void writeIntrinsics(std::ostringstream& o, const PinholeIntrinsics& k) {
  o << "width: " << k.width << ", height: " << k.height << ", fx: " << formatNumber(k.fx)
    << ", fy: " << formatNumber(k.fy) << ", cx: " << formatNumber(k.cx) << ", cy: " << formatNumber(k.cy);
}

// `rows` > 0: a panorama, whose degree-1 models are written as linear (top and bottom edge).
void writeElevation(std::ostringstream& o, const ElevationModel& e, int rows) {
  if (!e.defined()) {
    o << "    elevation: {model: none}\n";
    return;
  }
  if (rows > 0 && e.coeffs.size() == 2) {
    o << "    elevation: {model: linear, top_deg: " << formatDegrees(e(-0.5))
      << ", bottom_deg: " << formatDegrees(e(rows - 0.5)) << "}\n";
    return;
  }
  std::string c = "[";
  for (size_t i = 0; i < e.coeffs.size(); ++i) c += (i ? ", " : "") + formatSignificant(rad2deg(e.coeffs[i]), 12);
  o << "    elevation: {model: polynomial, coefficients_deg: " << c << "]}\n";
}

}  // namespace

std::string nativeYaml(const Dataset& ds) {
  std::ostringstream o;
  o << "# HomingLab native dataset (see datasets/README.md in the HomingLab sources).\n";
  o << "format: hominglab-dataset\n";
  o << "format_version: " << kNativeFormatVersion << "\n";
  o << "name: " << YAML::Dump(YAML::Node(ds.name)) << "\n";
  if (!ds.description.empty()) o << "description: " << YAML::Dump(YAML::Node(ds.description)) << "\n";
  o << "imu_convention: " << ds.imu_convention << "\n";
  if (ds.grid) {
    const auto& g = *ds.grid;
    o << "layout:\n  type: grid\n  origin_m: [" << formatNumber(g.origin.x()) << ", " << formatNumber(g.origin.y())
      << "]\n  spacing_m: [" << formatNumber(g.spacing.x()) << ", " << formatNumber(g.spacing.y()) << "]\n  size: ["
      << g.nx << ", " << g.ny << "]\n";
  }
  o << "sonar:\n  angles_deg: " << degreeList({ds.sonar.angles.begin(), ds.sonar.angles.end()})
    << "\n  half_beam_deg: " << formatDegrees(ds.sonar.half_beam)
    << "\n  max_range_m: " << formatNumber(ds.sonar.max_range) << "\n";
  o << "views:\n";
  for (const auto& v : ds.views) {
    o << "  - name: " << v.name << "\n    kind: " << toString(v.kind) << "\n";
    o << "    mount: {position_m: " << list({v.mount.position.x(), v.mount.position.y(), v.mount.position.z()})
      << ", pan_deg: " << formatDegrees(v.mount.pan) << ", tilt_deg: " << formatDegrees(v.mount.tilt) << "}\n";
    switch (v.depth.kind) {
      case DepthEncoding::Kind::None: o << "    depth: {encoding: none}\n"; break;
      case DepthEncoding::Kind::Depth16:
        o << "    depth: {encoding: depth16, scale_m: " << formatNumber(v.depth.scale) << "}\n";
        break;
      case DepthEncoding::Kind::Disparity16:
        o << "    depth: {encoding: disparity16, scale_px: " << formatNumber(v.depth.scale)
          << ", baseline_m: " << formatNumber(v.depth.baseline) << ", focal_px: " << formatNumber(v.depth.focal)
          << "}\n";
        break;
    }
    switch (v.kind) {
      case ViewKind::Panorama:
        o << "    width: " << v.panorama.width << "\n    height: " << v.panorama.height
          << "\n    azimuth_left_deg: " << formatDegrees(v.panorama.azimuth_left)
          << "\n    clockwise: " << (v.panorama.clockwise ? "true" : "false") << "\n";
        writeElevation(o, v.panorama.elevation, v.panorama.height);
        break;
      case ViewKind::StereoStrip:
        o << "    sub_images:\n";
        for (size_t i = 0; i < v.strip.sub_images.size(); ++i) {
          o << "      - {pan_deg: " << formatDegrees(v.strip.pans[i]) << ", ";
          writeIntrinsics(o, v.strip.sub_images[i]);
          o << "}\n";
        }
        break;
      case ViewKind::Rgbd:
      case ViewKind::Mono:
        o << "    intrinsics: {";
        writeIntrinsics(o, v.pinhole);
        o << "}\n";
        break;
      case ViewKind::OmniRaw:
        o << "    width: " << v.omni.width << "\n    height: " << v.omni.height << "\n    centre_px: ["
          << formatNumber(v.omni.cx) << ", " << formatNumber(v.omni.cy)
          << "]\n    r_inner_px: " << formatNumber(v.omni.r_inner)
          << "\n    r_outer_px: " << formatNumber(v.omni.r_outer) << "\n";
        writeElevation(o, v.omni.elevation, 0);
        break;
    }
  }
  return o.str();
}

}  // namespace hl
