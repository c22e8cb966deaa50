#include "widgets/options_panel.h"

#include <climits>

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QStackedWidget>
#include <QVBoxLayout>

#include "features/feature_option_tables.h"
#include "homing/preset.h"
#include "homing/preset_fields.h"
#include "playback/playback_option_table.h"
#include "util/option_builders.h"
#include "widgets/option_table_form.h"

namespace hl {

namespace {

using Binder = FormBinder<PlaybackOptions>;
const QString kFromFile = QStringLiteral("From file…");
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
  // Two rows, so the dock fits beside the dataset list at 1280 px.
  top->addWidget(new QLabel(tr("Apply preset"), this));  // a chooser; what is applied shows below
  top->addWidget(preset_, 1);
  auto* buttons = new QHBoxLayout;
  buttons->addStretch(1);
  buttons->addWidget(apply);
  buttons->addWidget(reset);
  preset_state_ = new QLabel(this);
  preset_state_->setObjectName("preset_state");
  preset_state_->setWordWrap(true);
  layout->addLayout(top);
  layout->addLayout(buttons);
  layout->addWidget(preset_state_);
  // One section at a time over the dock's whole height (a toolbox of twelve headers left a
  // few rows for the open one in an 800-pixel window).
  auto* choose = new QHBoxLayout;
  section_ = new QComboBox(this);
  section_->setObjectName("section");
  // Long section names must not widen the dock: the box shows their start, the list them whole.
  section_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  section_->setMinimumContentsLength(16);
  choose->addWidget(new QLabel(tr("Section"), this));
  choose->addWidget(section_, 1);
  layout->addLayout(choose);
  pages_ = new QStackedWidget(this);
  layout->addWidget(pages_, 1);
  connect(section_, &QComboBox::currentIndexChanged, pages_, &QStackedWidget::setCurrentIndex);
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
  auto* scroll = new QScrollArea(pages_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(form);
  pages_->addWidget(scroll);
  section_->addItem(title);
  forms_.push_back(form);
  groups_.push_back(group);
  titles_.push_back(title);
  connect(form, &OptionsForm::edited, this, &OptionsPanel::changed);
}

void OptionsPanel::buildFeatureSections() {
  const Binder e(&value_, [](const PlaybackOptions& o) { return o.features.extractor.check(); });
  addSection(tr("Extractor"), Group::Features,
             new OptionsForm(tableFormFields(e, extractorOptionTable(), HL_OPTION(o.features.extractor)), e.check()));
  const Binder m(&value_, [](const PlaybackOptions& o) { return o.features.match.check(); });
  addSection(tr("Matcher"), Group::Features,
             new OptionsForm(tableFormFields(m, matchOptionTable(), HL_OPTION(o.features.match)), m.check()));
}

void OptionsPanel::buildPlaybackSection() {
  // Only the runner's own fields: the method's options and the features have their sections.
  const Binder b(&value_, [](const PlaybackOptions& o) {
    PlaybackOptions p = o;
    p.homing = {};
    p.features = {};
    return p.check();
  });
  addSection(tr("Playback"), Group::Playback,
             new OptionsForm(tableFormFields(b, playbackOptionTable(), HL_OPTION(o)), b.check()));
}

void OptionsPanel::buildHomingSections() {
  for (const std::string& section : presetSections()) {
    const Binder b(&value_, [section](const PlaybackOptions& o) { return checkPresetSection(section, o.homing); });
    std::vector<FormField> fields = tableFormFields(b, presetFields(), HL_OPTION(o.homing), section);
    const QString title = section == "gradient" ? tr("Homing: gradient (grad-aw, grad-nw, grad-kw)")
                                                : tr("Homing: %1").arg(QString::fromStdString(section));
    addSection(title, Group::Homing, new OptionsForm(std::move(fields), b.check()));
  }
}

void OptionsPanel::showSection(int index) { section_->setCurrentIndex(index); }

int OptionsPanel::currentSection() const { return section_->currentIndex(); }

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
  const QFileInfo file(name_or_file);
  preset_name_ = file.exists() ? file.fileName() : name_or_file;
  preset_fingerprint_ = fingerprint(Group::Homing);
  changed();
  return true;
}

bool OptionsPanel::presetModified() const {
  return !preset_name_.isEmpty() && fingerprint(Group::Homing) != preset_fingerprint_;
}

QString OptionsPanel::presetText() const {
  if (preset_name_.isEmpty()) return tr("none");
  return presetModified() ? tr("%1 (modified)").arg(preset_name_) : preset_name_;
}

QString OptionsPanel::summaryText() const {
  const FeatureOptions& f = value_.features;
  QString match = QString::fromStdString(f.match.matcher);
  if (f.match.ratio < 1.0) match += tr(" ratio %1").arg(f.match.ratio, 0, 'f', 2);
  if (f.match.mutual) match += tr(" mutual");
  if (f.match.geometric != "none") match += ", " + QString::fromStdString(f.match.geometric);
  return tr("%1, %2 · preset %3").arg(QString::fromStdString(f.extractor.name), match, presetText());
}

void OptionsPanel::resetToDefaults() {
  PlaybackOptions d;
  d.features.view = value_.features.view;  // the dataset's view, not an option shown here
  value_ = d;
  refreshAll();
  preset_name_ = tr("defaults");
  preset_fingerprint_ = fingerprint(Group::Homing);
  changed();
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
  settings.setValue("preset.name", preset_name_);
  settings.setValue("preset.fingerprint", QString::fromStdString(preset_fingerprint_));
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
  if (settings.contains("preset.name")) {
    preset_name_ = settings.value("preset.name").toString();
    preset_fingerprint_ = settings.value("preset.fingerprint").toString().toStdString();
  }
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
    section_->setItemText(static_cast<int>(i), e.isEmpty() ? titles_[i] : titles_[i] + QStringLiteral("  ⚠"));
    section_->setItemData(static_cast<int>(i), e, Qt::ToolTipRole);
  }
  preset_state_->setText(preset_name_.isEmpty() ? tr("No preset applied.")
                         : presetModified()     ? tr("Applied: %1, modified since.").arg(preset_name_)
                                                : tr("Applied: %1.").arg(preset_name_));
  emit summaryChanged();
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
