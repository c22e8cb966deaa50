#pragma once
// Command-line flags generated from option tables (util/option_table.h): each field with a
// dedicated flag name gets that flag (help, default and range from its row), and every field
// of every table a command uses can be set by name with --set SECTION.KEY=VALUE.
//
//   OptionFlags flags;
//   flags.add(app, extractorOptionTable(), features.extractor);   // --features, --max-features, ...
//   flags.add(app, presetFields(), po.homing, /*dedicated=*/false); // --set hsv.g_a=0.8 only
//   flags.addSet(app);
//   if (auto rc = parseArgs(app, args, io)) return *rc;   // bad values are usage errors here
//   applyNamedPreset(preset, po.homing);
//   flags.apply();                                         // flags, then --set, over the preset
//
// Values are written as in files (degrees for _deg keys) and checked at parse time against the
// field's type, range and choices; the options' own check() runs in the command.

#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "util/option_table.h"

namespace CLI {
class App;
}

namespace hl::cli {

class OptionFlags {
 public:
  // The flags added to an app point into this object: it must stay where it is.
  OptionFlags() = default;
  OptionFlags(const OptionFlags&) = delete;
  OptionFlags& operator=(const OptionFlags&) = delete;

  template <class T>
  void add(CLI::App& app, const OptionTable<T>& table, T& target, bool dedicated = true) {
    for (const auto& f : table)
      bind(
          app, f, formatOptionValue(f, f.get(target)), [&f, &target](const OptionValue& v) { f.set(target, v); },
          dedicated);
  }
  // --set SECTION.KEY=VALUE, repeatable, over every field added.
  void addSet(CLI::App& app);
  // Whether the flags' help names their --set form (false where the command has no --set
  // for these fields, e.g. the load flags).
  bool mention_set = true;
  // Sets what the command line gave: dedicated flags first, then --set in command-line order.
  void apply() const;
  // Whether a field was given on the command line, by flag or --set.
  bool given(const std::string& name) const;

 private:
  struct Binding {
    const OptionSpec* spec;
    std::function<void(const OptionValue&)> set;
  };
  void bind(CLI::App& app, const OptionSpec& spec, const std::string& default_text,
            std::function<void(const OptionValue&)> set, bool dedicated);
  const Binding* find(const std::string& name) const;

  std::deque<Binding> bindings_;
  std::deque<std::optional<std::string>> given_;  // per binding: the text of its dedicated flag
  std::vector<std::string> sets_;                 // --set values, "section.key=value"
};

}  // namespace hl::cli
