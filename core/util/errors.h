#pragma once
// The one error type of every loader and writer: it names the file, the line (when the
// input is line-based) and the field, and says what was expected.
//
//   throw hl::DatasetError(path, 12, "heading_deg", "expected a number, got 'abc'");
//   // what(): "snapshots.csv:12: heading_deg: expected a number, got 'abc'"

#include <filesystem>
#include <stdexcept>
#include <string>

namespace hl {

class DatasetError : public std::runtime_error {
 public:
  DatasetError(std::filesystem::path file, int line, std::string field, std::string message)
      : std::runtime_error(format(file, line, capped(field, 200), capped(message, 1000))),
        file_(std::move(file)),
        line_(line),
        field_(capped(std::move(field), 200)),
        message_(capped(std::move(message), 1000)) {}

  const std::filesystem::path& file() const { return file_; }
  int line() const { return line_; }  // 0 when not line-based
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  // A message quotes what it read; a 10 MB line must not come back whole on stderr.
  static std::string capped(std::string s, size_t most) {
    if (s.size() <= most) return s;
    size_t cut = most;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // a UTF-8 boundary
    const size_t dropped = s.size() - cut;
    s.resize(cut);
    return s + "... (" + std::to_string(dropped) + " more bytes not shown)";
  }
  static std::string format(const std::filesystem::path& file, int line, const std::string& field,
                            const std::string& message) {
    std::string s = file.string();
    if (line > 0) s += ":" + std::to_string(line);
    s += ": ";
    if (!field.empty()) s += field + ": ";
    return s + message;
  }
  std::filesystem::path file_;
  int line_;
  std::string field_;
  std::string message_;
};

}  // namespace hl
