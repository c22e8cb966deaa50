// hominglab-cli experiment NAME [options] --out DIR: one of the papers' experiments from the
// registry of core/eval (experiments/experiments.h). Each experiment's options become --flags here;
// the results (CSV, JSON, SVG) are computed first and written last, each file atomically, so
// an interrupted run (Ctrl-C: exit 130) writes no results. Experiments made of trials keep a
// journal of finished trials in the output folder: rerunning the same command resumes, and
// --shard K/N runs every N-th trial and writes a shard file for `hominglab-cli merge`.
#include <deque>
#include <mutex>
#include <ostream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "experiments/experiment_options.h"
#include "experiments/experiments.h"
#include "jobs/parallel.h"
#include "parse.h"
#include "progress.h"
#include "util/atomic_file.h"
#include "util/journal.h"

namespace hl::cli {

namespace {

void listExperiments(std::ostream& o) {
  o << "usage: hominglab-cli experiment NAME [options] --out DIR   (NAME --help for its options)\n\nexperiments:\n";
  for (const auto& e : experiments()) o << "  " << e.name << "  " << e.summary << "\n";
}

std::string resultJson(const std::string& name, const std::string& out_dir, const ExperimentOutput& out) {
  return experimentOutputJson(out, {{"experiment", name}, {"out", out_dir}});
}

}  // namespace

std::string experimentOutputJson(const ExperimentOutput& out, nlohmann::json head) {
  nlohmann::json files = nlohmann::json::array(), result = nullptr;
  for (const auto& f : out.files) {
    files.push_back(f.name);
    // Each experiment writes one JSON file, its result.
    if (result.is_null() && f.name.size() > 5 && f.name.compare(f.name.size() - 5, 5, ".json") == 0)
      result = nlohmann::json::parse(f.content);
  }
  head["files"] = files;
  head["result"] = result;
  return jsonText(head);
}

int runExperiment(const std::vector<std::string>& args, Io io) {
  if (args.size() < 2) {
    io.err << "experiment: missing NAME\n";
    listExperiments(io.err);
    return kExitBadInput;
  }
  const std::string name = args[1];
  if (name == "--help" || name == "-h" || name == "help") {
    listExperiments(io.out);
    return kExitOk;
  }
  const Experiment* e = findExperiment(name);
  if (!e) {
    io.err << "experiment: unknown experiment '" << name << "'; known: " << experimentNames() << "\n";
    return kExitBadInput;
  }

  CLI::App app{e->summary + "\nWrites its CSV, JSON and SVG files into --out; an interrupted run writes nothing."};
  app.name(args[0] + " " + name);
  std::string out_dir;
  int threads = 0;
  bool quiet = false, json = false;
  std::deque<std::string> values;  // stable addresses for CLI11's bindings
  std::deque<bool> flags;
  for (const auto& [spec, value] : e->options) {
    const std::string help = experimentOptionHelp(*spec);
    if (spec->kind == OptionKind::Flag) {
      flags.push_back(false);
      app.add_flag("--" + spec->key, flags.back(), help);
    } else {
      values.push_back(formatOptionValue(*spec, value));
      const OptionKind k = spec->kind;
      app.add_option("--" + spec->key, values.back(), help)
          ->capture_default_str()
          ->type_name(k == OptionKind::Integer  ? "INT"
                      : k == OptionKind::Choice ? "NAME"
                      : k == OptionKind::Text   ? "TEXT"
                                                : "NUMBER");
    }
  }
  app.add_option("--out,-o", out_dir, "output folder (created if needed)")->required();
  app.add_option("--threads", threads, "worker threads (0 = all cores); results do not depend on it")
      ->capture_default_str()
      ->check(CLI::Range(0, 4096));  // the bound the option tables use: a short message
  app.add_flag("--quiet,-q", quiet, "no progress on stderr");
  app.add_flag("--json", json, "print what was written and the result's JSON file instead of the summary table");
  std::string shard_text;
  bool restart = false;
  if (e->byUnits()) {
    app.add_option(
        "--shard", shard_text,
        "K/N: run only trials k with k mod N = K-1 and write " + name + "-shard-K-of-N.json for `hominglab-cli merge`");
    app.add_flag("--restart", restart, "discard the journal of an earlier interrupted run instead of resuming it");
  }
  std::vector<std::string> sub(args.begin() + 1, args.end());
  sub[0] = app.get_name();
  if (auto rc = parseArgs(app, sub, io)) return *rc;

  try {
    const ThreadBudget budget(threads);
    ExperimentArgs a;
    a.threads = threads;
    size_t vi = 0, fi = 0;
    for (const auto& [spec, value] : e->options)
      a.values[spec->key] = spec->kind == OptionKind::Flag ? (flags[fi++] ? "true" : "false") : values[vi++];
    Progress progress(name, io, quiet);
    const JobContext ctx(io.cancel, progress.fn());
    if (!e->byUnits()) {
      const ExperimentOutput out = runExperiment(*e, a, nullptr, ctx);
      progress.done();
      ctx.throwIfCancelled();
      writeExperimentOutput(out_dir, out);
      io.out << (json ? resultJson(name, out_dir, out)
                      : out.summary + "wrote " + std::to_string(out.files.size()) + " files to " + out_dir + "\n");
      return kExitOk;
    }
    int shard = 0, shards = 1;
    if (!shard_text.empty()) {
      const auto [k, n] = parseShard(shard_text, "--shard");
      shard = k - 1;
      shards = n;
    }
    const std::string stem =
        shards > 1 ? name + "-shard-" + std::to_string(shard + 1) + "-of-" + std::to_string(shards) : name;
    const int units = e->units(a);  // checks the options before anything is written
    const std::filesystem::path journal_path = std::filesystem::path(out_dir) / ("." + stem + ".journal");
    if (restart) std::filesystem::remove(journal_path);
    Journal journal(journal_path, e->name + " " + argsJson(a));
    if (journal.resumed() > 0 && !quiet)
      io.err << name << ": resuming, " << journal.resumed() << " of " << units << " units already done ("
             << journal_path.string() << ")\n";
    if (shards > 1) {
      const std::string text = runExperimentShard(*e, a, shard, shards, &journal, ctx);
      progress.done();
      const std::filesystem::path file = std::filesystem::path(out_dir) / (stem + ".json");
      writeFileAtomic(file, text);
      journal.remove();
      if (json)
        io.out << jsonText({{"experiment", name}, {"shard", shard + 1}, {"shards", shards}, {"file", file.string()}});
      else
        io.out << "wrote shard " << shard + 1 << "/" << shards << " to " << file.string()
               << "; join all shards with: hominglab-cli merge --out DIR SHARD_FILES...\n";
      return kExitOk;
    }
    const ExperimentOutput out = runExperiment(*e, a, &journal, ctx);
    progress.done();
    writeExperimentOutput(out_dir, out);
    journal.remove();
    io.out << (json ? resultJson(name, out_dir, out)
                    : out.summary + "wrote " + std::to_string(out.files.size()) + " files to " + out_dir + "\n");
    return kExitOk;
  } catch (const Cancelled&) {
    if (e->byUnits())
      io.err << "interrupted: no results written to " << out_dir
             << "; finished trials are journalled there, rerun the same command to resume\n";
    else
      io.err << "interrupted: nothing written to " << out_dir << "\n";
    return kExitInterrupted;
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
