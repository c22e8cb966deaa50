#include "util/option_json.h"

#include "util/csv.h"
#include "util/yaml_util.h"

namespace hl {

nlohmann::ordered_json optionsJson(const OptionValues& values) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [f, v] : values) {
    nlohmann::ordered_json& slot = j[f->section][f->key];
    if (const double* d = std::get_if<double>(&v)) {
      // Degrees as the file writes them, so the number reads back to the identical radians.
      slot = f->kind == OptionKind::Degrees ? *parseNumber(formatOptionValue(*f, v)) : *d;
    } else if (const long long* i = std::get_if<long long>(&v)) {
      slot = *i;
    } else if (const bool* b = std::get_if<bool>(&v)) {
      slot = *b;
    } else {
      slot = std::get<std::string>(v);
    }
  }
  return j;
}

std::string optionJsonText(const nlohmann::ordered_json& v, const std::filesystem::path& file,
                           const std::string& field) {
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return formatNumber(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  throw DatasetError(file, 0, field, "expected a number, true/false or a name, got " + v.dump());
}

}  // namespace hl
