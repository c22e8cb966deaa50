#include "dataset/import_side_yaml.h"

#include <cmath>

#include "dataset/import_opencv_yaml.h"
#include "dataset/import_text.h"
#include "util/errors.h"

namespace hl {

YAML::Node readSideYaml(const YamlCtx& y) {
  const YAML::Node root = parseOpenCvYaml(readTextFile(y.file), y);
  if (!root.IsMap()) throw DatasetError(y.file, 1, "", "expected a YAML mapping at the top level");
  return root;
}

double positive(const YamlCtx& y, const YAML::Node& n, const std::string& field) {
  if (!n.IsDefined()) y.fail(n, field, "required field is missing");
  const double v = y.number(n, field);
  if (!(v > 0)) y.fail(n, field, "must be positive, got " + n.Scalar());
  return v;
}

PinholeIntrinsics sideIntrinsics(const YamlCtx& y, const YAML::Node& n, const std::string& f, bool need_size) {
  if (!n.IsDefined() || !n.IsMap())
    y.fail(n, f, "expected a mapping {fx, fy, cx, cy" + std::string(need_size ? ", width, height}" : "}"));
  y.onlyKeys(n, {"fx", "fy", "cx", "cy", "width", "height"}, f);
  PinholeIntrinsics k;
  k.fx = positive(y, y.required(n, "fx", f + ".fx"), f + ".fx");
  k.fy = y.number(y.required(n, "fy", f + ".fy"), f + ".fy");  // negative: image rows run upwards
  if (k.fy == 0) y.fail(n["fy"], f + ".fy", "must not be 0 (negative when image rows run upwards)");
  k.cx = y.number(y.required(n, "cx", f + ".cx"), f + ".cx");
  k.cy = y.number(y.required(n, "cy", f + ".cy"), f + ".cy");
  if (need_size || n["width"] || n["height"]) {
    k.width = y.integer(y.required(n, "width", f + ".width"), f + ".width", 1, 16384);
    k.height = y.integer(y.required(n, "height", f + ".height"), f + ".height", 1, 16384);
  }
  return k;
}

DepthEncoding sideDepth(const YamlCtx& y, const YAML::Node& n, const std::string& f) {
  if (!n.IsDefined() || !n.IsMap()) y.fail(n, f, "expected a mapping {encoding, ...}");
  DepthEncoding d;
  const std::string enc = y.text(y.required(n, "encoding", f + ".encoding"), f + ".encoding");
  if (enc == "depth16") {
    y.onlyKeys(n, {"encoding", "scale_m"}, f);
    d.kind = DepthEncoding::Kind::Depth16;
    d.scale = positive(y, y.required(n, "scale_m", f + ".scale_m"), f + ".scale_m");
  } else if (enc == "disparity16") {
    y.onlyKeys(n, {"encoding", "scale_px", "baseline_m", "focal_px"}, f);
    d.kind = DepthEncoding::Kind::Disparity16;
    d.scale = positive(y, y.required(n, "scale_px", f + ".scale_px"), f + ".scale_px");
    d.baseline = positive(y, y.required(n, "baseline_m", f + ".baseline_m"), f + ".baseline_m");
    d.focal = positive(y, y.required(n, "focal_px", f + ".focal_px"), f + ".focal_px");
  } else {
    y.fail(n["encoding"], f + ".encoding", "expected depth16 or disparity16, got '" + enc + "'");
  }
  return d;
}

Eigen::Vector2d sideSpacing(const YamlCtx& y, const YAML::Node& n, const std::string& f) {
  if (!n.IsDefined()) y.fail(n, f, "required field is missing");
  if (n.IsSequence()) {
    const auto v = y.numbers(n, f, 2, 2);
    if (!(v[0] > 0) || !(v[1] > 0)) y.fail(n, f, "spacing must be positive");
    return {v[0], v[1]};
  }
  const double s = positive(y, n, f);
  return {s, s};
}

}  // namespace hl
