// The main() of every GoogleTest program. A skipped test makes the program exit with
// kSkippedExitCode, which ctest reports as "Skipped" (SKIP_RETURN_CODE) rather than "Passed";
// with HOMINGLAB_NO_SKIPS=1 (CI) a skip fails the program instead. A failure always wins.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "testing.h"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  const ::testing::UnitTest& u = *::testing::UnitTest::GetInstance();
  if (rc != 0 || u.skipped_test_count() == 0) return rc;
  const char* no_skips = std::getenv("HOMINGLAB_NO_SKIPS");
  if (no_skips && std::string(no_skips) == "1") {
    std::fprintf(stderr, "%d test(s) skipped, and HOMINGLAB_NO_SKIPS=1 allows none\n", u.skipped_test_count());
    return 1;
  }
  return hl::test::kSkippedExitCode;
}
