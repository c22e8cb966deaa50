// The typed preset field table: coverage, text round trips of single fields and whole
// presets, and errors that name the field.
#include <gtest/gtest.h>

#include <set>

#include "homing/preset.h"
#include "homing/preset_fields.h"
#include "testing.h"
#include "util/errors.h"

namespace hl {
namespace {

HomingOptions table41() {
  HomingOptions o;
  applyNamedPreset("table-4.1", o);
  return o;
}

// A different value of the same type (degrees: a decimal number of degrees, as a form sets).
OptionValue perturbed(const PresetField& f, const OptionValue& v, int k) {
  switch (f.kind) {
    case OptionKind::Number:
    case OptionKind::Metres: {
      const double x = std::get<double>(v) * 1.37 + 0.013 * (k + 1);
      return x <= f.hi ? x : 0.5 * (f.lo + f.hi);  // a share in [0, 0.95] stays inside
    }
    case OptionKind::Degrees: return deg2rad(12.345 + 0.1 * k);
    case OptionKind::Integer: return std::get<long long>(v) + 1 + k % 3;
    case OptionKind::Flag: return !std::get<bool>(v);
    case OptionKind::Choice: {
      const auto& c = f.choices;
      const auto it = std::find(c.begin(), c.end(), std::get<std::string>(v));
      return c[static_cast<size_t>((it - c.begin() + 1)) % c.size()];
    }
    case OptionKind::Text: ADD_FAILURE() << f.name() << ": presets have no text fields"; break;
  }
  return v;
}

TEST(PresetFields, CoverEveryPresetKeyInOrder) {
  const auto keys = presetKeys();
  const auto& fields = presetFields();
  ASSERT_EQ(fields.size(), keys.size());
  std::set<std::string> names;
  for (size_t i = 0; i < fields.size(); ++i) {
    EXPECT_EQ(fields[i].name(), keys[i]);
    EXPECT_TRUE(names.insert(fields[i].name()).second) << "duplicate " << fields[i].name();
    EXPECT_EQ(&presetField(keys[i]), &fields[i]);
  }
  // The file convention: _deg keys are degrees, _m keys metres (not "_per_m" rates).
  for (const auto& f : fields) {
    const bool deg = f.key.size() > 4 && f.key.substr(f.key.size() - 4) == "_deg";
    const bool m =
        f.key.size() > 2 && f.key.substr(f.key.size() - 2) == "_m" && f.key.find("_per_m") == std::string::npos;
    EXPECT_EQ(f.kind == OptionKind::Degrees, deg) << f.name();
    if (f.kind == OptionKind::Number || f.kind == OptionKind::Metres) {
      EXPECT_EQ(f.kind == OptionKind::Metres, m) << f.name();
    }
    EXPECT_EQ(f.kind == OptionKind::Choice, !f.choices.empty()) << f.name();
  }
  EXPECT_EQ(presetField("rhsv.tol_deg").kind, OptionKind::Degrees);
  EXPECT_EQ(presetField("hsv.dtol_m").kind, OptionKind::Metres);
  EXPECT_EQ(presetField("hsv.ransac_threshold_per_m").kind, OptionKind::Number);
  EXPECT_EQ(presetField("rigid.level").kind, OptionKind::Flag);
  EXPECT_EQ(presetField("argyros.max_pairs").kind, OptionKind::Integer);
  EXPECT_EQ(presetField("predsearch.cost").choices, (std::vector<std::string>{"squared", "absolute"}));
  const std::vector<std::string> sections{"hsv", "rhsv",       "argyros",  "goedeme-ransac", "goedeme-ekf",
                                          "alv", "predsearch", "gradient", "rigid",          "ridf",
                                          "did", "mfdid",      "warping",  "minwarping"};
  EXPECT_EQ(presetSections(), sections);
}

TEST(PresetFields, TypedAccessReachesTheStruct) {
  HomingOptions o;
  presetField("rhsv.g_c").set(o, 0.7);
  EXPECT_DOUBLE_EQ(o.rhsv.g_c, 0.7);
  EXPECT_DOUBLE_EQ(o.hsv.g_a, HsvOptions{}.g_a);  // not the hsv section's
  presetField("rhsv.g_a").set(o, 0.4);
  EXPECT_DOUBLE_EQ(o.rhsv.hsv.g_a, 0.4);
  EXPECT_DOUBLE_EQ(o.hsv.g_a, HsvOptions{}.g_a);
  presetField("goedeme-ekf.seed").set(o, 17LL);
  EXPECT_EQ(o.goedeme_ekf.ransac.seed, 17u);
  EXPECT_EQ(o.goedeme_ransac.seed, GoedemeRansacOptions{}.seed);
  presetField("hsv.aggregate").set(o, std::string("median"));
  EXPECT_EQ(o.hsv.aggregate, Aggregate::Median);
  EXPECT_EQ(std::get<double>(presetField("hsv.tol_deg").get(o)), o.hsv.tol);  // radians
  // Every choice name is one the enum parses, and reads back the same.
  for (const auto& f : presetFields())
    for (const auto& c : f.choices) {
      HomingOptions x;
      ASSERT_NO_THROW(f.set(x, c)) << f.name() << " " << c;
      EXPECT_EQ(std::get<std::string>(f.get(x)), c) << f.name();
    }
}

TEST(PresetFields, TypedSetRejectsWrongValues) {
  HomingOptions o;
  EXPECT_THROW(presetField("hsv.g_a").set(o, 3LL), std::invalid_argument);
  EXPECT_THROW(presetField("hsv.min_matches").set(o, 2.0), std::invalid_argument);
  EXPECT_THROW(presetField("rigid.seed").set(o, -1LL), std::invalid_argument);
  EXPECT_THROW(presetField("hsv.aggregate").set(o, std::string("average")), std::invalid_argument);
  EXPECT_THROW(presetField("hsv.nothing"), std::invalid_argument);
}

TEST(PresetFields, ValueTextRoundTripsEveryField) {
  for (const HomingOptions& base : {HomingOptions{}, table41()}) {
    const auto& fields = presetFields();
    for (size_t i = 0; i < fields.size(); ++i) {
      const PresetField& f = fields[i];
      HomingOptions o = base;
      for (const OptionValue& v : {f.get(base), perturbed(f, f.get(base), static_cast<int>(i))}) {
        f.set(o, v);
        const std::string text = presetValue(o, f.name());
        HomingOptions back;
        setPresetValue(back, f.name(), text);
        EXPECT_EQ(f.get(back), v) << f.name() << " = " << text;
        EXPECT_EQ(presetValue(back, f.name()), text);
      }
    }
  }
  HomingOptions o;
  EXPECT_EQ(presetValue(o, "hsv.tol_deg"), "15");
  EXPECT_EQ(presetValue(o, "hsv.g_a"), "0.9");
  EXPECT_EQ(presetValue(o, "rhsv.near_filter"), "true");
  setPresetValue(o, "hsv.aggregate", "median");
  EXPECT_EQ(presetValue(o, "hsv.aggregate"), "median");
  setPresetValue(o, "gradient.kernel_k_deg", "7.5");
  EXPECT_EQ(o.gradient.kernel_k, deg2rad(7.5));
  EXPECT_THROW(presetValue(o, "hsv.nothing"), std::invalid_argument);
}

void expectSameFields(const HomingOptions& a, const HomingOptions& b) {
  for (const auto& f : presetFields()) EXPECT_EQ(f.get(a), f.get(b)) << f.name();
}

// Valid, and different from the defaults in every kind of field.
HomingOptions tuned() {
  HomingOptions o;
  o.hsv.aggregate = Aggregate::Median;
  o.hsv.tol = deg2rad(12.5);
  o.rhsv.tilt_model = TiltModel::PaperEq6;
  o.rhsv.g_c = 0.7;
  o.rhsv.near_filter = false;
  o.argyros.max_pairs = 5000;
  o.rigid.level = false;
  o.predsearch.search_step = deg2rad(0.7);
  return o;
}

TEST(PresetFields, PresetTextRoundTripsDefaultsAndTable41) {
  // (Table 4.1 restates the defaults, which are the paper's; `tuned` differs from both.)
  for (const HomingOptions& o : {HomingOptions{}, table41(), tuned()}) {
    ASSERT_EQ(o.check(), "");
    const std::string text = presetText(o, "round \"trip\"", "every field: \\ and \"quotes\"");
    HomingOptions back;
    back.hsv.g_a = 0.1;  // every field is written, so the file must set it back
    back.rhsv.sonar.min_valley_width = 1.0;
    applyPresetText(text, "round-trip.yaml", back);
    expectSameFields(o, back);
    EXPECT_EQ(presetText(back, "round \"trip\"", "every field: \\ and \"quotes\""), text);
    for (const auto& key : presetKeys()) {
      const auto dot = key.find('.');
      EXPECT_NE(text.find("\n  " + key.substr(dot + 1) + ": "), std::string::npos) << key;
    }
  }
  EXPECT_NE(presetText(HomingOptions{}, "a", ""), presetText(tuned(), "a", ""));
}

TEST(PresetFields, PresetTextIsAFingerprintOfEveryField) {
  const HomingOptions base;
  const std::string text = presetText(base, "x", "");
  const auto& fields = presetFields();
  for (size_t i = 0; i < fields.size(); ++i) {
    HomingOptions o = base;
    fields[i].set(o, perturbed(fields[i], fields[i].get(base), static_cast<int>(i)));
    EXPECT_NE(presetText(o, "x", ""), text) << fields[i].name();
  }
}

TEST(PresetFields, BadTextNamesTheField) {
  struct Case {
    const char* field;
    const char* text;
    const char* message;
  };
  for (const Case& c :
       {Case{"rhsv.g_c", "abc", "expected a finite number, got 'abc'"},
        Case{"hsv.tol_deg", "", "expected a finite number"}, Case{"hsv.min_matches", "2.5", "expected an integer"},
        Case{"rigid.seed", "-3", "must be between 0 and"}, Case{"rhsv.near_filter", "yes", "expected true or false"},
        Case{"hsv.aggregate", "average", "mean, median"}}) {
    HomingOptions o;
    const std::string before = presetText(o, "x", "");
    try {
      setPresetValue(o, c.field, c.text);
      ADD_FAILURE() << "accepted " << c.field << " = " << c.text;
    } catch (const DatasetError& e) {
      EXPECT_EQ(e.field(), c.field);
      EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos) << e.what();
    }
    EXPECT_EQ(presetText(o, "x", ""), before) << "changed by a failed set of " << c.field;
  }
  HomingOptions o;
  EXPECT_THROW(setPresetValue(o, "rhsv.nothing", "1"), std::invalid_argument);
  // A preset file's non-scalar value names file, line and field too.
  try {
    applyPresetText("format: hominglab-preset\nversion: 1\nhsv:\n  g_a: [1, 2]\n", "p.yaml", o);
    FAIL() << "accepted a list";
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.field(), "hsv.g_a");
  }
}

TEST(PresetFields, SectionChecks) {
  HomingOptions o;
  for (const auto& s : presetSections()) EXPECT_EQ(checkPresetSection(s, o), "") << s;
  o.rhsv.g_c = 1.5;
  EXPECT_NE(checkPresetSection("rhsv", o), "");
  EXPECT_EQ(checkPresetSection("hsv", o), "");
  o.gradient.kernel_k = -1;
  EXPECT_NE(checkPresetSection("gradient", o), "");
}

}  // namespace
}  // namespace hl
