// Option presets: resources/presets/table-4.1.yaml and the loader's errors.
#include <gtest/gtest.h>

#include <algorithm>

#include "homing/preset.h"
#include "homing/preset_fields.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

const char* kHeader = "format: hominglab-preset\nversion: 1\n";

TEST(Preset, Table41SetsFangLyonsValues) {
  const auto file = test::sourceRoot() / "resources/presets/table-4.1.yaml";
  const HomingOptions o = loadPreset(file);
  for (const HsvOptions* h : {&o.hsv, &o.rhsv.hsv}) {
    EXPECT_DOUBLE_EQ(rad2deg(h->tol), 15.0);
    EXPECT_DOUBLE_EQ(h->dtol, 0.25);
    EXPECT_DOUBLE_EQ(h->g_a, 0.9);
    EXPECT_DOUBLE_EQ(h->g_d, 0.9);
  }
  EXPECT_DOUBLE_EQ(o.rhsv.g_c, 0.5);
  EXPECT_DOUBLE_EQ(o.rhsv.near_start, 1.5);
  EXPECT_DOUBLE_EQ(o.rhsv.sonar.d0, 1.5);
  EXPECT_EQ(o.check(), "");
}

TEST(Preset, SetsOnlyWhatItNamesAndConvertsUnits) {
  HomingOptions o;
  o.hsv.g_a = 0.5;
  applyPresetText(std::string(kHeader) +
                      "rhsv:\n  tilt_model: paper-eq6\n  sonar_min_valley_width_deg: 60\n"
                      "predsearch:\n  cost: absolute\n  delta_m: 0.3\ngradient:\n  kernel_k_deg: 4\n"
                      "rigid:\n  level: false\n  seed: 7\n",
                  "inline.yaml", o);
  EXPECT_DOUBLE_EQ(o.hsv.g_a, 0.5);  // untouched
  EXPECT_EQ(o.rhsv.tilt_model, TiltModel::PaperEq6);
  EXPECT_NEAR(rad2deg(o.rhsv.sonar.min_valley_width), 60.0, 1e-12);
  EXPECT_EQ(o.predsearch.cost, PredSearchCost::Absolute);
  EXPECT_DOUBLE_EQ(o.predsearch.delta, 0.3);
  EXPECT_NEAR(rad2deg(o.gradient.kernel_k), 4.0, 1e-12);
  EXPECT_FALSE(o.rigid.level);
  EXPECT_EQ(o.rigid.ransac.seed, 7u);
}

// The error must name the file, the line and the field.
void expectError(const std::string& body, int line, const std::string& field, const std::string& message) {
  HomingOptions o;
  const HomingOptions before = o;
  try {
    applyPresetText(body, "p.yaml", o);
    FAIL() << "accepted: " << body;
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.file(), "p.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(e.message().find(message), std::string::npos) << e.what();
  }
  EXPECT_DOUBLE_EQ(o.hsv.g_a, before.hsv.g_a);  // all or nothing
  EXPECT_EQ(o.rhsv.tilt_model, before.rhsv.tilt_model);
}

TEST(Preset, ErrorsNameFileLineAndField) {
  expectError(std::string(kHeader) + "hsv:\n  g_a: 0.8\n  gain: 1\n", 5, "hsv.gain", "unknown option");
  expectError(std::string(kHeader) + "hsv:\n  tol_deg: fifteen\n", 4, "hsv.tol_deg", "expected a finite number");
  expectError(std::string(kHeader) + "rhsv:\n  g_c: 1.5\n", 3, "rhsv", "g_c must be in (0, 1]");
  expectError(std::string(kHeader) + "rhsv:\n  tilt_model: tilted\n", 4, "rhsv.tilt_model", "level, paper-eq6");
  expectError(std::string(kHeader) + "sonar-only:\n  x: 1\n", 3, "sonar-only", "unknown section");
  expectError("format: something-else\nversion: 1\n", 1, "format", "hominglab-preset");
  expectError("format: hominglab-preset\nversion: 2\n", 2, "version", "unsupported version 2");
  expectError("version: 1\n", 1, "format", "missing");
  expectError(std::string(kHeader) + "hsv: [1, 2]\n", 3, "hsv", "expected a mapping");
  expectError(std::string(kHeader) + "hsv:\n  g_a: 0.9\n   bad indent: [\n", 5, "", "");
}

