#pragma once
// File-name patterns with named fields, for importers whose files are named by grid cell and
// pan angle: literal text plus fields in braces, optionally zero-padded.
//
//   hl::FilePattern p = hl::parseFilePattern("img_{x}_{y}_{pan}.png", {"x", "y", "pan"}, "image");
//   std::string name = p.format({{"x", "3"}, {"y", "0"}, {"pan", "-51"}});   // img_3_0_-51.png
//   auto m = p.match("img_3_0_-51.png");   // {{"x","3"}, {"y","0"}, {"pan","-51"}}
//
// A field matches a number (digits, optional sign and decimal point); two fields must be
// separated by literal text so that a name has one reading. Patterns are file names, not
// paths: no '/', '\\', '|', "..", and at most 8 fields.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace hl {

struct FilePattern {
  struct Part {
    std::string literal;  // text before the field (or the tail when field is empty)
    std::string field;    // empty for the tail
    int width = 0;        // zero-padding width of the field when formatting ("{x:03}" -> 3)
  };
  std::string text;
  std::vector<Part> parts;

  bool has(const std::string& field) const;
  // Missing values format as empty text; numbers are padded to the part's width.
  std::string format(const std::map<std::string, std::string>& values) const;
  std::optional<std::map<std::string, std::string>> match(const std::string& name) const;
};

// Throws std::invalid_argument saying what is wrong (the caller adds file, line and field).
FilePattern parseFilePattern(const std::string& text, const std::set<std::string>& allowed_fields,
                             const std::string& what);

}  // namespace hl
