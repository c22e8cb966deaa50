#pragma once
// The option table of HomingOptions: every field a preset may set, one row each (name, type,
// unit, range, help, source), read and written in both directions. Preset files
// (preset.cpp), the GUI's options form, `--set hsv.g_a=0.8`, JSON and the options reference
// all use these rows, so a new option needs exactly one new row.
//
//   for (const hl::PresetField& f : hl::presetFields()) show(f.name(), f.kind, f.help);
//   std::string g = hl::presetValue(o, "rhsv.g_c");             // "0.5"
//   hl::setPresetValue(o, "hsv.tol_deg", "20");                  // degrees in, radians stored
//   hl::OptionValue v = field.get(o);  field.set(o, 0.8);        // typed, struct units
//   std::string text = hl::presetText(o, "mine", "tuned gains"); // a whole preset file
//
// Units: files (and presetValue/setPresetValue) write Degrees fields in degrees; the typed
// get/set use the struct's own unit, radians. Metres fields are metres in both.
// Round trip: presetValue gives the shortest text that reads back to the identical double
// (degrees: the shortest decimal d with deg2rad(d) == the stored radians, exact for every
// value reachable from a decimal number of degrees, which is every value a file or a form sets).

#include <string>
#include <vector>

#include "homing/homing_options.h"
#include "util/option_table.h"

namespace hl {

using PresetField = OptionField<HomingOptions>;

// Each section's fields are contiguous; a section is a method's options section
// (MethodInfo::options), "gradient" serving grad-aw, grad-nw and grad-kw.
const OptionTable<HomingOptions>& presetFields();
// The distinct sections in table order: "hsv", "rhsv", ..., "gradient", "rigid".
std::vector<std::string> presetSections();
// Throws std::invalid_argument for an unknown "section.key".
const PresetField& presetField(const std::string& section_key);

// check() of the options one section sets ("gradient": GradientOptions::check()).
std::string checkPresetSection(const std::string& section, const HomingOptions& o);

// The field's value as a preset file writes it; throws std::invalid_argument for an unknown
// "section.key".
std::string presetValue(const HomingOptions& o, const std::string& section_key);
// Sets one field from its text. Bad text throws hl::DatasetError naming the field (file
// "option", line 0), an unknown field std::invalid_argument. Only the field's type is checked
// here, not the section's check(): a form may pass through invalid states, a file may not.
void setPresetValue(HomingOptions& o, const std::string& section_key, const std::string& text);

// "hsv{g_a=0.9;...}": every option of the method's section, the part of a field run's
// fingerprint a method contributes (changing another method's options keeps a journal valid).
// Throws std::invalid_argument for an unknown method.
std::string methodOptionsFingerprint(const std::string& method, const HomingOptions& o);

// A complete preset file (format, version, name, description and every field, grouped by
// section) such that applyPresetText(presetText(o, ...)) on the defaults reproduces `o`
// exactly, provided o.check() passes (the file reader rejects invalid sections).
std::string presetText(const HomingOptions& o, const std::string& name, const std::string& description);

}  // namespace hl
