#pragma once
// Runs hominglab-cli in-process, as the tests of every command do.
//
//   const auto r = hl::test::runCli({"info", "datasets/lab-stereo"});
//   EXPECT_EQ(r.code, 0) << r.err;

#include <string>
#include <vector>

#include "jobs/progress.h"

namespace hl::test {

struct CliResult {
  int code = 0;
  std::string out, err;
};

// `args` without the program name; `cancel` interrupts the command when set; `terminal`: the
// command's stderr is treated as a terminal (progress redrawn in place).
CliResult runCli(std::vector<std::string> args, const CancelFlag* cancel = nullptr, bool terminal = false);

}  // namespace hl::test
