#pragma once
// Every field a preset may set, as one typed table read and written in both directions: preset
// files (preset.cpp) parse through it, and the GUI's options form and the text round trip
// below use the same entries, so a new option needs exactly one new row.
//
//   for (const hl::PresetField& f : hl::presetFields()) show(f.section, f.key, f.kind);
//   std::string g = hl::presetValue(o, "rhsv.g_c");             // "0.5"
//   hl::setPresetValue(o, "hsv.tol_deg", "20");                  // degrees in, radians stored
//   hl::PresetFieldValue v = field.get(o);  field.set(o, 0.8);   // typed, struct units
//   std::string text = hl::presetText(o, "mine", "tuned gains"); // a whole preset file
//
// Units: the file (and presetValue/setPresetValue) writes Degrees fields in degrees; the typed
// get/set use the struct's own unit, radians. Metres fields are metres in both.
// Round trip: presetValue gives the shortest text that reads back to the identical double
// (degrees: the shortest decimal d with deg2rad(d) == the stored radians, exact for every
// value reachable from a decimal number of degrees, which is every value a file or a form sets).

#include <filesystem>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "homing/homing_options.h"

namespace hl {

enum class PresetFieldKind { Number, Degrees, Metres, Integer, Flag, Choice };

// double for Number, Degrees (radians) and Metres, long long for Integer, bool for Flag, the
// choice's name for Choice.
using PresetFieldValue = std::variant<double, long long, bool, std::string>;

struct PresetField {
  std::string section, key;  // "rhsv", "tol_deg"
  PresetFieldKind kind = PresetFieldKind::Number;
  std::vector<std::string> choices;  // Choice only, in the enum's order
  int min = 0, max = 0;              // Integer only: the range a file may give
  // Typed access in the struct's units. set throws std::invalid_argument naming the field for
  // the wrong alternative, an integer outside [min, max] or a name not in choices.
  std::function<PresetFieldValue(const HomingOptions&)> get;
  std::function<void(HomingOptions&, const PresetFieldValue&)> set;

  std::string name() const { return section + "." + key; }
};

// Same order as presetKeys(); each section's fields are contiguous.
const std::vector<PresetField>& presetFields();
// The distinct sections in table order: "hsv", "rhsv", ..., "gradient", "rigid".
std::vector<std::string> presetSections();
// Throws std::invalid_argument for an unknown "section.key".
const PresetField& presetField(const std::string& section_key);

// check() of the options one section sets ("gradient": GradientOptions::check()).
std::string checkPresetSection(const std::string& section, const HomingOptions& o);

// Parses one value as a preset file does; errors are hl::DatasetError(file, line,
// "section.key", message) with the file's messages ("expected a finite number, got 'x'").
PresetFieldValue parsePresetValue(const PresetField& f, const std::string& text, const std::filesystem::path& file,
                                  int line);
// The value as a preset file writes it: "15", "0.9", "true", "median".
std::string formatPresetValue(const PresetField& f, const PresetFieldValue& v);

// The field's value as a preset file writes it; throws std::invalid_argument for an unknown
// "section.key".
std::string presetValue(const HomingOptions& o, const std::string& section_key);
// Sets one field from its text. Bad text throws hl::DatasetError naming the field (file
// "option", line 0), an unknown field std::invalid_argument. Only the field's type is checked
// here, not the section's check(): a form may pass through invalid states, a file may not.
void setPresetValue(HomingOptions& o, const std::string& section_key, const std::string& text);

// A complete preset file (format, version, name, description and every field, grouped by
// section) such that applyPresetText(presetText(o, ...)) on the defaults reproduces `o`
// exactly, provided o.check() passes (the file reader rejects invalid sections). The field
// part depends on `o` only, so the text is also a canonical fingerprint of HomingOptions.
std::string presetText(const HomingOptions& o, const std::string& name, const std::string& description);

}  // namespace hl
