#pragma once
// The papers' experiments by name (EVALUATION.md "The papers' experiments"), for
// `hominglab-cli experiment NAME` and any other front end. Each experiment declares its
// options (the CLI turns them into --flags), reads them from ExperimentArgs, runs under a
// JobContext (cancellable, with progress) and returns its files and a summary.
//
//   const hl::Experiment* e = hl::findExperiment("bon-fields");      // nullptr if unknown
//   hl::ExperimentArgs a = hl::defaultArgs(*e);  a.values["trials"] = "40";
//   hl::ExperimentOutput out = e->run(a, ctx);                       // throws hl::Cancelled
//   hl::writeExperimentOutput("results", out);
//
// Adding one: write `Experiment myExperiment()` in its own file of core/eval (see
// bon_fields_experiment.h) and append it to the list in experiments.cpp.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "eval/experiment_output.h"
#include "jobs/progress.h"

namespace hl {

struct ExperimentOption {
  std::string name;           // without dashes, e.g. "trials" (the CLI's --trials)
  std::string default_value;  // as text; for a flag "false"
  std::string help;           // one line
  bool flag = false;          // a switch without a value ("true" when given)
};

// One run's option values as text, converted (and checked) on access. Errors name the option.
struct ExperimentArgs {
  std::map<std::string, std::string> values;  // option name -> text
  int threads = 0;                            // worker threads (0 = all cores)

  std::string text(const std::string& name) const;  // throws std::invalid_argument if absent
  long long integer(const std::string& name, long long min, long long max) const;
  double number(const std::string& name, double min, double max) const;
  bool flag(const std::string& name) const;  // "true"/"false"
  // Comma-separated items, spaces trimmed; an empty text gives no items; an empty item throws.
  std::vector<std::string> list(const std::string& name) const;
};

struct Experiment {
  std::string name;     // e.g. "bon-fields"
  std::string summary;  // one line: what it reproduces
  std::vector<ExperimentOption> options;
  std::function<ExperimentOutput(const ExperimentArgs&, const JobContext&)> run;
};

const std::vector<Experiment>& experiments();
const Experiment* findExperiment(const std::string& name);
std::string experimentNames();  // "bon-fields, ..." for messages

// Every declared option at its default value.
ExperimentArgs defaultArgs(const Experiment& e);

}  // namespace hl
