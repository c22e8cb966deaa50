#pragma once
// The method table: every homing method by name, with its paper, summary, options section,
// how playback drives it, and its factory. The CLI and GUI help, docs/methods.md
// (`hominglab-cli methods --markdown`) and playback all read it; adding a method is one entry
// here (CONTRIBUTING.md).
//
//   for (const hl::MethodInfo& m : hl::methodTable()) { auto method = m.make(options); ... }
//   auto rhsv = hl::makeMethod("rhsv", options);   // throws std::invalid_argument if the
//                                                  // name is unknown or its options are invalid

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "homing/homing_method.h"
#include "homing/homing_options.h"

namespace hl {

// How playback (core/playback) turns a method's vector into motion.
enum class MotionKind {
  StereoStep,   // turn by the heading, drive the estimated distance, stop rule (Fang & Lyons Algorithm 1)
  StereoSonar,  // the same in short sonar-checked steps along a free valley (Algorithm 2)
  Metric,       // turn and drive the metric vector; stop when it is shorter than hsv.dtol
  BearingOnly,  // direction only: drive a step that halves when the direction turns back
  Structure,    // tracked EKF (Goedemé et al.): stop at a share of the first distance estimate
  HeadingOnly,  // a visual compass: no direction, so it cannot drive (playback refuses it)
};
const char* motionKindName(MotionKind kind);  // "stereo-step", "stereo-sonar", "metric", ...

struct MethodInfo {
  std::string name;      // as in presets, --method and run.json
  std::string citation;  // author year and section (docs/PAPERS.md), or "HomingLab baseline"
  std::string summary;   // one line
  std::string options;   // the preset section holding its options ("hsv", "gradient", ...)
  MotionKind motion;
  std::function<std::string(const HomingOptions&)> check;  // "" if its options are valid
  std::function<std::unique_ptr<HomingMethod>(const HomingOptions&)> make;
  bool whole_image = false;  // compares the panoramas themselves (core/holistic), not matches
  bool test_views = false;   // needs HomingInput::test_views: views a short step away (did)
};

// In the order tables and help list them.
const std::vector<MethodInfo>& methodTable();
// The entry of `name`; throws std::invalid_argument naming every known method.
const MethodInfo& methodInfo(const std::string& name);
// Whether any of the methods needs views a short step away (MethodInfo::test_views: did).
bool needsTestViews(const std::vector<std::string>& methods);

// "hsv", "rhsv", "argyros", "goedeme-ransac", "goedeme-ekf", "alv", "predsearch",
// "grad-aw", "grad-nw", "grad-kw", "rigid".
std::vector<std::string> methodNames();
// The methods playback can drive (all but the heading-only visual compass).
std::vector<std::string> drivableMethodNames();
std::string methodNamesText();  // "hsv, rhsv, ..." for help texts and errors

std::unique_ptr<HomingMethod> makeMethod(const std::string& name, const HomingOptions& options = {});

// check() of the options `name` uses ("" if valid; the unknown-name message otherwise).
std::string checkMethodOptions(const std::string& name, const HomingOptions& options);

// The table as Markdown (docs/methods.md is this output; a test keeps them equal).
std::string methodTableMarkdown();

}  // namespace hl
