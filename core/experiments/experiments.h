#pragma once
// The papers' experiments by name (docs/evaluation.md "The papers' experiments"), for
// `hominglab-cli experiment NAME` and any other front end. Each experiment describes its
// options by an option table (experiment_options.h; the CLI turns them into --flags and
// docs/options.md lists them), reads them from ExperimentArgs, runs under a JobContext
// (cancellable, with progress) and returns its files and a summary.
//
//   const hl::Experiment* e = hl::findExperiment("bon-fields");      // nullptr if unknown
//   hl::ExperimentArgs a = hl::defaultArgs(*e);  a.values["trials"] = "40";
//   hl::ExperimentOutput out = e->run(a, ctx);                       // throws hl::Cancelled
//   hl::writeExperimentOutput("results", out);
//
// Adding one: write `Experiment myExperiment()` and its option table in its family's folder of
// core/experiments (see bearing_only/bearing_only_fields_experiment.cpp) and append it to the
// list in experiments.cpp.
//
// Experiments made of independent trials declare them as units instead of a `run`: then a
// run can be resumed after a kill (finished units are journalled), split over machines
// (--shard K/N, then `hominglab-cli merge`), and parallelised over units:
//
//   e.units = [](const ExperimentArgs& a) { return 3 * int(a.integer("trials", 1, 1000)); };
//   e.run_unit = [](const ExperimentArgs& a, int unit, const JobContext& ctx) { return csvRowsOf(unit); };
//   e.report = [](const ExperimentArgs& a, const std::vector<std::string>& rows) { return outputs(rows); };
//   hl::ExperimentOutput out = hl::runExperiment(e, a, &journal, ctx);   // all units, then report

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "eval/experiment_output.h"
#include "jobs/progress.h"
#include "util/option_table.h"
#include "util/text_lists.h"  // parseItemList: ExperimentArgs::list

namespace hl {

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
  // Every option's table row (section = the experiment's name, key = the CLI's flag without
  // dashes, e.g. "trials") with its default. A Flag row is a switch without a value.
  OptionValues options;
  std::function<ExperimentOutput(const ExperimentArgs&, const JobContext&)> run;  // whole runs

  // Unit-based experiments (all three set, `run` left empty). run_unit must be deterministic
  // given (args, unit) whatever runs beside it (seed each unit from the seed and the unit
  // number) and must not use more than one thread itself; it returns the unit's rows as
  // text (the experiment's own CSV rows, no header). report gets every unit's text in unit
  // order and builds the files.
  std::function<int(const ExperimentArgs&)> units;
  std::function<std::string(const ExperimentArgs&, int unit, const JobContext&)> run_unit;
  std::function<ExperimentOutput(const ExperimentArgs&, const std::vector<std::string>& rows)> report;
  bool byUnits() const { return static_cast<bool>(units); }
};

const std::vector<Experiment>& experiments();
const Experiment* findExperiment(const std::string& name);
std::string experimentNames();  // "bon-fields, ..." for messages

// Every declared option at its default value.
ExperimentArgs defaultArgs(const Experiment& e);

// The options as a canonical JSON object text (sorted keys): what identifies a run in
// journals, shard files and the outputs' JSON.
std::string argsJson(const ExperimentArgs& a);

class Journal;

// Runs `e`: its `run`, or, for a unit-based experiment, every unit not already in the
// journal (null: none), `a.threads` units at a time, each recorded as it finishes, then
// report(). Throws hl::Cancelled (finished units stay in the journal).
ExperimentOutput runExperiment(const Experiment& e, const ExperimentArgs& a, Journal* journal, const JobContext& ctx);

// One shard of a unit-based experiment: the units u with u mod shards == shard (0-based),
// returned as a shard file's text (JSON: experiment, args, shard, shards, units' rows).
std::string runExperimentShard(const Experiment& e, const ExperimentArgs& a, int shard, int shards, Journal* journal,
                               const JobContext& ctx);
// Joins shard files (text, with their file names for errors): they must be of one
// experiment with the same args and together hold every unit exactly once. Returns the
// experiment's report. Throws std::invalid_argument naming the file that disagrees or the
// units missing. `lookup` finds the experiment by name (tests pass their own).
ExperimentOutput mergeExperimentShards(
    const std::vector<std::pair<std::string, std::string>>& files,
    const std::function<const Experiment*(const std::string&)>& lookup = findExperiment);

}  // namespace hl
