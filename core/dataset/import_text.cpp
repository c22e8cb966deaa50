#include "dataset/import_text.h"

#include <fstream>
#include <sstream>

#include "util/csv.h"
#include "util/errors.h"

namespace hl {

namespace fs = std::filesystem;

std::string readTextFile(const fs::path& p) {
  std::error_code ec;
  if (!fs::exists(p, ec)) throw DatasetError(p, 0, "", "file does not exist");
  if (!fs::is_regular_file(p, ec)) throw DatasetError(p, 0, "", "not a regular file");
  const auto size = fs::file_size(p, ec);
  if (ec) throw DatasetError(p, 0, "", "cannot read: " + ec.message());
  if (size > kMaxTextFileBytes) throw DatasetError(p, 0, "", "file is larger than 256 MiB; refusing to parse it");
  std::ifstream f(p, std::ios::binary);
  if (!f) throw DatasetError(p, 0, "", "cannot open the file for reading");
  std::ostringstream s;
  s << f.rdbuf();
  std::string text = s.str();
  // A UTF-8 byte-order mark (spreadsheets write one) is not part of the first column's name.
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
  int line = 1;
  for (size_t b = 0; b < text.size(); ++line) {
    size_t e = text.find('\n', b);
    if (e == std::string::npos) e = text.size();
    if (e - b > kMaxTextLineBytes)
      throw DatasetError(p, line, "",
                         "line is " + std::to_string(e - b) + " bytes long; lines longer than " +
                             std::to_string(kMaxTextLineBytes) + " bytes are refused");
    b = e + 1;
  }
  return text;
}

std::vector<TextRow> parseTextTable(const std::string& text, const fs::path& file, size_t min_fields, size_t max_fields,
                                    bool commas) {
  std::vector<TextRow> rows;
  size_t pos = 0;
  int line = 0;
  while (pos < text.size()) {
    ++line;
    size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    const std::string l = text.substr(pos, eol - pos);
    pos = eol + 1;
    if (l.find('\0') != std::string::npos) throw DatasetError(file, line, "", "NUL byte in a text file");
    const std::string t = trim(l);
    if (t.empty() || t[0] == '#') continue;
    TextRow r;
    r.line = line;
    if (commas) {
      size_t b = 0;
      while (true) {
        const size_t c = t.find(',', b);
        r.fields.push_back(trim(t.substr(b, c == std::string::npos ? std::string::npos : c - b)));
        if (c == std::string::npos) break;
        b = c + 1;
      }
    } else {
      std::string cur;
      for (char c : t) {
        if (c == ' ' || c == '\t' || c == '\r') {
          if (!cur.empty()) r.fields.push_back(cur);
          cur.clear();
        } else {
          cur += c;
        }
      }
      if (!cur.empty()) r.fields.push_back(cur);
    }
    if (r.fields.size() < min_fields || r.fields.size() > max_fields)
      throw DatasetError(
          file, line, "",
          "expected " +
              (min_fields == max_fields ? std::to_string(min_fields)
                                        : std::to_string(min_fields) + " to " + std::to_string(max_fields)) +
              " fields, found " + std::to_string(r.fields.size()));
    rows.push_back(std::move(r));
  }
  return rows;
}

double rowNumber(const fs::path& file, const TextRow& row, size_t i, const std::string& field) {
  if (i >= row.fields.size()) throw DatasetError(file, row.line, field, "value is missing");
  const auto v = parseNumber(row.fields[i]);
  if (!v) throw DatasetError(file, row.line, field, "expected a finite number, got '" + row.fields[i] + "'");
  return *v;
}

}  // namespace hl
