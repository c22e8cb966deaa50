#pragma once
// A small, strict CSV reader (RFC 4180: commas, double-quoted fields, "" escapes) that
// remembers line numbers so that errors can name them. Blank lines and lines starting
// with '#' are skipped.
//
//   hl::CsvTable t = hl::parseCsv(text, "snapshots.csv");
//   int col = t.column("heading_deg");                 // -1 if absent
//   double h = hl::csvNumber(t, row, col, "heading_deg");

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hl {

struct CsvRow {
  int line = 0;  // 1-based line number of the row's start in the file
  std::vector<std::string> fields;
};

struct CsvTable {
  std::filesystem::path file;
  std::vector<std::string> header;
  std::vector<CsvRow> rows;
  int column(const std::string& name) const;
};

// Parses the whole text; the first non-comment line is the header. Every row must have as
// many fields as the header. Throws DatasetError.
CsvTable parseCsv(const std::string& text, const std::filesystem::path& file);

// Field accessors: trim spaces, accept an empty field as "absent" where optional.
// Text that is not a finite number throws DatasetError naming file, line and column.
double csvNumber(const CsvTable& t, const CsvRow& row, int col, const std::string& field);
std::optional<double> csvOptionalNumber(const CsvTable& t, const CsvRow& row, int col, const std::string& field);
std::optional<int> csvOptionalInt(const CsvTable& t, const CsvRow& row, int col, const std::string& field);
std::string csvText(const CsvRow& row, int col);

// Strict number parsing shared by all text formats: whole (trimmed) string, finite.
std::optional<double> parseNumber(const std::string& s);
std::optional<long long> parseInteger(const std::string& s);
std::string trim(const std::string& s);

// Quotes a field if needed.
std::string csvEscape(const std::string& s);

}  // namespace hl
