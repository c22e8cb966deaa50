// hominglab-cli: batch tool over the HomingLab core (no Qt, no VTK).
#include <csignal>
#include <iostream>

#include <unistd.h>

#include "commands.h"

namespace {
hl::CancelFlag g_cancel{false};
volatile std::sig_atomic_t g_signal = 0;
extern "C" void onSignal(int s) {
  // A second signal while the first is being honoured exits at once (only async-signal-safe
  // calls here). Its atomic-write temporaries are removed by the next run (removeStaleSiblings).
  if (g_cancel.exchange(true)) {  // atomic: two threads taking signals at once cannot both pass
    static const char msg[] = "\nhominglab-cli: interrupted again, exiting now\n";
    (void)!write(STDERR_FILENO, msg, sizeof msg - 1);
    _exit(128 + s);
  }
  g_signal = s;
}
}  // namespace

int main(int argc, char** argv) {
  // Every terminating signal that can be caught cancels the run, so that its partial outputs
  // are removed on the way out (SIGKILL cannot be: the next run removes them instead).
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM, SIGXCPU, SIGXFSZ, SIGVTALRM, SIGPROF})
    std::signal(s, onSignal);
  std::signal(SIGPIPE, SIG_IGN);  // a closed pipe is a write error naming the output, not a silent death
  std::vector<std::string> args(argv, argv + argc);
  const int rc = hl::cli::run(args, {std::cout, std::cerr, &g_cancel, isatty(STDERR_FILENO) == 1});
  // Interrupted by a signal: the shell's convention, 128 + its number (130 for Ctrl-C).
  return rc == hl::cli::kExitInterrupted && g_signal != 0 ? 128 + g_signal : rc;
}
