// placeholder until the command is written
#include <ostream>

#include "commands.h"

namespace hl::cli {
int runExperiment(const std::vector<std::string>&, Io io) {
  io.err << "not implemented yet\n";
  return kExitRuntime;
}
}  // namespace hl::cli
