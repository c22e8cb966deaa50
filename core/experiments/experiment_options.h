#pragma once
// An experiment's options as an option table (util/option_table.h): the registry's entries
// and the typed values read back from a run's arguments, so the CLI flags, the defaults in
// every output's JSON and docs/options.md come from one description.
//
//   const hl::OptionTable<MyOptions>& t = myOptionTable();      // section "my-experiment"
//   e.options = hl::optionValues(t, MyOptions{});                // the defaults
//   MyOptions o = hl::readExperimentOptions(t, args, MyOptions{});  // "--trials: must be ..."

#include <stdexcept>
#include <string>

#include "experiments/experiments.h"
#include "util/errors.h"
#include "util/option_table.h"

namespace hl {

// Sets every field of `t` in `o` from its text in `a`. Throws std::invalid_argument naming
// the --flag for a missing or bad value; the struct's own check() is the caller's.
template <class T>
T readExperimentOptions(const OptionTable<T>& t, const ExperimentArgs& a, T o) {
  for (const auto& f : t) {
    const std::string text = a.text(f.key);
    try {
      f.set(o, parseOptionValue(f, text, "", 0));
    } catch (const DatasetError& e) {
      throw std::invalid_argument("--" + f.key + ": " + e.message());
    } catch (const std::invalid_argument& e) {
      std::string m = e.what();
      if (m.rfind(f.name() + ": ", 0) == 0) m = m.substr(f.name().size() + 2);
      throw std::invalid_argument("--" + f.key + ": " + m);
    }
  }
  return o;
}

// The help of an experiment's flag: the row's help with its unit ("deg, ...").
std::string experimentOptionHelp(const OptionSpec& f);

}  // namespace hl
