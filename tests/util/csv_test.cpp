#include <gtest/gtest.h>

#include "util/csv.h"
#include "util/errors.h"

namespace hl {
namespace {

TEST(Csv, ParsesQuotedFieldsCommentsAndLineNumbers) {
  const CsvTable t = parseCsv("# comment\na,b,c\n1,\"x,y\",\"say \"\"hi\"\"\"\n\n2,,3\r\n", "t.csv");
  ASSERT_EQ(t.header, (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0].line, 3);
  EXPECT_EQ(t.rows[0].fields[1], "x,y");
  EXPECT_EQ(t.rows[0].fields[2], "say \"hi\"");
  EXPECT_EQ(t.rows[1].line, 5);
  EXPECT_EQ(t.rows[1].fields[1], "");
}

TEST(Csv, WrongColumnCountNamesTheLine) {
  try {
    parseCsv("a,b\n1,2\n1,2,3\n", "t.csv");
    FAIL();
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("t.csv:3"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("expected 2 columns, found 3"), std::string::npos);
  }
}

TEST(Csv, RejectsBrokenQuotingEmptyAndDuplicateHeader) {
  EXPECT_THROW(parseCsv("a,b\n\"1,2\n", "t.csv"), DatasetError);
  EXPECT_THROW(parseCsv("a,b\n1\"x\",2\n", "t.csv"), DatasetError);
  EXPECT_THROW(parseCsv("", "t.csv"), DatasetError);
  EXPECT_THROW(parseCsv("# only comments\n\n", "t.csv"), DatasetError);
  EXPECT_THROW(parseCsv("a,a\n1,2\n", "t.csv"), DatasetError);
  EXPECT_THROW(parseCsv(std::string("a\n1\0", 5), "t.csv"), DatasetError);
}

TEST(Csv, NumbersAreStrict) {
  EXPECT_EQ(parseNumber(" 1.5 "), 1.5);
  EXPECT_EQ(parseNumber("+2"), 2.0);
  EXPECT_EQ(parseNumber("-3e2"), -300.0);
  EXPECT_FALSE(parseNumber("1.5m"));
  EXPECT_FALSE(parseNumber("abc"));
  EXPECT_FALSE(parseNumber("nan"));
  EXPECT_FALSE(parseNumber("inf"));
  EXPECT_FALSE(parseNumber("1e999"));
  EXPECT_FALSE(parseNumber(""));
  EXPECT_FALSE(parseInteger("1.0"));
  EXPECT_EQ(parseInteger("+000010"), 10);
}

TEST(Csv, NumberFieldErrorsNameFileLineAndField) {
  const CsvTable t = parseCsv("x\nabc\n", "s.csv");
  try {
    csvNumber(t, t.rows[0], 0, "x");
    FAIL();
  } catch (const DatasetError& e) {
    EXPECT_EQ(std::string(e.what()), "s.csv:2: x: expected a finite number, got 'abc'");
  }
}

TEST(Csv, EscapeRoundTrips) {
  const std::string s = "a,\"b\"";
  const CsvTable t = parseCsv("h\n" + csvEscape(s) + "\n", "e.csv");
  EXPECT_EQ(t.rows[0].fields[0], s);
}

}  // namespace
}  // namespace hl
