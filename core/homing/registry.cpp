#include "homing/registry.h"

#include <set>
#include <stdexcept>

#include "homing/goedeme_ekf.h"

namespace hl {

namespace {

template <typename M, typename O>
std::function<std::unique_ptr<HomingMethod>(const HomingOptions&)> factory(O HomingOptions::*section) {
  return [section](const HomingOptions& o) { return std::make_unique<M>(o.*section); };
}

template <typename O>
std::function<std::string(const HomingOptions&)> checker(O HomingOptions::*section) {
  return [section](const HomingOptions& o) { return (o.*section).check(); };
}

MethodInfo gradient(const char* name, GradientWeighting w, const char* weighting) {
  return {name,
          std::string("Schroeter & Newman 2008, section 3 (gradient, ") + weighting + ")",
          std::string("gradient of the bearing-difference error, ") + weighting,
          "gradient",
          MotionKind::BearingOnly,
          checker(&HomingOptions::gradient),
          [w](const HomingOptions& o) {
            GradientOptions g = o.gradient;
            g.weighting = w;
            return std::make_unique<GradientMethod>(g);
          }};
}

std::vector<MethodInfo> buildTable() {
  using O = HomingOptions;
  return {
      {"hsv", "Fang & Lyons 2018, section 3.1, Algorithm 1",
       "stereo matches with depth on 5-image strips: heading change and distance from the matched points", "hsv",
       MotionKind::StereoStep, checker(&O::hsv), factory<HsvMethod>(&O::hsv)},
      {"rhsv", "Fang & Lyons 2018, sections 3.2-3.3, Algorithm 2",
       "robust HSV: IMU tilt compensation (eq. 6), near-feature filter (eq. 8), sonar valley choice (eq. 10)", "rhsv",
       MotionKind::StereoSonar, checker(&O::rhsv), factory<RhsvMethod>(&O::rhsv)},
      {"argyros", "Goedemé et al. 2005, section III (after Argyros et al.)",
       "structureless omnidirectional homing from the angular sizes of matched feature pairs", "argyros",
       MotionKind::BearingOnly, checker(&O::argyros), factory<ArgyrosMethod>(&O::argyros)},
      {"goedeme-ransac", "Goedemé et al. 2005, section IV-A",
       "structure-based initial vector: 2-correspondence RANSAC over bearings and elevations", "goedeme-ransac",
       MotionKind::BearingOnly, checker(&O::goedeme_ransac), factory<GoedemeRansacMethod>(&O::goedeme_ransac)},
      {"goedeme-ekf", "Goedemé et al. 2005, section IV-B",
       "local-map and goal EKFs over KLT-tracked bearings while driving", "goedeme-ekf", MotionKind::Structure,
       checker(&O::goedeme_ekf), factory<GoedemeEkfMethod>(&O::goedeme_ekf)},
      {"alv", "Schroeter & Newman 2008, section 2 (Online-ALV)",
       "average landmark vector from compass-aligned bearings", "alv", MotionKind::BearingOnly, checker(&O::alv),
       factory<AlvMethod>(&O::alv)},
      {"predsearch", "Schroeter & Newman 2008, section 2 (PredSearchEDA)",
       "searches the movement whose predicted bearings best match the home's", "predsearch", MotionKind::BearingOnly,
       checker(&O::predsearch), factory<PredSearchMethod>(&O::predsearch)},
      gradient("grad-aw", GradientWeighting::AngleWeighting, "angle weighting"),
      gradient("grad-nw", GradientWeighting::NoWeighting, "no weighting"),
      gradient("grad-kw", GradientWeighting::KernelWeighting, "kernel weighting"),
      {"rigid", "HomingLab baseline, not from the papers (docs/algorithms.md section 6)",
       "planar rigid motion of the matched 3D points, levelled (RANSAC, then a noise-weighted fit): metric vector and "
       "heading",
       "rigid", MotionKind::Metric, checker(&O::rigid), factory<RigidMethod>(&O::rigid)},
      {"ridf", "Zeil, Hofmann & Chahl 2003 (rotational image difference function)",
       "visual compass: the turn of the home panorama that minimises the image difference (heading change only)",
       "ridf", MotionKind::HeadingOnly, checker(&O::ridf), factory<RidfMethod>(&O::ridf), true},
      {"did", "Zeil, Hofmann & Chahl 2003 (descent in image distances)",
       "whole-image: gradient of the image distance to home, measured at grid neighbours or test steps", "did",
       MotionKind::BearingOnly, checker(&O::did), factory<DidMethod>(&O::did), true, true},
      {"mfdid", "Möller & Vardy 2006 (matched-filter descent in image distances)",
       "whole-image: gradient of the image distance predicted by matched filters, after compass or RIDF alignment",
       "mfdid", MotionKind::BearingOnly, checker(&O::mfdid), factory<MfdidMethod>(&O::mfdid), true},
      {"warping", "Franz, Schölkopf, Mallot & Bülthoff 1998 (1D warping)",
       "whole-image: the horizon ring predicted for every travel direction, turn and distance ratio (equal distances)",
       "warping", MotionKind::BearingOnly, checker(&O::warping), factory<WarpingMethod>(&O::warping), true},
      {"minwarping", "Möller, Krzykawski & Gerstmayr 2010 (MinWarping)",
       "whole-image: searches travel direction and compass turn; each home column takes its best allowed match",
       "minwarping", MotionKind::BearingOnly, checker(&O::minwarping), factory<MinWarpingMethod>(&O::minwarping), true},
  };
}

}  // namespace

const char* motionKindName(MotionKind kind) {
  switch (kind) {
    case MotionKind::StereoStep: return "stereo-step";
    case MotionKind::StereoSonar: return "stereo-sonar";
    case MotionKind::Metric: return "metric";
    case MotionKind::BearingOnly: return "bearing-only";
    case MotionKind::Structure: return "structure";
    case MotionKind::HeadingOnly: return "heading-only";
  }
  return "?";
}

const std::vector<MethodInfo>& methodTable() {
  static const std::vector<MethodInfo> table = buildTable();
  return table;
}

std::vector<std::string> methodNames() {
  std::vector<std::string> names;
  for (const auto& m : methodTable()) names.push_back(m.name);
  return names;
}

std::vector<std::string> drivableMethodNames() {
  std::vector<std::string> names;
  for (const auto& m : methodTable())
    if (m.motion != MotionKind::HeadingOnly) names.push_back(m.name);
  return names;
}

std::string methodNamesText() {
  std::string s;
  for (const auto& m : methodTable()) s += (s.empty() ? "" : ", ") + m.name;
  return s;
}

bool needsTestViews(const std::vector<std::string>& methods) {
  for (const auto& m : methods)
    if (methodInfo(m).test_views) return true;
  return false;
}

const MethodInfo& methodInfo(const std::string& name) {
  for (const auto& m : methodTable())
    if (m.name == name) return m;
  throw std::invalid_argument("unknown homing method '" + name + "'; known: " + methodNamesText());
}

std::string checkMethodOptions(const std::string& name, const HomingOptions& o) {
  for (const auto& m : methodTable())
    if (m.name == name) return m.check(o);
  return "unknown homing method '" + name + "'; known: " + methodNamesText();
}

std::string HomingOptions::check() const {
  std::string all;
  std::set<std::string> seen;  // the gradient methods share one section: report it once
  for (const auto& m : methodTable()) {
    if (!seen.insert(m.options).second) continue;
    const std::string e = m.check(*this);
    if (!e.empty()) all += (all.empty() ? "" : "; ") + m.name + ": " + e;
  }
  return all;
}

std::unique_ptr<HomingMethod> makeMethod(const std::string& name, const HomingOptions& o) {
  const MethodInfo& m = methodInfo(name);
  if (const std::string e = m.check(o); !e.empty()) throw std::invalid_argument(name + ": " + e);
  return m.make(o);
}

std::string methodTableMarkdown() {
  std::string s =
      "# Homing methods\n\n"
      "Generated by `hominglab-cli methods --markdown` from the method table (core/homing/registry.cpp);\n"
      "a test keeps this file equal to it. What each method computes: [algorithms.md](algorithms.md);\n"
      "how playback drives each motion kind: [playback.md](playback.md); full citations:\n"
      "[PAPERS.md](PAPERS.md).\n\n"
      "| method | source | summary | options section | playback motion |\n"
      "|---|---|---|---|---|\n";
  for (const auto& m : methodTable())
    s += "| `" + m.name + "` | " + m.citation + " | " + m.summary + " | `" + m.options + "` | " +
         motionKindName(m.motion) + " |\n";
  return s;
}

}  // namespace hl
