#pragma once
// A form for one section of an options struct: a QFormLayout of typed editors (QDoubleSpinBox
// with unit suffix, QSpinBox, QCheckBox, QComboBox) built from field descriptions whose
// getters and setters reach into a value the caller owns. The section's check() runs after
// every edit; fields taking part in a failure are marked red with the message as tooltip, and
// the message shows under the form.
//
//   hl::PlaybackOptions value;                       // must outlive the form
//   hl::FormBinder<hl::PlaybackOptions> b(&value, [](const auto& o) { return o.features.match.check(); });
//   std::vector<hl::FormField> fields{
//       b.number("match.ratio", "Ratio", [](auto& o) -> auto& { return o.features.match.ratio; }, {}, 0, 1),
//       b.flag("match.mutual", "Mutual check", [](auto& o) -> auto& { return o.features.match.mutual; })};
//   auto* form = new hl::OptionsForm(std::move(fields), b.check());
//   connect(form, &hl::OptionsForm::edited, ...);   // value already updated
//   value = other;  form->refresh();                 // show a value set from outside
//
// "At fault": a field is marked when setting it alone back to its default (T{}) changes the
// check's message, which finds the culprit of every single-field rule and both fields of a
// cross-field rule, without the form knowing the rules.

#include <functional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <QString>
#include <QWidget>

#include "geometry/angles.h"

class QFormLayout;
class QLabel;

namespace hl {

// The typed value of one field: Number, Integer, Flag, Choice (the same alternatives as
// PresetFieldValue, so preset fields bind directly).
using FormValue = std::variant<double, long long, bool, std::string>;

enum class FormFieldKind { Number, Integer, Flag, Choice };

struct FormField {
  std::string key;  // editor's object name and settings key, e.g. "match.ratio"
  QString label;
  FormFieldKind kind = FormFieldKind::Number;
  QString suffix;                    // Number, Integer: unit shown after the value (" m", "°")
  double min = -1e6, max = 1e6;      // editor range; validity is check()'s business
  int decimals = 4;                  // Number
  double step = 0.1;                 // Number: arrow-key step
  std::vector<std::string> choices;  // Choice
  QString tooltip;                   // shown while the field is valid
  std::function<FormValue()> get;    // current value, in the shown unit
  std::function<void(const FormValue&)> set;
  std::function<bool()> implicated;  // optional: takes part in the current check() failure
  std::function<bool()> shown;       // optional: false hides the row (an option that does not apply now)
};

// Text of a value for settings and fingerprints: shortest round-trip numbers, true/false.
std::string formValueText(const FormValue& v);
// The inverse, for the field's kind; false (and *out unchanged) for a bad number, a choice not
// in the list or an integer outside [min, max].
bool parseFormValue(const FormField& f, const std::string& text, FormValue* out);

// Builds fields bound to *value (which must outlive the forms) with generic accessors
// `[](auto& o) -> auto& { return o.member; }`.
template <class T>
class FormBinder {
 public:
  using Check = std::function<std::string(const T&)>;
  FormBinder(T* value, Check check) : value_(value), check_(std::move(check)) {}

  // `get`/`set` in the shown unit over T; adds the bound closures and the at-fault probe.
  FormField bind(FormField f, std::function<FormValue(const T&)> get,
                 std::function<void(T&, const FormValue&)> set) const {
    T* v = value_;
    f.get = [v, get] { return get(*v); };
    f.set = [v, set](const FormValue& x) { set(*v, x); };
    f.implicated = [v, get, set, check = check_] {
      T probe = *v;
      set(probe, get(T{}));
      return check(probe) != check(*v);
    };
    return f;
  }
  // A double member; `degrees`: stored in radians, shown in degrees.
  template <class Ref>
  FormField number(std::string key, QString label, Ref ref, QString suffix = {}, double min = -1e6, double max = 1e6,
                   int decimals = 4, bool degrees = false) const {
    FormField f = make(std::move(key), std::move(label), FormFieldKind::Number, std::move(suffix));
    f.min = min;
    f.max = max;
    f.decimals = decimals;
    f.step = decimals >= 3 ? 0.01 : 0.1;
    return bind(
        std::move(f), [ref, degrees](const T& o) -> FormValue { return degrees ? rad2deg(ref(o)) : ref(o); },
        [ref, degrees](T& o, const FormValue& x) {
          const double d = std::get<double>(x);
          ref(o) = degrees ? deg2rad(d) : d;
        });
  }
  template <class Ref>
  FormField integer(std::string key, QString label, Ref ref, int min, int max, QString suffix = {}) const {
    FormField f = make(std::move(key), std::move(label), FormFieldKind::Integer, std::move(suffix));
    f.min = static_cast<double>(min);
    f.max = static_cast<double>(max);
    return bind(
        std::move(f), [ref](const T& o) -> FormValue { return static_cast<long long>(ref(o)); },
        [ref](T& o, const FormValue& x) {
          ref(o) = static_cast<std::remove_reference_t<decltype(ref(o))>>(std::get<long long>(x));
        });
  }
  template <class Ref>
  FormField flag(std::string key, QString label, Ref ref) const {
    FormField f = make(std::move(key), std::move(label), FormFieldKind::Flag);
    return bind(
        std::move(f), [ref](const T& o) -> FormValue { return static_cast<bool>(ref(o)); },
        [ref](T& o, const FormValue& x) { ref(o) = std::get<bool>(x); });
  }
  // A std::string member holding one of `choices`.
  template <class Ref>
  FormField choice(std::string key, QString label, Ref ref, std::vector<std::string> choices) const {
    FormField f = make(std::move(key), std::move(label), FormFieldKind::Choice);
    f.choices = std::move(choices);
    return bind(
        std::move(f), [ref](const T& o) -> FormValue { return std::string(ref(o)); },
        [ref](T& o, const FormValue& x) { ref(o) = std::get<std::string>(x); });
  }
  T* value() const { return value_; }
  // The section's check() over the bound value, for OptionsForm.
  std::function<std::string()> check() const {
    return [v = value_, c = check_] { return c(*v); };
  }

 private:
  static FormField make(std::string key, QString label, FormFieldKind kind, QString suffix = {}) {
    FormField f;
    f.key = std::move(key);
    f.label = std::move(label);
    f.kind = kind;
    f.suffix = std::move(suffix);
    return f;
  }

  T* value_;
  Check check_;
};

class OptionsForm : public QWidget {
  Q_OBJECT

 public:
  OptionsForm(std::vector<FormField> fields, std::function<std::string()> check, QWidget* parent = nullptr);

  // Editors show the bound values (without emitting edited), then the check runs again.
  void refresh();
  // The check's message now, "" when valid.
  QString error() const { return error_; }
  // True when the field is marked invalid.
  bool marked(const std::string& key) const;
  const std::vector<FormField>& fields() const { return fields_; }
  // False when the field's row is hidden (FormField::shown), true otherwise.
  bool shown(const std::string& key) const;
  // The editor of a field (also findChild by its key), nullptr if none.
  QWidget* editor(const std::string& key) const;
  // "key=value" lines of every field: equal values give equal text.
  std::string fingerprint() const;

 signals:
  // The user changed a field; its setter has run and the check has been redone.
  void edited();

 private:
  QWidget* makeEditor(size_t i);
  void apply(size_t i, const FormValue& v);
  void validate();

  std::vector<FormField> fields_;
  std::function<std::string()> check_;
  QFormLayout* form_;
  std::vector<QWidget*> editors_;
  std::vector<bool> marked_;
  QLabel* message_;
  QString error_;
};

}  // namespace hl
