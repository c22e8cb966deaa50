#pragma once
// Option presets: small YAML files that set fields of HomingOptions (resources/presets/).
//
//   hl::HomingOptions o = hl::loadPreset("resources/presets/table-4.1.yaml");
//   hl::applyPreset(user_file, o);            // later files override earlier ones
//   hl::applyNamedPreset("table-4.1", o);     // a built-in preset by name, or a file path
//
// Format (version 1):
//   format: hominglab-preset
//   version: 1
//   name: table-4.1
//   description: free text
//   hsv:                  # one section per method (gradient: all grad-* methods)
//     tol_deg: 15         # keys ending _deg are degrees, _m metres; others plain numbers,
//     g_a: 0.9            # integers, booleans or names (stop_rule: both-within | paper)
// Unknown sections or keys, wrong types and values the options' check() rejects throw
// hl::DatasetError naming the file, the line and the field (e.g. "rhsv.g_c").

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "homing/homing_options.h"

namespace hl {

void applyPreset(const std::filesystem::path& file, HomingOptions& options);
HomingOptions loadPreset(const std::filesystem::path& file);  // applied to the defaults
// Same, from text; `file` only names the source in errors.
void applyPresetText(const std::string& text, const std::filesystem::path& file, HomingOptions& options);

// The presets shipped in resources/presets, compiled in: name ("table-4.1") -> YAML text.
const std::map<std::string, std::string>& builtinPresets();
// "options preset: a built-in name (table-4.1, table-4.1-printed) or a preset file", from the
// built-in table: the one help text of every --preset option.
std::string presetHelp();
// `name_or_file` is a built-in preset's name or a path to a preset file.
void applyNamedPreset(const std::string& name_or_file, HomingOptions& options);

// Keys older presets may hold that no option reads any more (rigid.threshold_m and
// rigid.threshold_per_m): accepted, checked to be single values, and ignored.
bool isRetiredPresetKey(const std::string& section_key);

// "section.key" of every field a preset may set (documentation, tests, GUI forms).
std::vector<std::string> presetKeys();

}  // namespace hl
