#include "widgets/options_panel.h"

#include <climits>

#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QToolBox>
#include <QVBoxLayout>

#include "features/extractor.h"
#include "homing/preset.h"
#include "homing/preset_fields.h"
#include "homing/registry.h"
#include "widgets/options_form.h"

namespace hl {

namespace {

using Binder = FormBinder<PlaybackOptions>;
const QString kFromFile = QStringLiteral("From file…");
const QString kDeg = QStringLiteral("°");
const QString kM = QStringLiteral(" m");
const QString kPx = QStringLiteral(" px");

#define HL_REF(expr) \
  [](auto& o) -> auto& { return expr; }

std::vector<FormField> extractorFields(const Binder& b) {
  return {
      b.choice("extractor.name", "Extractor", HL_REF(o.features.extractor.name), extractorNames()),
      b.integer("extractor.max_features", "Max features (0 = all)", HL_REF(o.features.extractor.max_features), 0,
                INT_MAX),
      b.integer("extractor.sift_octave_layers", "SIFT octave layers", HL_REF(o.features.extractor.sift_octave_layers),
                0, 100),
      b.number("extractor.sift_contrast_threshold", "SIFT contrast threshold",
               HL_REF(o.features.extractor.sift_contrast_threshold), {}, 0, 10, 5),
      b.number("extractor.sift_edge_threshold", "SIFT edge threshold", HL_REF(o.features.extractor.sift_edge_threshold),
               {}, 0, 1000, 3),
      b.number("extractor.sift_sigma", "SIFT sigma", HL_REF(o.features.extractor.sift_sigma), kPx, 0, 100, 3),
      b.integer("extractor.orb_levels", "ORB levels", HL_REF(o.features.extractor.orb_levels), 0, 100),
      b.number("extractor.orb_scale_factor", "ORB scale factor", HL_REF(o.features.extractor.orb_scale_factor), {}, 0,
               10, 3),
      b.integer("extractor.orb_fast_threshold", "ORB FAST threshold", HL_REF(o.features.extractor.orb_fast_threshold),
                0, 1000),
      b.number("extractor.akaze_threshold", "AKAZE threshold", HL_REF(o.features.extractor.akaze_threshold), {}, 0, 1,
               6),
      b.number("extractor.segment_min_gradient", "Segment min gradient",
               HL_REF(o.features.extractor.segment_min_gradient), {}, 0, 1000, 2),
      b.integer("extractor.segment_min_length", "Segment min length", HL_REF(o.features.extractor.segment_min_length),
                0, 10000, kPx),
      b.integer("extractor.segment_column_step", "Segment column step",
                HL_REF(o.features.extractor.segment_column_step), 0, 10000, kPx),
      b.flag("extractor.colour", "Colour moments", HL_REF(o.features.extractor.colour)),
      b.integer("extractor.seam_margin", "Seam margin", HL_REF(o.features.extractor.seam_margin), 0, 10000, kPx),
  };
}

std::vector<FormField> matcherFields(const Binder& b) {
  return {
      b.choice("match.matcher", "Matcher", HL_REF(o.features.match.matcher), {"bf", "flann"}),
      b.number("match.ratio", "Ratio test", HL_REF(o.features.match.ratio), {}, 0, 1, 3),
      b.flag("match.mutual", "Mutual check", HL_REF(o.features.match.mutual)),
      b.number("match.max_colour_distance", "Max colour distance (0 = off)",
               HL_REF(o.features.match.max_colour_distance), {}, 0, 1e6, 3),
      b.choice("match.geometric", "Geometric check", HL_REF(o.features.match.geometric), {"none", "epipolar"}),
      b.number("match.epipolar_threshold_deg", "Epipolar threshold", HL_REF(o.features.match.epipolar_threshold_deg),
               kDeg, 0, 180, 3),
      b.integer("match.ransac_iterations", "RANSAC iterations", HL_REF(o.features.match.ransac_iterations), 0,
                10000000),
      b.integer("match.seed", "Seed", HL_REF(o.features.match.seed), 0, INT_MAX),
  };
}

std::vector<FormField> playbackFields(const Binder& b) {
  return {
      b.choice("playback.method", "Method", HL_REF(o.method), methodNames()),
      b.integer("playback.max_steps", "Max steps", HL_REF(o.max_steps), 0, 100000),
      b.integer("playback.max_failures", "Max failures in a row", HL_REF(o.max_failures), 0, 100000),
      b.number("playback.step_length", "Step length", HL_REF(o.step_length), kM, 0, 1000, 3),
      b.number("playback.min_step", "Min step", HL_REF(o.min_step), kM, 0, 1000, 3),
      b.number("playback.max_step", "Max step", HL_REF(o.max_step), kM, 0, 1000, 3),
      b.number("playback.sonar_step", "Sonar step (RHSV)", HL_REF(o.sonar_step), kM, 0, 1000, 3),
      b.number("playback.relative_stop", "Relative stop (goedeme-ekf)", HL_REF(o.relative_stop), {}, 0, 1000, 3),
      b.flag("playback.track", "Track matches (KLT)", HL_REF(o.track)),
      b.flag("playback.stop_on_collision", "Stop on collision", HL_REF(o.stop_on_collision)),
      b.number("playback.motion.turn_sigma", "Turn noise (relative)", HL_REF(o.motion.turn_sigma), {}, 0, 10, 4),
      b.number("playback.motion.turn_bias_sigma", "Turn bias noise", HL_REF(o.motion.turn_bias_sigma), kDeg, 0, 180, 3,
               /*degrees=*/true),
      b.number("playback.motion.drive_sigma", "Drive noise (relative)", HL_REF(o.motion.drive_sigma), {}, 0, 10, 4),
      b.integer("playback.seed", "Seed", HL_REF(o.seed), 0, INT_MAX),
  };
}

#undef HL_REF

// One homing field from the preset table; degrees shown as degrees, the key as the label
// (the name preset files use) without its unit suffix.
FormField presetFormField(const Binder& b, const PresetField* pf) {
  FormField f;
  f.key = pf->name();
  std::string label = pf->key;
  const std::string unit = pf->kind == PresetFieldKind::Degrees  ? "_deg"
                           : pf->kind == PresetFieldKind::Metres ? "_m"
                                                                 : "";
  if (!unit.empty() && label.size() > unit.size() && label.compare(label.size() - unit.size(), unit.size(), unit) == 0)
    label.resize(label.size() - unit.size());  // the editor shows the unit
  f.label = QString::fromStdString(label);
  f.tooltip = QString::fromStdString(pf->name() + " in preset files");
  const bool degrees = pf->kind == PresetFieldKind::Degrees;
  switch (pf->kind) {
    case PresetFieldKind::Number: f.kind = FormFieldKind::Number; break;
    case PresetFieldKind::Degrees:
      f.kind = FormFieldKind::Number;
      f.suffix = kDeg;
      f.decimals = 3;
      break;
    case PresetFieldKind::Metres:
      f.kind = FormFieldKind::Number;
      f.suffix = kM;
      break;
    case PresetFieldKind::Integer:
      f.kind = FormFieldKind::Integer;
      f.min = pf->min;
      f.max = pf->max;
      break;
    case PresetFieldKind::Flag: f.kind = FormFieldKind::Flag; break;
    case PresetFieldKind::Choice:
      f.kind = FormFieldKind::Choice;
      f.choices = pf->choices;
      break;
  }
  return b.bind(
      std::move(f),
      [pf, degrees](const PlaybackOptions& o) -> FormValue {
        FormValue v = pf->get(o.homing);
        return degrees ? FormValue(rad2deg(std::get<double>(v))) : v;
      },
      [pf, degrees](PlaybackOptions& o, const FormValue& v) {
        pf->set(o.homing, degrees ? FormValue(deg2rad(std::get<double>(v))) : v);
      });
}

}  // namespace

OptionsPanel::OptionsPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout;
  preset_ = new QComboBox(this);
  preset_->setObjectName("preset");
  for (const auto& [name, text] : builtinPresets()) preset_->addItem(QString::fromStdString(name));
  preset_->addItem(kFromFile);
  auto* apply = new QPushButton(tr("Apply"), this);
  apply->setObjectName("apply_preset");
  auto* reset = new QPushButton(tr("Reset to defaults"), this);
  reset->setObjectName("reset");
  top->addWidget(new QLabel(tr("Preset"), this));
  top->addWidget(preset_, 1);
  top->addWidget(apply);
  top->addWidget(reset);
  layout->addLayout(top);
  toolbox_ = new QToolBox(this);
  layout->addWidget(toolbox_, 1);
  status_ = new QLabel(this);
  status_->setObjectName("validation");
  status_->setWordWrap(true);
  status_->setStyleSheet("color: #b00000;");
  layout->addWidget(status_);

