#pragma once
// One typed description of every field of an options struct: the single source that preset
// and options files (YAML), run/result JSON, CLI flags, GUI forms, fingerprints and the
// options reference (docs/options.md) are generated from, so a new option is one new row.
//
//   const hl::OptionTable<hl::MatchOptions>& t = hl::matchOptionTable();
//   for (const auto& f : t) show(f.name(), f.kind, f.help, f.source);   // "match.ratio", ...
//   hl::setOptionText(t, o, "match.ratio", "0.8");                      // as a file writes it
//   std::string text = hl::optionText(t, o, "match.ratio");             // "0.8"
//   std::string key = hl::optionsFingerprint(t, o);                     // every field that applies
//
// Units: Degrees fields are stored in radians and written in degrees (their keys end in
// _deg); every other kind is written in the struct's own unit. Text round trips exactly:
// numbers are written as the shortest text that reads back to the same double.

#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace hl {

// Text: any string the field's own setter accepts (a list "a,b", a size "160x120", a path).
enum class OptionKind { Number, Degrees, Metres, Integer, Flag, Choice, Text };
std::string toString(OptionKind k);  // "number", "degrees", "metres", "integer", "flag", "choice", "text"

// double for Number, Degrees (radians) and Metres, long long for Integer, bool for Flag, the
// choice's name for Choice, the text for Text.
using OptionValue = std::variant<double, long long, bool, std::string>;

// What a field is, independent of the struct it lives in.
struct OptionSpec {
  std::string section, key;  // "match", "ratio": files, JSON and --set section.key=value
  OptionKind kind = OptionKind::Number;
  std::vector<std::string> choices;  // Choice only, in the enum's order
  long long min = std::numeric_limits<long long>::min(), max = std::numeric_limits<long long>::max();  // Integer
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();  // Number
  std::string unit;    // shown after values: "px", "m per m", "" (Degrees and Metres imply theirs)
  std::string help;    // one line: what it does
  std::string source;  // where the default comes from: "Fang & Lyons 2018, Table 4.1", "OpenCV"
  std::string flag;    // CLI11 name of its dedicated flag ("--ratio", "--mutual,!--no-mutual"), "" = --set only
  std::string label;   // GUI label, "" = the key without its unit suffix

  std::string name() const { return section + "." + key; }
  std::string displayUnit() const;  // "°" for Degrees, "m" for Metres, else unit
};

// A row of a table: the spec plus typed access in the struct's units.
template <class T>
struct OptionField : OptionSpec {
  std::function<OptionValue(const T&)> get;
  // Throws std::invalid_argument naming the field for the wrong alternative, a value outside
  // the spec's range or a name not in choices.
  std::function<void(T&, const OptionValue&)> set;
  // Whether the field matters for this value (SIFT fields only when a SIFT extractor is
  // chosen); null = always. GUI forms hide, fingerprints skip fields that do not apply.
  std::function<bool(const T&)> applies;
  bool appliesTo(const T& o) const { return !applies || applies(o); }
};

template <class T>
using OptionTable = std::vector<OptionField<T>>;

// Parses one value as a file writes it (degrees for Degrees); errors are hl::DatasetError(file,
// line, name(), message), e.g. "expected a finite number, got 'x'".
OptionValue parseOptionValue(const OptionSpec& f, const std::string& text, const std::filesystem::path& file, int line);
// The value as a file writes it: "15", "0.9", "true", "median".
std::string formatOptionValue(const OptionSpec& f, const OptionValue& v);
// Throws std::invalid_argument naming the field unless v is the kind's alternative, inside its
// range and (Choice) one of its choices.
void checkOptionValue(const OptionSpec& f, const OptionValue& v);

// The shortest decimal degrees that read back (deg2rad) to exactly these radians: what a file
// writes for a Degrees field.
std::string formatDegreesExact(double radians);

// "a, b, c": the names of a table's fields, for "unknown option" messages.
std::string joinNames(const std::vector<std::string>& names);

template <class T>
const OptionField<T>* findOption(const OptionTable<T>& t, const std::string& name) {
  for (const auto& f : t)
    if (f.name() == name) return &f;
  return nullptr;
}

template <class T>
const OptionField<T>& option(const OptionTable<T>& t, const std::string& name) {
  if (const auto* f = findOption(t, name)) return *f;
  throw std::invalid_argument("unknown option '" + name + "'");
}

template <class T>
std::string optionText(const OptionTable<T>& t, const T& o, const std::string& name) {
  const auto& f = option(t, name);
  return formatOptionValue(f, f.get(o));
}

// Sets one field from its text; bad text throws hl::DatasetError naming the field (file
// `origin`), an unknown name std::invalid_argument. Only the field's own type and range are
// checked, not the struct's check(): a form may pass through invalid states, a file may not.
template <class T>
void setOptionText(const OptionTable<T>& t, T& o, const std::string& name, const std::string& text,
                   const std::filesystem::path& origin = "option") {
  const auto& f = option(t, name);
  f.set(o, parseOptionValue(f, text, origin, 0));
}

// (spec, value) of every field, or only of those that apply: what the writers below take.
using OptionValues = std::vector<std::pair<const OptionSpec*, OptionValue>>;
template <class T>
OptionValues optionValues(const OptionTable<T>& t, const T& o, bool only_applicable = false) {
  OptionValues out;
  for (const auto& f : t)
    if (!only_applicable || f.appliesTo(o)) out.emplace_back(&f, f.get(o));
  return out;
}

// "section.key=value;" of each, in order: a canonical fingerprint.
std::string fingerprintText(const OptionValues& values);
template <class T>
std::string optionsFingerprint(const OptionTable<T>& t, const T& o) {
  return fingerprintText(optionValues(t, o, true));
}

// YAML text, one block per section: "section:\n  key: value\n".
std::string optionsYamlText(const OptionValues& values);

// A markdown table of the fields (name, type, default, unit, range, help, source), the
// defaults being `values`' (docs/options.md).
std::string optionsMarkdown(const OptionValues& values);

}  // namespace hl
