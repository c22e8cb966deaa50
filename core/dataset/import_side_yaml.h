#pragma once
// Side files: small YAML files an importer reads beside a recording for the facts the
// recording itself does not store (grid spacing, intrinsics, depth scale, file patterns).
// Plain YAML or OpenCV FileStorage YAML both work. The keys are documented per importer.
//
//   hl::YamlCtx y{dir / "panstack.yaml"};
//   YAML::Node root = hl::readSideYaml(y);
//   hl::PinholeIntrinsics k = hl::sideIntrinsics(y, root["intrinsics"], "intrinsics", true);

#include <Eigen/Core>

#include "util/errors.h"
#include "dataset/view_spec.h"
#include "util/yaml_util.h"

namespace hl {

// Reads and parses y.file; the top level must be a mapping. Throws DatasetError.
YAML::Node readSideYaml(const YamlCtx& y);

// {fx, fy, cx, cy} and, when `need_size`, {width, height}.
PinholeIntrinsics sideIntrinsics(const YamlCtx& y, const YAML::Node& n, const std::string& field, bool need_size);
// {depth_scale_m} or {disparity: {scale_px, baseline_m, focal_px}} spelled as in dataset.yaml:
// {encoding: depth16, scale_m} / {encoding: disparity16, scale_px, baseline_m, focal_px}.
DepthEncoding sideDepth(const YamlCtx& y, const YAML::Node& n, const std::string& field);
// A positive number of metres, or [dx, dy].
Eigen::Vector2d sideSpacing(const YamlCtx& y, const YAML::Node& n, const std::string& field);
double positive(const YamlCtx& y, const YAML::Node& n, const std::string& field);

// yaml-cpp throws its own exceptions for some shapes of input (a key looked up in a scalar,
// the type of a missing key's node); the importers' parsing runs inside this, which turns
// them into DatasetError naming the file and line (found by fuzzing).
template <class F>
auto catchYaml(const YamlCtx& y, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const YAML::Exception& e) {
    throw DatasetError(y.file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                       std::string("unexpected YAML structure: ") + e.msg);
  }
}

}  // namespace hl
