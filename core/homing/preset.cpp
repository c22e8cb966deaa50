#include "homing/preset.h"

#include <fstream>
#include <sstream>

#include "homing/preset_fields.h"
#include "util/errors.h"
#include "util/option_yaml.h"
#include "util/yaml_util.h"

namespace hl {

bool isRetiredPresetKey(const std::string& section_key) {
  // rigid read HSV's inlier thresholds but never used them (its RANSAC gates by covariance).
  return section_key == "rigid.threshold_m" || section_key == "rigid.threshold_per_m";
}

std::vector<std::string> presetKeys() {
  std::vector<std::string> keys;
  for (const auto& f : presetFields()) keys.push_back(f.name());
  return keys;
}

void applyPresetText(const std::string& text, const std::filesystem::path& file, HomingOptions& options) {
  const YamlCtx y{file};
  const YAML::Node root = y.parse(text);
  if (!root.IsMap()) y.fail(root, "", "expected a mapping at the top level");
  const std::string format = y.text(y.required(root, "format", "format"), "format");
  if (format != "hominglab-preset")
    y.fail(root["format"], "format", "expected 'hominglab-preset', got '" + format + "'");
  const int version = y.integer(y.required(root, "version", "version"), "version", 1, 1000);
  if (version != 1)
    y.fail(root["version"], "version", "unsupported version " + std::to_string(version) + " (this build reads 1)");
  OptionYamlRules<HomingOptions> rules;
  rules.skip = [](const std::string& k) {
    return k == "format" || k == "version" || k == "name" || k == "description";
  };
  rules.retired = isRetiredPresetKey;
  rules.check = checkPresetSection;
  rules.unknown_section = "unknown section (expected a method name or 'gradient')";
  applyOptionsYaml(presetFields(), root, y, options, rules);
}

void applyPreset(const std::filesystem::path& file, HomingOptions& options) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DatasetError(file, 0, "", "cannot open preset file");
  std::ostringstream ss;
  ss << in.rdbuf();
  applyPresetText(ss.str(), file, options);
}

std::string presetHelp() {
  std::string names;
  for (const auto& [name, text] : builtinPresets()) names += (names.empty() ? "" : ", ") + name;
  return "options preset: a built-in name (" + names + ") or a preset file";
}

void applyNamedPreset(const std::string& name_or_file, HomingOptions& options) {
  const auto& builtin = builtinPresets();
  if (auto it = builtin.find(name_or_file); it != builtin.end()) {
    applyPresetText(it->second, "preset " + name_or_file, options);
    return;
  }
  if (!std::filesystem::exists(name_or_file)) {
    std::string names;
    for (const auto& [n, text] : builtin) names += (names.empty() ? "" : ", ") + n;
    throw DatasetError(name_or_file, 0, "", "no such preset file, and not a built-in preset (" + names + ")");
  }
  applyPreset(name_or_file, options);
}

HomingOptions loadPreset(const std::filesystem::path& file) {
  HomingOptions o;
  applyPreset(file, o);
  return o;
}

}  // namespace hl
