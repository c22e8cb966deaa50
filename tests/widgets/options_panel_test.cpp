// The options panel: round trips through setOptions, presets and QSettings, edits reaching
// options() with the right signal, and invalid values marked and withheld.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>

#include "features/feature_option_tables.h"
#include "homing/preset.h"
#include "homing/preset_fields.h"
#include "homing/registry.h"
#include "playback/playback_option_table.h"
#include "testing.h"
#include "widgets/options_form.h"
#include "widgets/options_panel.h"

namespace hl {
namespace {

// Every field of the options the panel shows, as text (homing: the preset text).
std::string fingerprint(const PlaybackOptions& o) {
  OptionsPanel p;
  p.setOptions(o);
  std::string out = presetText(o.homing, "", "") + "view=" + o.features.view + "\n";
  for (const OptionsForm* f : p.forms()) out += f->fingerprint();
  return out;
}

// Valid, and different from the defaults in every group.
PlaybackOptions tuned() {
  PlaybackOptions o;
  o.method = "alv";
  o.max_steps = 12;
  o.step_length = 0.45;
  o.motion.turn_bias_sigma = deg2rad(1.5);
  o.seed = 99;
  o.track = true;
  o.features.extractor.name = "orb";
  o.features.extractor.max_features = 750;
  o.features.extractor.colour = true;
  o.features.match.ratio = 0.8;
  o.features.match.geometric = "none";
  o.features.view = "left";
  o.homing.rhsv.g_c = 0.7;
  o.homing.rhsv.tilt_model = TiltModel::PaperEq6;
  o.homing.hsv.tol = deg2rad(12.5);
  o.homing.rigid.level = false;
  return o;
}

template <class T>
T* editor(const OptionsPanel& p, const char* key) {
  T* e = p.findChild<T*>(key);
  EXPECT_NE(e, nullptr) << key;
  return e;
}

TEST(OptionsPanel, ShowsEveryPresetFieldAndEverySection) {
  OptionsPanel p;
  for (const PresetField& f : presetFields())
    EXPECT_NE(p.findChild<QWidget*>(QString::fromStdString(f.name())), nullptr) << f.name();
  EXPECT_EQ(p.forms().size(), 3 + presetSections().size());
  EXPECT_EQ(p.validationError(), "");
  EXPECT_EQ(editor<QComboBox>(p, "playback.method")->count(), static_cast<int>(drivableMethodNames().size()));
  EXPECT_EQ(editor<QDoubleSpinBox>(p, "hsv.tol_deg")->value(), 15.0);  // degrees shown
}

// Every row of every option table has its editor: the forms are generated from the tables.
TEST(OptionsPanel, ShowsEveryTableRow) {
  OptionsPanel p;
  for (const auto& f : extractorOptionTable())
    EXPECT_NE(p.findChild<QWidget*>(QString::fromStdString(f.name())), nullptr);
  for (const auto& f : matchOptionTable()) EXPECT_NE(p.findChild<QWidget*>(QString::fromStdString(f.name())), nullptr);
  for (const auto& f : playbackOptionTable())
    EXPECT_NE(p.findChild<QWidget*>(QString::fromStdString(f.name())), nullptr) << f.name();
  // Help, source and the --set name are the tooltip.
  const QString tip = editor<QDoubleSpinBox>(p, "hsv.g_a")->toolTip();
  EXPECT_TRUE(tip.contains("Fang & Lyons 2018, Table 4.1")) << tip.toStdString();
  EXPECT_TRUE(tip.contains("--set hsv.g_a=VALUE")) << tip.toStdString();
}

// Only the selected extractor's parameters are shown; the epipolar ones only with epipolar.
TEST(OptionsPanel, ShowsOnlyTheSelectedExtractorsParameters) {
  OptionsPanel p;
  const OptionsForm* extractor = p.forms()[0];
  const OptionsForm* matcher = p.forms()[1];
  EXPECT_TRUE(extractor->shown("extractor.sift_sigma"));  // sift-upright, the default
  EXPECT_FALSE(extractor->shown("extractor.orb_levels"));
  EXPECT_TRUE(extractor->shown("extractor.max_features"));
  editor<QComboBox>(p, "extractor.name")->setCurrentText("orb");
  EXPECT_FALSE(extractor->shown("extractor.sift_sigma"));
  EXPECT_FALSE(extractor->shown("extractor.akaze_threshold"));
  EXPECT_TRUE(extractor->shown("extractor.orb_levels"));
  EXPECT_TRUE(extractor->shown("extractor.seam_margin"));
  editor<QComboBox>(p, "extractor.name")->setCurrentText("column-segments");
  EXPECT_TRUE(extractor->shown("extractor.segment_min_length"));
  EXPECT_FALSE(extractor->shown("extractor.orb_levels"));
  EXPECT_TRUE(matcher->shown("match.epipolar_threshold_deg"));
  editor<QComboBox>(p, "match.geometric")->setCurrentText("none");
  EXPECT_FALSE(matcher->shown("match.epipolar_threshold_deg"));
  EXPECT_FALSE(matcher->shown("match.seed"));
  editor<QComboBox>(p, "match.matcher")->setCurrentText("flann");
  EXPECT_TRUE(matcher->shown("match.seed"));  // FLANN's index seed
  // setOptions from outside updates the rows too.
  PlaybackOptions o;
  o.features.extractor.name = "akaze";
  p.setOptions(o);
  EXPECT_TRUE(extractor->shown("extractor.akaze_threshold"));
  EXPECT_FALSE(extractor->shown("extractor.segment_min_length"));
}

TEST(OptionsPanel, SetOptionsRoundTrips) {
  OptionsPanel p;
  const PlaybackOptions o = tuned();
  p.setOptions(o);
  EXPECT_EQ(fingerprint(p.options()), fingerprint(o));
  EXPECT_NE(fingerprint(p.options()), fingerprint(PlaybackOptions{}));
  EXPECT_EQ(p.options().homing.hsv.tol, o.homing.hsv.tol);  // exact, not via the spin box
  EXPECT_EQ(p.homingOptions().rhsv.tilt_model, TiltModel::PaperEq6);
  EXPECT_EQ(p.featureOptions().extractor.name, "orb");
  EXPECT_EQ(p.featureOptions().view, "left");
  EXPECT_EQ(editor<QComboBox>(p, "extractor.name")->currentText(), "orb");
  EXPECT_EQ(editor<QSpinBox>(p, "playback.max_steps")->value(), 12);
  EXPECT_TRUE(editor<QCheckBox>(p, "playback.track")->isChecked());
  EXPECT_DOUBLE_EQ(editor<QDoubleSpinBox>(p, "motion.turn_bias_deg")->value(), 1.5);
}

TEST(OptionsPanel, EditsReachOptionsWithTheirGroupsSignal) {
  OptionsPanel p;
  QSignalSpy features(&p, &OptionsPanel::featuresChanged), homing(&p, &OptionsPanel::homingChanged),
      playback(&p, &OptionsPanel::playbackChanged);
  editor<QDoubleSpinBox>(p, "match.ratio")->setValue(0.75);
  EXPECT_DOUBLE_EQ(p.options().features.match.ratio, 0.75);
  EXPECT_EQ(features.count(), 1);
  EXPECT_EQ(homing.count(), 0);
  EXPECT_EQ(playback.count(), 0);

  editor<QDoubleSpinBox>(p, "rhsv.g_c")->setValue(0.6);
  EXPECT_DOUBLE_EQ(p.homingOptions().rhsv.g_c, 0.6);
  EXPECT_EQ(homing.count(), 1);
  editor<QDoubleSpinBox>(p, "rhsv.tol_deg")->setValue(20.0);
  EXPECT_EQ(p.homingOptions().rhsv.hsv.tol, deg2rad(20.0));  // degrees in, radians stored
  EXPECT_EQ(p.homingOptions().hsv.tol, HsvOptions{}.tol);
  editor<QComboBox>(p, "hsv.aggregate")->setCurrentText("median");
  EXPECT_EQ(p.homingOptions().hsv.aggregate, Aggregate::Median);
  EXPECT_EQ(homing.count(), 3);

  editor<QSpinBox>(p, "playback.max_steps")->setValue(7);
  EXPECT_EQ(p.options().max_steps, 7);
  editor<QComboBox>(p, "playback.method")->setCurrentText("rigid");
  EXPECT_EQ(p.options().method, "rigid");
  EXPECT_EQ(playback.count(), 2);
  EXPECT_EQ(features.count(), 1);

  // A programmatic change announces only the groups it changed.
  PlaybackOptions o = p.options();
  o.features.extractor.max_features = 100;
  p.setOptions(o);
  EXPECT_EQ(features.count(), 2);
  EXPECT_EQ(homing.count(), 3);
  EXPECT_EQ(playback.count(), 2);
  p.setOptions(o);  // nothing changed
  EXPECT_EQ(features.count(), 2);
}

TEST(OptionsPanel, InvalidValueIsMarkedAndNotAnnounced) {
  OptionsPanel p;
  QSignalSpy features(&p, &OptionsPanel::featuresChanged);
  auto* ratio = editor<QDoubleSpinBox>(p, "match.ratio");
  ratio->setValue(0.0);  // MatchOptions::check: ratio must be in (0, 1]
  EXPECT_EQ(p.options().features.match.ratio, 0.0);
  EXPECT_NE(p.validationError(), "");
  EXPECT_NE(p.validationError().indexOf("ratio"), -1) << p.validationError().toStdString();
  EXPECT_EQ(features.count(), 0);
  const OptionsForm* matcher = p.forms()[1];
  EXPECT_TRUE(matcher->marked("match.ratio"));
  EXPECT_FALSE(matcher->marked("match.mutual"));
  EXPECT_NE(ratio->toolTip().indexOf("ratio"), -1);
  // Other edits wait too, then both are announced once the ratio is fixed.
  QSignalSpy homing(&p, &OptionsPanel::homingChanged);
  editor<QDoubleSpinBox>(p, "hsv.g_a")->setValue(0.5);
  EXPECT_EQ(homing.count(), 0);
  ratio->setValue(0.7);
  EXPECT_EQ(p.validationError(), "");
  EXPECT_FALSE(matcher->marked("match.ratio"));
  EXPECT_EQ(features.count(), 1);
  EXPECT_EQ(homing.count(), 1);
  // A homing rule (g_c in (0, 1]) marks its field in that method's section.
  editor<QDoubleSpinBox>(p, "rhsv.g_c")->setValue(1.5);
  EXPECT_NE(p.validationError().indexOf("rhsv"), -1) << p.validationError().toStdString();
  bool marked = false;
  for (const OptionsForm* f : p.forms()) marked = marked || f->marked("rhsv.g_c");
  EXPECT_TRUE(marked);
}

TEST(OptionsPanel, BuiltinPresetEqualsApplyNamedPreset) {
  OptionsPanel p;
  PlaybackOptions o;
  o.homing.hsv.tol = deg2rad(30);  // the preset must set it back
  o.homing.rhsv.g_c = 0.2;
  p.setOptions(o);
  QString error;
  ASSERT_TRUE(p.applyPreset("table-4.1", &error)) << error.toStdString();
  HomingOptions expected = o.homing;
  applyNamedPreset("table-4.1", expected);
  EXPECT_EQ(presetText(p.homingOptions(), "", ""), presetText(expected, "", ""));
  EXPECT_EQ(p.homingOptions().hsv.tol, deg2rad(15));
  EXPECT_DOUBLE_EQ(editor<QDoubleSpinBox>(p, "hsv.tol_deg")->value(), 15.0);
}

TEST(OptionsPanel, BadPresetChangesNothing) {
  test::TempDir tmp;
  const auto file = tmp.path() / "bad.yaml";
  test::writeText(file, "format: hominglab-preset\nversion: 1\nhsv:\n  g_a: 0.5\nrhsv:\n  g_c: 7\n");
  OptionsPanel p;
  QSignalSpy homing(&p, &OptionsPanel::homingChanged);
  const std::string before = presetText(p.homingOptions(), "", "");
  QString error;
  EXPECT_FALSE(p.applyPreset(QString::fromStdString(file.string()), &error));
  EXPECT_NE(error.indexOf("bad.yaml"), -1) << error.toStdString();
  EXPECT_EQ(presetText(p.homingOptions(), "", ""), before);
  EXPECT_FALSE(p.applyPreset("no-such-preset", &error));
  EXPECT_EQ(homing.count(), 0);
  // A good file applies.
  test::writeText(file, "format: hominglab-preset\nversion: 1\nhsv:\n  g_a: 0.5\n");
  EXPECT_TRUE(p.applyPreset(QString::fromStdString(file.string()), &error));
  EXPECT_DOUBLE_EQ(p.homingOptions().hsv.g_a, 0.5);
  EXPECT_EQ(homing.count(), 1);
}

TEST(OptionsPanel, ResetToDefaults) {
  OptionsPanel p;
  p.setOptions(tuned());
  QSignalSpy features(&p, &OptionsPanel::featuresChanged), playback(&p, &OptionsPanel::playbackChanged);
  p.resetToDefaults();
  PlaybackOptions expected;
  expected.features.view = "left";  // kept: the dataset's view is not one of the panel's options
  EXPECT_EQ(fingerprint(p.options()), fingerprint(expected));
  EXPECT_EQ(p.options().method, "hsv");
  EXPECT_EQ(features.count(), 1);
  EXPECT_EQ(playback.count(), 1);
  EXPECT_EQ(editor<QComboBox>(p, "extractor.name")->currentText(), "sift-upright");
}

// The preset last applied is shown with "modified" once a homing option moves from it; the
// status bar's summary names the extractor, the matcher and that preset.
TEST(OptionsPanel, PresetStateFollowsEditsAndTheSummaryNamesWhatIsInUse) {
  OptionsPanel p;
  EXPECT_EQ(p.presetText(), "none");
  QString error;
  ASSERT_TRUE(p.applyPreset("table-4.1", &error)) << error.toStdString();
  EXPECT_EQ(p.presetText(), "table-4.1");
  EXPECT_EQ(editor<QLabel>(p, "preset_state")->text(), "Applied: table-4.1.");
  QSignalSpy summary(&p, &OptionsPanel::summaryChanged);
  editor<QDoubleSpinBox>(p, "hsv.tol_deg")->setValue(20.0);
  EXPECT_TRUE(p.presetModified());
  EXPECT_EQ(p.presetText(), "table-4.1 (modified)");
  EXPECT_EQ(editor<QLabel>(p, "preset_state")->text(), "Applied: table-4.1, modified since.");
  EXPECT_GE(summary.count(), 1);
  editor<QDoubleSpinBox>(p, "hsv.tol_deg")->setValue(15.0);  // back to the preset's value
  EXPECT_EQ(p.presetText(), "table-4.1");
  // An extractor or matcher edit is not a preset change, but the summary shows it.
  editor<QComboBox>(p, "extractor.name")->setCurrentText("orb");
  EXPECT_EQ(p.presetText(), "table-4.1");
  EXPECT_EQ(p.summaryText(), "orb, bf ratio 0.60 mutual, epipolar · preset table-4.1");
  p.resetToDefaults();
  EXPECT_EQ(p.presetText(), "defaults");
  // The state survives the settings.
  test::TempDir tmp;
  QSettings s(QString::fromStdString((tmp.path() / "o.ini").string()), QSettings::IniFormat);
  ASSERT_TRUE(p.applyPreset("table-4.1", &error));
  editor<QDoubleSpinBox>(p, "hsv.tol_deg")->setValue(21.0);
  p.save(s);
  OptionsPanel q;
  q.restore(s);
  EXPECT_EQ(q.presetText(), "table-4.1 (modified)");
}

TEST(OptionsPanel, SettingsRoundTrip) {
  test::TempDir tmp;
  const QString ini = QString::fromStdString((tmp.path() / "options.ini").string());
  PlaybackOptions o = tuned();
  o.homing.predsearch.search_step = deg2rad(0.7);  // not exactly representable in degrees
  o.step_length = 0.1 + 0.2;                       // a double with a long shortest form
  {
    OptionsPanel p;
    p.setOptions(o);
    QSettings s(ini, QSettings::IniFormat);
    p.save(s);
  }
  OptionsPanel q;
  QSettings s(ini, QSettings::IniFormat);
  EXPECT_TRUE(s.childGroups().contains("options"));
  q.restore(s);
  EXPECT_EQ(fingerprint(q.options()), fingerprint(o));
  EXPECT_EQ(q.options().step_length, o.step_length);
  EXPECT_EQ(q.options().homing.predsearch.search_step, o.homing.predsearch.search_step);
  EXPECT_EQ(q.options().features.view, "left");
}

TEST(OptionsPanel, BadStoredValuesAreIgnoredFieldByField) {
  test::TempDir tmp;
  const QString ini = QString::fromStdString((tmp.path() / "options.ini").string());
  {
    QSettings s(ini, QSettings::IniFormat);
    s.beginGroup("options");
    s.setValue("match.ratio", "0.8");
    s.setValue("extractor.max_features", "lots");  // not an integer
    s.setValue("extractor.name", "surf");          // not an extractor
    s.setValue("playback.track", "maybe");         // not a flag
    s.setValue("playback.max_steps", "9");
    s.setValue("rhsv.g_c", "abc");  // not a number
    s.setValue("rhsv.tol_deg", "20");
    s.setValue("playback.seed", "99999999999999999");  // beyond the editor's range
    s.endGroup();
  }
  OptionsPanel p;
  QSettings s(ini, QSettings::IniFormat);
  p.restore(s);
  const PlaybackOptions o = p.options(), d;
  EXPECT_DOUBLE_EQ(o.features.match.ratio, 0.8);
  EXPECT_EQ(o.features.extractor.max_features, d.features.extractor.max_features);
  EXPECT_EQ(o.features.extractor.name, d.features.extractor.name);
  EXPECT_EQ(o.track, d.track);
  EXPECT_EQ(o.max_steps, 9);
  EXPECT_EQ(o.homing.rhsv.g_c, d.homing.rhsv.g_c);
  EXPECT_EQ(o.homing.rhsv.hsv.tol, deg2rad(20));
  EXPECT_EQ(o.seed, d.seed);
  EXPECT_EQ(p.validationError(), "");
}

TEST(OptionsForm, ValueTextRoundTrip) {
  FormField number;
  number.kind = FormFieldKind::Number;
  FormValue v;
  ASSERT_TRUE(parseFormValue(number, formValueText(0.1 + 0.2), &v));
  EXPECT_EQ(std::get<double>(v), 0.1 + 0.2);
  EXPECT_FALSE(parseFormValue(number, "1.5x", &v));
  FormField integer;
  integer.kind = FormFieldKind::Integer;
  integer.min = 0;
  integer.max = 10;
  EXPECT_TRUE(parseFormValue(integer, "10", &v));
  EXPECT_FALSE(parseFormValue(integer, "11", &v));
  EXPECT_EQ(std::get<long long>(v), 10);
}

}  // namespace
}  // namespace hl
