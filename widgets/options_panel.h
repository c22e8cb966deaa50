#pragma once
// Every option the workbench computes with, as typed forms: the feature extractor and
// matcher, the playback runner (method, step lengths, motion noise, seed) and one section per
// homing method, generated from the preset field table (homing/preset_fields.h). A preset
// combo applies the built-in presets or a file; "Reset to defaults" restores the papers'
// values.
//
//   auto* panel = new hl::OptionsPanel;
//   panel->applyPreset("table-4.1", &error);
//   connect(panel, &hl::OptionsPanel::featuresChanged, app, &App::recomputeMatches);
//   connect(panel, &hl::OptionsPanel::homingChanged, app, &App::recomputeVectors);
//   if (panel->validationError().isEmpty()) run(panel->options());
//
// Signals: a change (an edit, setOptions, a preset, reset, restore) emits the signal of each
// group it changed, once every section is valid again. While any section is invalid (marked
// red, validationError() names it) nothing is emitted; options() still returns what the
// forms show, invalid fields included, so check validationError() before computing.

#include <string>
#include <vector>

#include <QSettings>
#include <QString>
#include <QWidget>

#include "homing/homing_options.h"
#include "pipeline/pair_matching.h"
#include "playback/playback.h"

class QComboBox;
class QLabel;
class QStackedWidget;

namespace hl {

class OptionsForm;

class OptionsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit OptionsPanel(QWidget* parent = nullptr);

  void setOptions(const PlaybackOptions& options);
  PlaybackOptions options() const { return value_; }
  FeatureOptions featureOptions() const { return value_.features; }
  HomingOptions homingOptions() const { return value_.homing; }

  // A built-in preset (builtinPresets(), e.g. "table-4.1") or a preset file, applied over the
  // current homing options. On error *error (if given) says why and nothing changes.
  bool applyPreset(const QString& name_or_file, QString* error);
  void resetToDefaults();
  // The preset last applied ("defaults" after a reset, "" before any) and whether a homing
  // option changed since; presetText(): "table-4.1", "table-4.1 (modified)", "none".
  QString presetName() const { return preset_name_; }
  bool presetModified() const;
  QString presetText() const;
  // What the status bar shows: "sift-upright, bf ratio 0.60 mutual, epipolar · preset table-4.1 (modified)".
  QString summaryText() const;

  // Every field under the group "options" (homing fields by their preset key, as preset text).
  void save(QSettings& settings) const;
  // Fields missing or unreadable in `settings` keep their current value.
  void restore(QSettings& settings);

  // "" when every section's check() passes, else "<section>: <message>" of the first failing one.
  QString validationError() const;

  // The forms, in section order (Extractor, Matcher, Playback, then the homing sections).
  // showSection() brings one to the front (the Section box does the same).
  void showSection(int index);
  int currentSection() const;
  const std::vector<OptionsForm*>& forms() const { return forms_; }

 signals:
  void featuresChanged();  // extractor or matcher options changed (the app recomputes matches)
  void homingChanged();    // a method's options changed (the app recomputes vectors)
  void playbackChanged();  // the playback runner's options changed
  void summaryChanged();   // summaryText() may read differently (any edit, valid or not)

 private:
  enum class Group { Features, Homing, Playback };
  void addSection(const QString& title, Group group, OptionsForm* form);
  void buildFeatureSections();
  void buildPlaybackSection();
  void buildHomingSections();
  void applyClicked();
  void changed();  // after any change: refresh markers, emit what changed if valid
  void refreshAll();
  std::string fingerprint(Group g) const;

  PlaybackOptions value_;
  std::vector<OptionsForm*> forms_;
  std::vector<Group> groups_;
  std::vector<QString> titles_;
  std::string emitted_[3];  // fingerprints last announced, per Group
  QComboBox* preset_;
  QComboBox* section_;    // which section's form shows
  QLabel* preset_state_;  // "Applied: table-4.1, modified since"
  QString preset_name_;
  std::string preset_fingerprint_;  // the homing options right after it was applied
  QStackedWidget* pages_;
  QLabel* status_;
};

}  // namespace hl
