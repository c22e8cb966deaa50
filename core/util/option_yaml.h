#pragma once
// Options as YAML mappings ({section: {key: value}}), from the same tables as flags and JSON
// (option_table.h): preset files read through here, with errors naming the file, the line
// and the field; optionsYamlText (option_table.h) writes them.
//
//   const hl::YamlCtx y{file};
//   hl::applyOptionsYaml(table, y.parse(text), y, o);   // o changes only if all of it is valid

#include <functional>
#include <string>

#include "util/option_table.h"
#include "util/yaml_util.h"

namespace hl {

template <class T>
struct OptionYamlRules {
  std::function<bool(const std::string& key)> skip;                        // top-level keys that are no section
  std::function<bool(const std::string& name)> retired;                    // "section.key" read but ignored
  std::function<std::string(const std::string& section, const T&)> check;  // after each section: "" or why not
  std::string unknown_section = "unknown section";                         // the message for one not in the table
};

template <class T>
void applyOptionsYaml(const OptionTable<T>& table, const YAML::Node& root, const YamlCtx& y, T& options,
                      const OptionYamlRules<T>& rules = {}) {
  if (!root.IsMap()) y.fail(root, "", "expected a mapping at the top level");
  T o = options;  // all or nothing
  for (const auto& kv : root) {
    const std::string section = kv.first.as<std::string>();
    if (rules.skip && rules.skip(section)) continue;
    bool known = false;
    for (const auto& f : table) known = known || f.section == section;
    if (!known) y.fail(kv.first, section, rules.unknown_section);
    if (!kv.second.IsMap()) y.fail(kv.second, section, "expected a mapping of option keys");
    for (const auto& entry : kv.second) {
      const std::string field = section + "." + entry.first.as<std::string>();
      const OptionField<T>* f = findOption(table, field);
      const bool retired = !f && rules.retired && rules.retired(field);
      if (!f && !retired) y.fail(entry.first, field, "unknown option");
      if (!entry.second.IsScalar())
        y.fail(entry.second, field, "expected a single value (a number, true/false or a name)");
      if (retired) continue;
      f->set(o, parseOptionValue(*f, entry.second.Scalar(), y.file, y.lineOf(entry.second)));
    }
    if (rules.check)
      if (const std::string e = rules.check(section, o); !e.empty()) y.fail(kv.first, section, e);
  }
  options = o;
}

}  // namespace hl
