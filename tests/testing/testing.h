#pragma once
// Shared test helpers: a fresh temporary folder per test and the project's paths.
//
//   TEST(X, Y) { hl::test::TempDir tmp; auto p = tmp.path() / "a.csv"; ... }

#include <filesystem>
#include <string>

namespace hl::test {

// Exit code of a test program in which some test was skipped and none failed (test_main.cpp);
// hominglab_add_test gives it to ctest as SKIP_RETURN_CODE.
inline constexpr int kSkippedExitCode = 77;

// Under ASan + UBSan programs run 2 to 4 times slower (CMake triples the tests' timeouts for
// the same reason): a latency bound that holds in a normal build is multiplied by this.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr int kSanitizerSlowdown = 3;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr int kSanitizerSlowdown = 3;
#else
inline constexpr int kSanitizerSlowdown = 1;
#endif
#else
inline constexpr int kSanitizerSlowdown = 1;
#endif

// Project source root (from HOMINGLAB_SOURCE_ROOT, set by ctest).
std::filesystem::path sourceRoot();
// ../shared/datasets/<name>. If absent: the test is skipped with a message, or fails when
// HOMINGLAB_REQUIRE_SHARED_DATA=1 (CI). Use via HL_REQUIRE_SHARED(path_var, "name").
std::filesystem::path sharedDataset(const std::string& name);
bool sharedDataRequired();

// A unique folder removed when the object goes out of scope.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

void writeText(const std::filesystem::path& p, const std::string& text);
std::string readText(const std::filesystem::path& p);

// The id of a process that has exited (forked and reaped here): what a killed run leaves.
long deadPid();

}  // namespace hl::test

// Skips (or fails in CI) when a shared dataset is missing.
#define HL_REQUIRE_SHARED(var, name)                                                   \
  const std::filesystem::path var = ::hl::test::sharedDataset(name);                   \
  if (!std::filesystem::exists(var)) {                                                 \
    if (::hl::test::sharedDataRequired()) FAIL() << "shared dataset missing: " << var; \
    GTEST_SKIP() << "shared dataset missing: " << var;                                 \
  }
