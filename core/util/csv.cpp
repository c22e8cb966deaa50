#include "util/csv.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "util/errors.h"

namespace hl {

int CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::optional<double> parseNumber(const std::string& raw) {
  const std::string s = trim(raw);
  if (s.empty()) return std::nullopt;
  double v = 0;
  const char* b = s.data();
  const char* e = b + s.size();
  if (*b == '+') ++b;  // from_chars rejects a leading '+', which files do contain
  auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || ptr != e || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> parseInteger(const std::string& raw) {
  const std::string s = trim(raw);
  if (s.empty()) return std::nullopt;
  long long v = 0;
  const char* b = s.data();
  const char* e = b + s.size();
  if (*b == '+') ++b;
  auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || ptr != e) return std::nullopt;
  return v;
}

namespace {

// Splits one record starting at `pos`; advances `pos` and `line` past it.
std::vector<std::string> readRecord(const std::string& text, size_t& pos, int& line,
                                    const std::filesystem::path& file) {
  std::vector<std::string> fields(1);
  const int start_line = line;
  bool quoted = false, was_quoted = false;
  while (pos < text.size()) {
    const char c = text[pos++];
    if (quoted) {
      if (c == '"') {
        if (pos < text.size() && text[pos] == '"') {
          fields.back() += '"';
          ++pos;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        fields.back() += c;
      }
      continue;
    }
    if (c == '"') {
      if (!trim(fields.back()).empty() || was_quoted)
        throw DatasetError(file, line, "", "quote in the middle of an unquoted field");
      fields.back().clear();
      quoted = was_quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
      was_quoted = false;
    } else if (c == '\n') {
      ++line;
      return fields;
    } else if (c == '\r') {
      // tolerated before \n
    } else if (c == '\0') {
      throw DatasetError(file, line, "", "NUL byte in a text file");
    } else {
      if (was_quoted && c != ' ' && c != '\t') throw DatasetError(file, line, "", "text after a closing quote");
      fields.back() += c;
    }
  }
  if (quoted) throw DatasetError(file, start_line, "", "quoted field is not closed before the end of the file");
  return fields;
}

}  // namespace

CsvTable parseCsv(const std::string& text, const std::filesystem::path& file) {
  CsvTable t;
  t.file = file;
  size_t pos = 0;
  int line = 1;
  bool have_header = false;
  while (pos < text.size()) {
    // Skip blank and comment lines.
    const size_t eol = text.find('\n', pos);
    const std::string probe = trim(text.substr(pos, eol == std::string::npos ? std::string::npos : eol - pos));
    if (probe.empty() || probe[0] == '#') {
      pos = eol == std::string::npos ? text.size() : eol + 1;
      ++line;
      continue;
    }
    const int row_line = line;
    auto fields = readRecord(text, pos, line, file);
    for (auto& f : fields) f = trim(f);
    if (!have_header) {
      t.header = std::move(fields);
      have_header = true;
      for (size_t i = 0; i < t.header.size(); ++i) {
        if (t.header[i].empty()) throw DatasetError(file, row_line, "", "empty column name in the header");
        for (size_t j = 0; j < i; ++j)
          if (t.header[j] == t.header[i])
            throw DatasetError(file, row_line, t.header[i], "column appears twice in the header");
      }
      continue;
    }
    if (fields.size() != t.header.size())
      throw DatasetError(
          file, row_line, "",
          "expected " + std::to_string(t.header.size()) + " columns, found " + std::to_string(fields.size()));
    t.rows.push_back({row_line, std::move(fields)});
  }
  if (!have_header) throw DatasetError(file, 0, "", "file is empty (no header line)");
  return t;
}

std::string csvText(const CsvRow& row, int col) {
  if (col < 0 || static_cast<size_t>(col) >= row.fields.size()) return "";
  return row.fields[static_cast<size_t>(col)];
}

std::optional<double> csvOptionalNumber(const CsvTable& t, const CsvRow& row, int col, const std::string& field) {
  const std::string s = csvText(row, col);
  if (s.empty()) return std::nullopt;
  auto v = parseNumber(s);
  if (!v) throw DatasetError(t.file, row.line, field, "expected a finite number, got '" + s + "'");
  return v;
}

double csvNumber(const CsvTable& t, const CsvRow& row, int col, const std::string& field) {
  if (col < 0) throw DatasetError(t.file, row.line, field, "column is missing");
  auto v = csvOptionalNumber(t, row, col, field);
  if (!v) throw DatasetError(t.file, row.line, field, "value is required but empty");
  return *v;
}

std::optional<int> csvOptionalInt(const CsvTable& t, const CsvRow& row, int col, const std::string& field) {
  const std::string s = csvText(row, col);
  if (s.empty()) return std::nullopt;
  auto v = parseInteger(s);
  if (!v || *v < -1000000 || *v > 1000000)
    throw DatasetError(t.file, row.line, field, "expected an integer, got '" + s + "'");
  return static_cast<int>(*v);
}

std::string csvEscape(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos && trim(s) == s) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace hl