  buildFeatureSections();
  buildPlaybackSection();
  buildHomingSections();
  connect(apply, &QPushButton::clicked, this, &OptionsPanel::applyClicked);
  connect(reset, &QPushButton::clicked, this, &OptionsPanel::resetToDefaults);
  for (const Group g : {Group::Features, Group::Homing, Group::Playback})
    emitted_[static_cast<int>(g)] = fingerprint(g);
  changed();
}

void OptionsPanel::addSection(const QString& title, Group group, OptionsForm* form) {
  auto* scroll = new QScrollArea(toolbox_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(form);
  toolbox_->addItem(scroll, title);
  forms_.push_back(form);
  groups_.push_back(group);
  titles_.push_back(title);
  connect(form, &OptionsForm::edited, this, &OptionsPanel::changed);
}

void OptionsPanel::buildFeatureSections() {
  const Binder e(&value_, [](const PlaybackOptions& o) { return o.features.extractor.check(); });
  addSection(tr("Extractor"), Group::Features, new OptionsForm(extractorFields(e), e.check()));
  const Binder m(&value_, [](const PlaybackOptions& o) { return o.features.match.check(); });
  addSection(tr("Matcher"), Group::Features, new OptionsForm(matcherFields(m), m.check()));
}

void OptionsPanel::buildPlaybackSection() {
  // Only the runner's own fields: the method's options and the features have their sections.
  const Binder b(&value_, [](const PlaybackOptions& o) {
    PlaybackOptions p = o;
    p.homing = {};
    p.features = {};
    return p.check();
  });
  addSection(tr("Playback"), Group::Playback, new OptionsForm(playbackFields(b), b.check()));
}

void OptionsPanel::buildHomingSections() {
  for (const std::string& section : presetSections()) {
    const Binder b(&value_, [section](const PlaybackOptions& o) { return checkPresetSection(section, o.homing); });
    std::vector<FormField> fields;
    for (const PresetField& pf : presetFields())
      if (pf.section == section) fields.push_back(presetFormField(b, &pf));
    const QString title = section == "gradient" ? tr("Homing: gradient (grad-aw, grad-nw, grad-kw)")
                                                : tr("Homing: %1").arg(QString::fromStdString(section));
    addSection(title, Group::Homing, new OptionsForm(std::move(fields), b.check()));
  }
}

void OptionsPanel::setOptions(const PlaybackOptions& options) {
  value_ = options;
  refreshAll();
  changed();
}

bool OptionsPanel::applyPreset(const QString& name_or_file, QString* error) {
  HomingOptions h = value_.homing;
  try {
    applyNamedPreset(name_or_file.toStdString(), h);
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  value_.homing = h;
  refreshAll();
  changed();
  return true;
}

void OptionsPanel::resetToDefaults() {
  PlaybackOptions d;
  d.features.view = value_.features.view;  // the dataset's view, not an option shown here
  setOptions(d);
}

void OptionsPanel::applyClicked() {
  QString name = preset_->currentText();
  if (name == kFromFile) {
    name = QFileDialog::getOpenFileName(this, tr("Preset file"), {}, tr("Presets (*.yaml *.yml);;All files (*)"));
    if (name.isEmpty()) return;
  }
  QString error;
  if (!applyPreset(name, &error)) QMessageBox::warning(this, tr("Preset"), error);
}

void OptionsPanel::save(QSettings& settings) const {
  settings.beginGroup("options");
  for (size_t i = 0; i < forms_.size(); ++i) {
    if (groups_[i] == Group::Homing) continue;
    for (const FormField& f : forms_[i]->fields())
      settings.setValue(QString::fromStdString(f.key), QString::fromStdString(formValueText(f.get())));
  }
  for (const PresetField& pf : presetFields())
    settings.setValue(QString::fromStdString(pf.name()), QString::fromStdString(presetValue(value_.homing, pf.name())));
  settings.setValue("features.view", QString::fromStdString(value_.features.view));
  settings.endGroup();
}

void OptionsPanel::restore(QSettings& settings) {
  settings.beginGroup("options");
  for (size_t i = 0; i < forms_.size(); ++i) {
    if (groups_[i] == Group::Homing) continue;
    for (const FormField& f : forms_[i]->fields()) {
      const QString key = QString::fromStdString(f.key);
      FormValue v;
      if (settings.contains(key) && parseFormValue(f, settings.value(key).toString().toStdString(), &v)) f.set(v);
    }
  }
  for (const PresetField& pf : presetFields()) {
    const QString key = QString::fromStdString(pf.name());
    if (!settings.contains(key)) continue;
    try {
      setPresetValue(value_.homing, pf.name(), settings.value(key).toString().toStdString());
    } catch (const std::exception&) {
      // a bad stored value keeps the current one
    }
  }
  if (settings.contains("features.view"))
    value_.features.view = settings.value("features.view").toString().toStdString();
  settings.endGroup();
  refreshAll();
  changed();
}

QString OptionsPanel::validationError() const {
  for (size_t i = 0; i < forms_.size(); ++i)
    if (!forms_[i]->error().isEmpty()) return titles_[i] + ": " + forms_[i]->error();
  return {};
}

void OptionsPanel::refreshAll() {
  for (OptionsForm* f : forms_) f->refresh();
}

std::string OptionsPanel::fingerprint(Group g) const {
  std::string out = g == Group::Features ? "view=" + value_.features.view + "\n" : "";
  for (size_t i = 0; i < forms_.size(); ++i)
    if (groups_[i] == g) out += forms_[i]->fingerprint();
  return out;
}

void OptionsPanel::changed() {
  for (size_t i = 0; i < forms_.size(); ++i) {
    const QString e = forms_[i]->error();
    toolbox_->setItemText(static_cast<int>(i), e.isEmpty() ? titles_[i] : titles_[i] + QStringLiteral("  ⚠"));
    toolbox_->setItemToolTip(static_cast<int>(i), e);
  }
  const QString error = validationError();
  status_->setText(error);
  status_->setVisible(!error.isEmpty());
  if (!error.isEmpty()) return;  // announced once valid again
  for (const Group g : {Group::Features, Group::Homing, Group::Playback}) {
    std::string fp = fingerprint(g);
    std::string& last = emitted_[static_cast<int>(g)];
    if (fp == last) continue;
    last = std::move(fp);
    if (g == Group::Features) emit featuresChanged();
    if (g == Group::Homing) emit homingChanged();
    if (g == Group::Playback) emit playbackChanged();
  }
}

}  // namespace hl
