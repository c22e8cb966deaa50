#include "widgets/options_form.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

namespace hl {

namespace {

// The marker of an invalid editor: a light red background, readable in light and dark themes.
constexpr const char* kInvalidStyle = "background-color: #f4b6b6; color: black;";

int toInt(double v) {
  return static_cast<int>(std::clamp(v, static_cast<double>(INT_MIN), static_cast<double>(INT_MAX)));
}

}  // namespace

std::string formValueText(const FormValue& v) {
  if (const double* d = std::get_if<double>(&v)) {
    char buf[64];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, *d);
    return ec == std::errc() ? std::string(buf, end) : "nan";
  }
  if (const long long* i = std::get_if<long long>(&v)) return std::to_string(*i);
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  return std::get<std::string>(v);
}

bool parseFormValue(const FormField& f, const std::string& text, FormValue* out) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  switch (f.kind) {
    case FormFieldKind::Number: {
      double d = 0;
      const auto [p, ec] = std::from_chars(begin, end, d);
      if (ec != std::errc() || p != end || !std::isfinite(d)) return false;
      *out = d;
      return true;
    }
    case FormFieldKind::Integer: {
      long long i = 0;
      const auto [p, ec] = std::from_chars(begin, end, i);
      if (ec != std::errc() || p != end || static_cast<double>(i) < f.min || static_cast<double>(i) > f.max)
        return false;
      *out = i;
      return true;
    }
    case FormFieldKind::Flag:
      if (text != "true" && text != "false") return false;
      *out = text == "true";
      return true;
    case FormFieldKind::Choice:
      if (std::find(f.choices.begin(), f.choices.end(), text) == f.choices.end()) return false;
      *out = text;
      return true;
  }
  return false;
}

OptionsForm::OptionsForm(std::vector<FormField> fields, std::function<std::string()> check, QWidget* parent)
    : QWidget(parent), fields_(std::move(fields)), check_(std::move(check)) {
  auto* outer = new QVBoxLayout(this);
  auto* form = form_ = new QFormLayout;
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  form->setRowWrapPolicy(QFormLayout::WrapLongRows);  // a long label goes above its editor in a narrow dock
  outer->addLayout(form);
  for (size_t i = 0; i < fields_.size(); ++i) {
    QWidget* e = makeEditor(i);
    e->setObjectName(QString::fromStdString(fields_[i].key));
    editors_.push_back(e);
    form->addRow(fields_[i].label, e);
  }
  marked_.assign(fields_.size(), false);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  message_->setStyleSheet("color: #b00000;");
  message_->hide();
  outer->addWidget(message_);
  outer->addStretch(1);
  refresh();
}

QWidget* OptionsForm::makeEditor(size_t i) {
  const FormField& f = fields_[i];
  switch (f.kind) {
    case FormFieldKind::Number: {
      auto* s = new QDoubleSpinBox(this);
      s->setDecimals(f.decimals);
      s->setRange(f.min, f.max);
      s->setSingleStep(f.step);
      s->setSuffix(f.suffix);
      s->setKeyboardTracking(false);  // apply on Enter or focus change, not every keystroke
      connect(s, &QDoubleSpinBox::valueChanged, this, [this, i](double v) { apply(i, v); });
      return s;
    }
    case FormFieldKind::Integer: {
      auto* s = new QSpinBox(this);
      s->setRange(toInt(f.min), toInt(f.max));
      s->setSuffix(f.suffix);
      s->setKeyboardTracking(false);
      connect(s, &QSpinBox::valueChanged, this, [this, i](int v) { apply(i, static_cast<long long>(v)); });
      return s;
    }
    case FormFieldKind::Flag: {
      auto* c = new QCheckBox(this);
      connect(c, &QCheckBox::toggled, this, [this, i](bool v) { apply(i, v); });
      return c;
    }
    case FormFieldKind::Choice: {
      auto* c = new QComboBox(this);
      for (const auto& s : f.choices) c->addItem(QString::fromStdString(s));
      connect(c, &QComboBox::currentIndexChanged, this, [this, i](int k) {
        if (k >= 0 && k < static_cast<int>(fields_[i].choices.size()))
          apply(i, fields_[i].choices[static_cast<size_t>(k)]);
      });
      return c;
    }
  }
  return new QWidget(this);
}

void OptionsForm::refresh() {
  for (size_t i = 0; i < fields_.size(); ++i) {
    const FormValue v = fields_[i].get();
    QWidget* e = editors_[i];
    const QSignalBlocker block(e);
    if (auto* d = qobject_cast<QDoubleSpinBox*>(e)) {
      d->setValue(std::get<double>(v));
    } else if (auto* s = qobject_cast<QSpinBox*>(e)) {
      s->setValue(toInt(static_cast<double>(std::get<long long>(v))));
    } else if (auto* c = qobject_cast<QCheckBox*>(e)) {
      c->setChecked(std::get<bool>(v));
    } else if (auto* b = qobject_cast<QComboBox*>(e)) {
      const auto& ch = fields_[i].choices;
      const auto it = std::find(ch.begin(), ch.end(), std::get<std::string>(v));
      b->setCurrentIndex(it == ch.end() ? -1 : static_cast<int>(it - ch.begin()));
    }
  }
  validate();
}

void OptionsForm::apply(size_t i, const FormValue& v) {
  fields_[i].set(v);
  validate();
  emit edited();
}

void OptionsForm::validate() {
  error_ = QString::fromStdString(check_());
  for (size_t i = 0; i < fields_.size(); ++i) {
    const FormField& f = fields_[i];
    const bool bad = !error_.isEmpty() && f.implicated && f.implicated();
    marked_[i] = bad;
    editors_[i]->setStyleSheet(bad ? kInvalidStyle : "");
    editors_[i]->setToolTip(bad ? error_ : f.tooltip);
    form_->setRowVisible(static_cast<int>(i), !f.shown || f.shown());
  }
  message_->setText(error_);
  message_->setVisible(!error_.isEmpty());
}

bool OptionsForm::marked(const std::string& key) const {
  for (size_t i = 0; i < fields_.size(); ++i)
    if (fields_[i].key == key) return marked_[i];
  return false;
}

bool OptionsForm::shown(const std::string& key) const {
  for (size_t i = 0; i < fields_.size(); ++i)
    if (fields_[i].key == key) return !fields_[i].shown || fields_[i].shown();
  return true;
}

QWidget* OptionsForm::editor(const std::string& key) const {
  for (size_t i = 0; i < fields_.size(); ++i)
    if (fields_[i].key == key) return editors_[i];
  return nullptr;
}

std::string OptionsForm::fingerprint() const {
  std::string out;
  for (const FormField& f : fields_) out += f.key + "=" + formValueText(f.get()) + "\n";
  return out;
}

}  // namespace hl
