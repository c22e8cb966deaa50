#include "experiments/experiments.h"
#include "experiments/experiment_options.h"

#include <stdexcept>

#include "experiments/bearing_only/bearing_only_fields_experiment.h"
#include "experiments/holistic/holistic_sweep_experiment.h"
#include "experiments/omni_structure/omni_structure_experiment.h"
#include "experiments/playback/rhsv_experiments.h"
#include "util/csv.h"

namespace hl {

const std::vector<Experiment>& experiments() {
  static const std::vector<Experiment> kAll = {bearingOnlyFieldsExperiment(), rhsvTiltExperiment(),
                                               rhsvClutterExperiment(), omniStructureExperiment(),
                                               holisticSweepExperiment()};
  return kAll;
}

const Experiment* findExperiment(const std::string& name) {
  for (const auto& e : experiments())
    if (e.name == name) return &e;
  return nullptr;
}

std::string experimentNames() {
  std::string s;
  for (const auto& e : experiments()) s += (s.empty() ? "" : ", ") + e.name;
  return s;
}

ExperimentArgs defaultArgs(const Experiment& e) {
  ExperimentArgs a;
  for (const auto& [spec, value] : e.options) a.values[spec->key] = formatOptionValue(*spec, value);
  return a;
}

std::string ExperimentArgs::text(const std::string& name) const {
  const auto it = values.find(name);
  if (it == values.end()) throw std::invalid_argument("--" + name + ": option not set");
  return it->second;
}

long long ExperimentArgs::integer(const std::string& name, long long min, long long max) const {
  const std::string t = text(name);
  const auto v = parseInteger(t);
  if (!v) throw std::invalid_argument("--" + name + ": '" + t + "' is not an integer");
  if (*v < min || *v > max)
    throw std::invalid_argument("--" + name + ": " + t + " is outside [" + std::to_string(min) + ", " +
                                std::to_string(max) + "]");
  return *v;
}

double ExperimentArgs::number(const std::string& name, double min, double max) const {
  const std::string t = text(name);
  const auto v = parseNumber(t);
  if (!v) throw std::invalid_argument("--" + name + ": '" + t + "' is not a number");
  if (*v < min || *v > max) throw std::invalid_argument("--" + name + ": " + t + " is out of range");
  return *v;
}

bool ExperimentArgs::flag(const std::string& name) const {
  const std::string t = text(name);
  if (t == "true") return true;
  if (t == "false") return false;
  throw std::invalid_argument("--" + name + ": '" + t + "' is not true or false");
}

std::vector<std::string> ExperimentArgs::list(const std::string& name) const {
  try {
    return parseItemList(text(name));
  } catch (const std::invalid_argument& e) {
    if (values.count(name) == 0) throw;
    throw std::invalid_argument("--" + name + ": " + e.what());
  }
}

std::string experimentOptionHelp(const OptionSpec& f) {
  const std::string u = f.kind == OptionKind::Degrees ? "deg" : f.displayUnit();
  std::string h = u.empty() ? f.help : u + ", " + f.help;
  if (f.kind == OptionKind::Choice && f.help.find(f.choices.front()) == std::string::npos)
    h += " (" + joinNames(f.choices) + ")";
  if (!f.source.empty()) h += " [" + f.source + "]";
  return h;
}

}  // namespace hl
