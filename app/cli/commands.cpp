#include "commands.h"

#include <algorithm>
#include <functional>
#include <iterator>
#include <ostream>
#include <sstream>

#include "experiments/experiments.h"
#include "hominglab/version.h"

namespace hl::cli {

namespace {

struct Command {
  const char* name;
  const char* summary;
  int (*fn)(const std::vector<std::string>&, Io);
  std::vector<std::string> (*children)() = nullptr;
};

std::vector<std::string> experimentChildren() {
  std::vector<std::string> names;
  for (const auto& e : experiments()) names.push_back(e.name);
  return names;
}
std::vector<std::string> benchChildren() { return {"features", "field"}; }
int runHelp(const std::vector<std::string>& args, Io io);

const Command kCommands[] = {
    {"info", "describe and validate a dataset (exit 0 valid, 2 invalid)", runInfo},
    {"simulate", "render a synthetic dataset (grid, route or listed poses) in a named world", runSimulate},
    {"convert", "write a dataset of any supported format as a native dataset", runConvert},
    {"extract", "fill the feature cache for a whole dataset, in parallel", runExtract},
    {"match", "match features between a home and a current snapshot; JSON and a drawing", runMatch},
    {"methods", "every homing method with its paper, options section and playback motion", runMethodTable},
    {"options", "every option with its default, unit, range and source (--set SECTION.KEY=VALUE)", runOptionTable},
    {"home", "homing vectors of one or all methods for a home/current pair", runHome},
    {"bench", "measure speed and quality (bench features, bench field)", runBench, benchChildren},
    {"field", "homing vector fields over a grid database: AAE, return ratio, quiver plots", runField},
    {"playback", "playback in a synthetic world or on a grid database", runPlayback},
    {"route", "route following by perfect memory: on a route database, or closed loop in a world", runRoute},
    {"experiment", "run one of the papers' experiments (rhsv-tilt, bon-fields, ...)", runExperiment,
     experimentChildren},
    {"merge", "join the shards of a field or experiment run (--shard K/N) into one result", runMerge},
    {"help", "the options of a command: help COMMAND [NAME], as COMMAND [NAME] --help", runHelp},
    {"man", "write the manual pages (roff) of hominglab-cli and every command into a folder", runManual},
    {"completion", "print the bash completion script of hominglab-cli", runCompletion},
};

const Command* findCommand(const std::string& name) {
  for (const auto& c : kCommands)
    if (name == c.name) return &c;
  return nullptr;
}

void usage(std::ostream& o) {
  o << "hominglab-cli " << kVersion << ": batch tool for visual homing datasets\n\n"
    << "usage: hominglab-cli COMMAND [options]   (hominglab-cli COMMAND --help for its options)\n\ncommands:\n";
  for (const auto& c : kCommands)
    o << "  " << c.name << std::string(12 - std::string(c.name).size(), ' ') << c.summary << "\n";
  o << "\nexit codes: 0 ok, 1 runtime error, 2 usage or bad input, 128 + N interrupted by signal N\n"
       "(130 Ctrl-C, 143 SIGTERM)\n";
}

// `help COMMAND [NAME]`: that command's own --help; without a command, the usage.
int runHelp(const std::vector<std::string>& args, Io io) {
  if (args.size() < 2 || args[1] == "--help" || args[1] == "-h") {
    usage(io.out);
    return kExitOk;
  }
  const Command* c = findCommand(args[1]);
  if (!c) {
    io.err << "hominglab-cli help: unknown command '" << args[1] << "'\n\n";
    usage(io.err);
    return kExitBadInput;
  }
  std::vector<std::string> sub{std::string("hominglab-cli ") + c->name};
  if (args.size() > 2) sub.push_back(args[2]);
  sub.push_back("--help");
  return c->fn(sub, io);
}

}  // namespace

std::vector<CommandInfo> commandTable() {
  std::vector<CommandInfo> t;
  for (const auto& c : kCommands)
    t.push_back({c.name, c.summary, c.children ? c.children() : std::vector<std::string>{}});
  return t;
}

std::string commandHelp(const std::string& name, const std::string& child) {
  std::ostringstream out, err;
  const Command* c = findCommand(name);
  if (!c) return {};
  std::vector<std::string> sub{std::string("hominglab-cli ") + c->name};
  if (!child.empty()) sub.push_back(child);
  sub.push_back("--help");
  c->fn(sub, {out, err, nullptr});
  return stableHelp(out.str());
}

std::string stableHelp(const std::string& help) {
  std::istringstream in(help);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    const size_t at = line.find(" Excludes: ");
    if (at != std::string::npos) {
      // The list ends where the description starts (two spaces), if it shares the line.
      const size_t end = line.find("  ", at + 11);
      const std::string rest = end == std::string::npos ? "" : line.substr(end);
      std::istringstream words(line.substr(at + 11, end == std::string::npos ? std::string::npos : end - at - 11));
      std::vector<std::string> names{std::istream_iterator<std::string>(words), {}};
      std::sort(names.begin(), names.end());
      line.resize(at + 10);
      for (const auto& n : names) line += " " + n;
      line += rest;
    }
    out += line + "\n";
  }
  if (!help.empty() && help.back() != '\n') out.pop_back();
  return out;
}

int run(const std::vector<std::string>& args, Io io) {
  if (args.size() < 2) {
    usage(io.err);
    return kExitBadInput;
  }
  const std::string& cmd = args[1];
  if (cmd == "--help" || cmd == "-h") {
    usage(io.out);
    return kExitOk;
  }
  if (cmd == "--version") {
    io.out << "hominglab-cli " << kVersion << "\n";
    return kExitOk;
  }
  if (const Command* c = findCommand(cmd)) {
    std::vector<std::string> sub(args.begin() + 1, args.end());
    sub[0] = std::string("hominglab-cli ") + c->name;
    return c->fn(sub, io);
  }
  io.err << "hominglab-cli: unknown command '" << cmd << "'\n\n";
  usage(io.err);
  return kExitBadInput;
}

}  // namespace hl::cli
