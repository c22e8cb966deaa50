#pragma once
// Options as JSON, from the same tables as files and flags (option_table.h): run.json and
// result files record the options that made them, and a recorded object reads back.
//
//   nlohmann::ordered_json j = hl::optionsJson(hl::optionValues(table, o));  // {"match": {"ratio": 0.6, ...}}
//   hl::applyOptionsJson(table, j, "run.json", o);                           // the inverse
//
// Numbers are JSON numbers in the file's units (degrees for Degrees fields), flags booleans,
// choices strings; a section or key the table does not know is an error naming the file and
// the field, as is a value of the wrong type.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "util/errors.h"
#include "util/option_table.h"

namespace hl {

nlohmann::ordered_json optionsJson(const OptionValues& values);

// The text a file would hold for one JSON value (a number, a boolean or a string); throws
// hl::DatasetError(file, 0, field) for other types.
std::string optionJsonText(const nlohmann::ordered_json& v, const std::filesystem::path& file,
                           const std::string& field);

// Sets every field `j` names ({"section": {"key": value}}); only sections the table has are
// read when `other_sections_ok`, else an unknown section is an error too.
template <class T>
void applyOptionsJson(const OptionTable<T>& table, const nlohmann::ordered_json& j, const std::filesystem::path& file,
                      T& o, bool other_sections_ok = false) {
  if (!j.is_object()) throw DatasetError(file, 0, "", "expected an object of option sections");
  for (const auto& [section, keys] : j.items()) {
    bool known = false;
    for (const auto& f : table) known = known || f.section == section;
    if (!known) {
      if (other_sections_ok) continue;
      throw DatasetError(file, 0, section, "unknown option section");
    }
    if (!keys.is_object()) throw DatasetError(file, 0, section, "expected an object of options");
    for (const auto& [key, value] : keys.items()) {
      const std::string name = section + "." + key;
      const auto* f = findOption(table, name);
      if (!f) throw DatasetError(file, 0, name, "unknown option");
      f->set(o, parseOptionValue(*f, optionJsonText(value, file, name), file, 0));
    }
  }
}

}  // namespace hl
