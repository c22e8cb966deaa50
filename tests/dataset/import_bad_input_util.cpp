// Helpers shared by the importers' bad-input tests (see import_bad_input_util.h).
#include "import_bad_input_util.h"

#include <cstdint>

#include <gtest/gtest.h>

#include "dataset/load.h"
#include "import_fixtures.h"
#include "testing.h"
#include "util/errors.h"

namespace hl::test {
namespace {

namespace fs = std::filesystem;

std::string be32(uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

}  // namespace

void expectError(const fs::path& dir, const std::vector<std::string>& parts, const LoadOptions& opt) {
  const auto before = test::snapshotFiles(dir);
  std::string message;
  try {
    const Dataset ds = loadDataset(dir, opt);
    const ValidationReport r = validateDataset(ds);
    ASSERT_FALSE(r.ok()) << "no error reported for " << dir;
    message = r.errors.front();
  } catch (const DatasetError& e) {
    message = e.what();
  }
  for (const auto& p : parts) EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' not in: " << message;
  EXPECT_EQ(test::snapshotFiles(dir), before) << "loading changed files in " << dir;
}

void truncate(const fs::path& p) {
  const std::string b = test::readText(p);
  test::writeText(p, b.substr(0, b.size() / 2));
}

void hugePng(const fs::path& p) {
  std::string png = test::readText(p);
  png.replace(16, 8, be32(100000) + be32(100000));
  test::writeText(p, png);
}

void replaceIn(const fs::path& p, const std::string& from, const std::string& to) {
  std::string t = test::readText(p);
  const auto at = t.find(from);
  ASSERT_NE(at, std::string::npos) << from << " in " << p;
  test::writeText(p, t.replace(at, from.size(), to));
}

}  // namespace hl::test
