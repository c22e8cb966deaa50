// hominglab-cli experiment NAME [options] --out DIR: one of the papers' experiments from the
// registry of core/eval (eval/experiments.h). Each experiment's options become --flags here;
// the results (CSV, JSON, SVG) are computed first and written last, each file atomically, so
// an interrupted run (Ctrl-C: exit 130) writes nothing.
#include <deque>
#include <mutex>
#include <ostream>

#include "commands.h"
#include "eval/experiments.h"
#include "parse.h"

namespace hl::cli {

namespace {

void listExperiments(std::ostream& o) {
  o << "usage: hominglab-cli experiment NAME [options] --out DIR   (NAME --help for its options)\n\nexperiments:\n";
  for (const auto& e : experiments()) o << "  " << e.name << "  " << e.summary << "\n";
}

}  // namespace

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
  bool quiet = false;
  std::deque<std::string> values;  // stable addresses for CLI11's bindings
  std::deque<bool> flags;
  for (const auto& o : e->options) {
    if (o.flag) {
      flags.push_back(false);
      app.add_flag("--" + o.name, flags.back(), o.help);
    } else {
      values.push_back(o.default_value);
      app.add_option("--" + o.name, values.back(), o.help)->capture_default_str();
    }
  }
  app.add_option("--out,-o", out_dir, "output folder (created if needed)")->required();
  app.add_option("--threads", threads, "worker threads (0 = all cores); results do not depend on it")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--quiet,-q", quiet, "no progress on stderr");
  std::vector<std::string> sub(args.begin() + 1, args.end());
  sub[0] = app.get_name();
  if (auto rc = parseArgs(app, sub, io)) return *rc;

  try {
    ExperimentArgs a;
    a.threads = threads;
    size_t vi = 0, fi = 0;
    for (const auto& o : e->options) a.values[o.name] = o.flag ? (flags[fi++] ? "true" : "false") : values[vi++];
    std::mutex progress_mutex;
    int last_percent = -1;
    const JobContext ctx(io.cancel, [&](double f, std::string_view what) {
      if (quiet) return;
      std::lock_guard<std::mutex> lock(progress_mutex);
      const int percent = static_cast<int>(f * 100);
      if (percent == last_percent) return;
      last_percent = percent;
      io.err << "\r" << name << ": " << percent << " % (" << what << ")      " << std::flush;
    });
    const ExperimentOutput out = e->run(a, ctx);
    if (!quiet) io.err << "\n";
    ctx.throwIfCancelled();
    writeExperimentOutput(out_dir, out);
    io.out << out.summary << "wrote " << out.files.size() << " files to " << out_dir << "\n";
    return kExitOk;
  } catch (const Cancelled&) {
    io.err << "\ninterrupted: nothing written to " << out_dir << "\n";
    return kExitInterrupted;
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
