// hominglab-cli methods [--markdown]: the method table (homing/registry.h) as text, or as the
// Markdown of docs/methods.md.
#include <iomanip>
#include <ostream>

#include "commands.h"
#include "homing/registry.h"
#include "parse.h"

namespace hl::cli {

int runMethodTable(const std::vector<std::string>& args, Io io) {
  CLI::App app{"every homing method: name, paper and section, options section, playback motion"};
  bool markdown = false;
  app.add_flag("--markdown", markdown, "print docs/methods.md (the table in Markdown)");
  if (auto rc = parseArgs(app, args, io)) return *rc;
  if (markdown) {
    io.out << methodTableMarkdown();
    return kExitOk;
  }
  for (const auto& m : methodTable())
    io.out << std::left << std::setw(16) << m.name << std::setw(14) << motionKindName(m.motion) << m.citation << "\n"
           << std::string(30, ' ') << m.summary << "\n";
  return kExitOk;
}

}  // namespace hl::cli
