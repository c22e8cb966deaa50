// hominglab-cli: batch tool over the HomingLab core (no Qt, no VTK).
#include <csignal>
#include <iostream>

#include "commands.h"

namespace {
hl::CancelFlag g_cancel{false};
extern "C" void onSigint(int) { g_cancel.store(true); }
}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, onSigint);
  std::signal(SIGTERM, onSigint);
  std::vector<std::string> args(argv, argv + argc);
  return hl::cli::run(args, {std::cout, std::cerr, &g_cancel});
}
