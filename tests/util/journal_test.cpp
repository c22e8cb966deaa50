// Journal: records survive reopening, a torn last record is dropped and cut off, and a
// journal of other options is refused.
#include <gtest/gtest.h>

#include <fstream>

#include "testing.h"
#include "util/journal.h"

namespace {

TEST(Journal, RecordsSurviveReopen) {
  hl::test::TempDir tmp;
  const auto path = tmp.path() / "sub" / "run.journal";
  {
    hl::Journal j(path, "options A");
    EXPECT_EQ(j.resumed(), 0u);
    j.record(3, "three\nlines\n");
    j.record(0, "");
    j.record(7, "seven");
    EXPECT_TRUE(j.has(3));
    EXPECT_FALSE(j.has(1));
  }
  hl::Journal j(path, "options A");
  EXPECT_EQ(j.resumed(), 3u);
  const auto done = j.done();
  ASSERT_EQ(done.size(), 3u);
  EXPECT_EQ(done.at(3), "three\nlines\n");
  EXPECT_EQ(done.at(0), "");
  EXPECT_EQ(done.at(7), "seven");
  j.remove();
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(Journal, TornRecordIsDroppedAndCutOff) {
  hl::test::TempDir tmp;
  const auto path = tmp.path() / "run.journal";
  {
    hl::Journal j(path, "x");
    j.record(1, "first");
    j.record(2, "second record");
  }
  // A kill in the middle of the second record's payload.
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size - 5);
  {
    hl::Journal j(path, "x");
    EXPECT_EQ(j.resumed(), 1u);
    EXPECT_TRUE(j.has(1));
    EXPECT_FALSE(j.has(2));
    j.record(2, "again");
  }
  hl::Journal j(path, "x");
  EXPECT_EQ(j.resumed(), 2u);
  EXPECT_EQ(j.done().at(2), "again");
}

TEST(Journal, TornHeaderStartsAfresh) {
  hl::test::TempDir tmp;
  const auto path = tmp.path() / "run.journal";
  { hl::Journal j(path, "x"); }
  std::filesystem::resize_file(path, 10);  // killed while writing the header
  {
    hl::Journal j(path, "x");
    EXPECT_EQ(j.resumed(), 0u);
    j.record(4, "four");
  }
  hl::Journal j(path, "x");
  EXPECT_EQ(j.resumed(), 1u);
}

TEST(Journal, CorruptPayloadFailsItsChecksum) {
  hl::test::TempDir tmp;
  const auto path = tmp.path() / "run.journal";
  {
    hl::Journal j(path, "x");
    j.record(1, "abcdef");
  }
  std::string text = hl::test::readText(path);
  text[text.find("abcdef")] = 'X';
  hl::test::writeText(path, text);
  hl::Journal j(path, "x");
  EXPECT_EQ(j.resumed(), 0u);
}

TEST(Journal, OtherOptionsAreRefusedNamingTheFile) {
  hl::test::TempDir tmp;
  const auto path = tmp.path() / "run.journal";
  { hl::Journal j(path, "options A"); }
  try {
    hl::Journal j(path, "options B");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("run.journal"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("delete it"), std::string::npos) << e.what();
  }
  hl::test::writeText(tmp.path() / "other.txt", "not a journal\n");
  EXPECT_THROW(hl::Journal(tmp.path() / "other.txt", "x"), std::runtime_error);
}

TEST(Journal, HashIsStable) {
  EXPECT_EQ(hl::fnv1aHex(""), "cbf29ce484222325");   // the FNV-1a 64 offset basis
  EXPECT_EQ(hl::fnv1aHex("a"), "af63dc4c8601ec8c");  // published FNV-1a test vector
}

}  // namespace
