#include "commands.h"

#include <functional>
#include <ostream>

#include "hominglab/version.h"

namespace hl::cli {

namespace {

struct Command {
  const char* name;
  const char* summary;
  int (*fn)(const std::vector<std::string>&, Io);
};

const Command kCommands[] = {
    {"info", "describe and validate a dataset (exit 0 valid, 2 invalid)", runInfo},
    {"simulate", "render a synthetic dataset (grid, route or listed poses) in a named world", runSimulate},
    {"convert", "write a dataset of any supported format as a native dataset", runConvert},
    {"extract", "fill the feature cache for a whole dataset, in parallel", runExtract},
    {"match", "match features between a home and a current snapshot; JSON and a drawing", runMatch},
    {"methods", "every homing method with its paper, options section and playback motion", runMethodTable},
    {"options", "every option with its default, unit, range and source (--set SECTION.KEY=VALUE)", runOptionTable},
    {"home", "homing vectors of one or all methods for a home/current pair", runHome},
    {"bench", "measure speed and quality (bench features)", runBench},
    {"field", "homing vector fields over a grid database: AAE, return ratio, quiver plots", runField},
    {"playback", "playback in a synthetic world or on a grid database", runPlayback},
    {"experiment", "run one of the papers' experiments (rhsv-tilt, bon-fields, ...)", runExperiment},
    {"merge", "join the shards of a field or experiment run (--shard K/N) into one result", runMerge},
};

void usage(std::ostream& o) {
  o << "hominglab-cli " << kVersion << ": batch tool for visual homing datasets\n\n"
    << "usage: hominglab-cli COMMAND [options]   (hominglab-cli COMMAND --help for its options)\n\ncommands:\n";
  for (const auto& c : kCommands)
    o << "  " << c.name << std::string(12 - std::string(c.name).size(), ' ') << c.summary << "\n";
  o << "\nexit codes: 0 ok, 1 runtime error, 2 usage or bad input, 130 interrupted\n";
}

}  // namespace

int run(const std::vector<std::string>& args, Io io) {
  if (args.size() < 2) {
    usage(io.err);
    return kExitBadInput;
  }
  const std::string& cmd = args[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    usage(io.out);
    return kExitOk;
  }
  if (cmd == "--version") {
    io.out << "hominglab-cli " << kVersion << "\n";
    return kExitOk;
  }
  for (const auto& c : kCommands) {
    if (cmd != c.name) continue;
    std::vector<std::string> sub(args.begin() + 1, args.end());
    sub[0] = std::string("hominglab-cli ") + c.name;
    return c.fn(sub, io);
  }
  io.err << "hominglab-cli: unknown command '" << cmd << "'\n\n";
  usage(io.err);
  return kExitBadInput;
}

}  // namespace hl::cli
