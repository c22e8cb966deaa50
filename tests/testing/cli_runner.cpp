#include "cli_runner.h"

#include <sstream>

#include "commands.h"

namespace hl::test {

CliResult runCli(std::vector<std::string> args, const CancelFlag* cancel, bool terminal) {
  args.insert(args.begin(), "hominglab-cli");
  std::ostringstream out, err;
  CliResult r;
  r.code = cli::run(args, {out, err, cancel, terminal});
  r.out = out.str();
  r.err = err.str();
  return r;
}

}  // namespace hl::test