TEST(Preset, MissingFileIsADatasetError) { EXPECT_THROW(loadPreset("/nonexistent/preset.yaml"), DatasetError); }

TEST(Preset, KeysCoverEveryMethod) {
  const auto keys = presetKeys();
  for (const char* k : {"hsv.g_a", "rhsv.g_c", "rhsv.tilt_model", "argyros.max_pairs", "goedeme-ransac.iterations",
                        "goedeme-ekf.bearing_sigma_deg", "alv.min_matches", "predsearch.cost", "gradient.kernel_k_deg",
                        "rigid.gate", "rigid.noise_sigma_m", "rigid.min_separation_m", "hsv.ransac_min_separation_m"})
    EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
  // rigid never read HSV's inlier thresholds: no longer options, still accepted in old files.
  for (const char* k : {"rigid.threshold_m", "rigid.threshold_per_m"}) {
    EXPECT_EQ(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
    EXPECT_TRUE(isRetiredPresetKey(k));
  }
}

TEST(Preset, OldFilesWithRetiredKeysStillLoad) {
  HomingOptions o;
  applyPresetText(
      "format: hominglab-preset\nversion: 1\nrigid:\n  threshold_m: 0.2\n  threshold_per_m: 0.05\n"
      "  gate: 6.5\n",
      "old.yaml", o);
  EXPECT_EQ(o.rigid.gate, 6.5);
  EXPECT_EQ(presetText(o, "", ""), [] {
    HomingOptions d;
    d.rigid.gate = 6.5;
    return presetText(d, "", "");
  }());  // the retired values went nowhere
  EXPECT_THROW(applyPresetText("format: hominglab-preset\nversion: 1\nrigid:\n  threshold_m: [1]\n", "old.yaml", o),
               DatasetError);
}

}  // namespace
}  // namespace hl

namespace hl {
namespace {

TEST(Preset, BuiltinByNameEqualsTheFile) {
  ASSERT_TRUE(builtinPresets().count("table-4.1"));
  HomingOptions by_name;
  by_name.hsv.tol = 0.1;  // the preset must set it back
  by_name.rhsv.g_c = 0.1;
  applyNamedPreset("table-4.1", by_name);
  const HomingOptions from_file = loadPreset(test::sourceRoot() / "resources/presets/table-4.1.yaml");
  EXPECT_DOUBLE_EQ(by_name.rhsv.g_c, from_file.rhsv.g_c);
  EXPECT_DOUBLE_EQ(by_name.hsv.tol, from_file.hsv.tol);
}

// table-4.1-printed: Table 4.1 with Algorithm 1's printed stop rule, the rest the same.
TEST(Preset, PrintedStopRuleVariant) {
  HomingOptions table, printed;
  applyNamedPreset("table-4.1", table);
  applyNamedPreset("table-4.1-printed", printed);
  EXPECT_EQ(table.hsv.stop_rule, StopRule::BothWithin);
  EXPECT_EQ(table.rhsv.hsv.stop_rule, StopRule::BothWithin);
  EXPECT_EQ(printed.hsv.stop_rule, StopRule::Paper);
  EXPECT_EQ(printed.rhsv.hsv.stop_rule, StopRule::Paper);
  printed.hsv.stop_rule = printed.rhsv.hsv.stop_rule = StopRule::BothWithin;
  EXPECT_EQ(presetText(printed, "x", ""), presetText(table, "x", ""));
}

TEST(Preset, UnknownNameListsTheBuiltins) {
  HomingOptions o;
  try {
    applyNamedPreset("table-9.9", o);
    FAIL() << "no error";
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("table-4.1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hl
