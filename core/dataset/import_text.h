#pragma once
// Text input shared by the importers: whole files read with a size limit, and
// whitespace-separated tables (pose files, TUM lists) with '#' comments and line numbers.
//
//   std::string text = hl::readTextFile(dir / "pose.txt");            // DatasetError if unreadable
//   for (const hl::TextRow& r : hl::parseTextTable(text, file, 7, 7))  // exactly 7 fields a line
//     double tx = hl::rowNumber(file, r, 0, "tx");

#include <filesystem>
#include <string>
#include <vector>

namespace hl {

// Largest text file an importer reads; larger files are refused before reading.
inline constexpr unsigned long long kMaxTextFileBytes = 256ull * 1024 * 1024;

// Longest line an importer parses (far above any real table or YAML line): parsers and error
// messages then do bounded work per line, whatever the file holds.
inline constexpr size_t kMaxTextLineBytes = 64 * 1024;

// Reads a regular file inside the dataset (the caller resolved the path). Throws DatasetError,
// also naming the line when one is longer than kMaxTextLineBytes.
std::string readTextFile(const std::filesystem::path& path);

struct TextRow {
  int line = 0;  // 1-based
  std::vector<std::string> fields;
};

// Splits lines into fields separated by spaces, tabs or (when `commas`) commas. Blank lines and
// lines starting with '#' are skipped. Every row must have min_fields..max_fields fields.
// Throws DatasetError naming file and line (NUL bytes, wrong field counts).
std::vector<TextRow> parseTextTable(const std::string& text, const std::filesystem::path& file, size_t min_fields,
                                    size_t max_fields, bool commas = false);

// A finite number in field `i`, else DatasetError naming file, line and `field`.
double rowNumber(const std::filesystem::path& file, const TextRow& row, size_t i, const std::string& field);

}  // namespace hl
