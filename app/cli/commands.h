#pragma once
// The command table of hominglab-cli. Commands live in a library so tests call them
// directly; main() only wires signals and streams.
//
//   std::ostringstream out, err;
//   int rc = hl::cli::run({"hominglab-cli", "info", "datasets/lab-stereo"}, out, err);

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "dataset/dataset.h"
#include "dataset/import_options.h"
#include "jobs/progress.h"
#include "option_flags.h"

namespace CLI {
class App;
}
namespace hl {
struct ExperimentOutput;
}

namespace hl::cli {

// Exit codes (README): 0 ok, 1 runtime error, 2 usage or bad input, 130 interrupted (main()
// turns it into 128 + the signal that interrupted the run).
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInterrupted = 130;

struct Io {
  std::ostream& out;
  std::ostream& err;
  const CancelFlag* cancel = nullptr;  // set by a terminating signal in the executable
  bool terminal = false;               // err is a terminal: progress redraws one line (progress.h)
};

int run(const std::vector<std::string>& args, Io io);

// The command table (commands.cpp). The usage text, `help CMD`, the manual pages and the bash
// completion are all generated from it, so none of them can drift from the commands.
struct CommandInfo {
  std::string name;
  std::string summary;
  std::vector<std::string> children;  // second words with their own options: experiments, benches
};
std::vector<CommandInfo> commandTable();
// What `hominglab-cli NAME [CHILD] --help` prints, made stable (stableHelp), so the manual
// pages are the same from build to build.
std::string commandHelp(const std::string& name, const std::string& child = "");
// CLI11 lists an option's "Excludes:" in memory order; this sorts each such list.
std::string stableHelp(const std::string& help);

// Subcommands (each parses its own options from the CLI11 app set up in run()).
int runInfo(const std::vector<std::string>& args, Io io);
int runSimulate(const std::vector<std::string>& args, Io io);
int runConvert(const std::vector<std::string>& args, Io io);
int runExtract(const std::vector<std::string>& args, Io io);
int runMatch(const std::vector<std::string>& args, Io io);
int runMethodTable(const std::vector<std::string>& args, Io io);  // "methods"
int runOptionTable(const std::vector<std::string>& args, Io io);  // "options"
// docs/options.md: every option table in Markdown.
std::string optionsReferenceMarkdown();
int runHome(const std::vector<std::string>& args, Io io);
int runBench(const std::vector<std::string>& args, Io io);
int runBenchField(const std::vector<std::string>& args, Io io);  // "bench field"
int runExperiment(const std::vector<std::string>& args, Io io);
int runField(const std::vector<std::string>& args, Io io);
int runPlayback(const std::vector<std::string>& args, Io io);
int runRoute(const std::vector<std::string>& args, Io io);
int runMerge(const std::vector<std::string>& args, Io io);
// `experiment --json` and `merge --json` of experiment shards: `head` plus the files written and
// the result (the experiment's JSON file).
std::string experimentOutputJson(const ExperimentOutput& out, nlohmann::json head);
int runManual(const std::vector<std::string>& args, Io io);      // "man": roff pages (manual_pages.cpp)
int runCompletion(const std::vector<std::string>& args, Io io);  // "completion": bash (completion.cpp)
std::string completionScript();

// The options of commands that open a dataset (--format, --spacing, ...), bound to one struct.
// The load option table's flags (--format, --spacing, ...: dataset/load_option_table.h).
struct LoadFlags {
  mutable LoadOptions target;
  OptionFlags flags;
  LoadOptions options() const;  // after parsing; throws std::invalid_argument naming a bad flag
  // loadDataset with these options, cancelled by io.cancel; repeats Dataset::warnings on io.err.
  Dataset load(const std::string& path, Io io) const;
};
void addLoadOptions(CLI::App& app, LoadFlags& flags);

}  // namespace hl::cli
