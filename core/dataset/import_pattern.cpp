#include "dataset/import_pattern.h"

#include <stdexcept>

namespace hl {

namespace {

constexpr size_t kMaxFields = 8;
constexpr size_t kMaxName = 1024;

bool numberChar(char c) { return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.'; }

// Memoised matcher: part `i` starting at `pos`; failures are remembered so that no name
// takes more than parts x length x length steps (no exponential backtracking).
struct Matcher {
  const std::vector<FilePattern::Part>& parts;
  const std::string& name;
  std::vector<std::vector<char>> failed;  // [part][pos]
  std::map<std::string, std::string> out;

  bool run(size_t i, size_t pos) {
    if (failed[i][pos]) return false;
    const auto& p = parts[i];
    if (name.compare(pos, p.literal.size(), p.literal) != 0) return fail(i, pos);
    pos += p.literal.size();
    if (p.field.empty()) return pos == name.size() || fail(i, pos - p.literal.size());
    size_t end = pos;
    while (end < name.size() && numberChar(name[end])) ++end;
    for (size_t e = end; e > pos; --e) {  // longest reading first
      if (i + 1 < parts.size() && run(i + 1, e)) {
        out[p.field] = name.substr(pos, e - pos);
        return true;
      }
    }
    return fail(i, pos - p.literal.size());
  }
  bool fail(size_t i, size_t pos) {
    failed[i][pos] = 1;
    return false;
  }
};

}  // namespace

bool FilePattern::has(const std::string& field) const {
  for (const auto& p : parts)
    if (p.field == field) return true;
  return false;
}

std::string FilePattern::format(const std::map<std::string, std::string>& values) const {
  std::string s;
  for (const auto& p : parts) {
    s += p.literal;
    if (p.field.empty()) continue;
    const auto it = values.find(p.field);
    std::string v = it == values.end() ? "" : it->second;
    const bool neg = !v.empty() && v[0] == '-';
    if (p.width > 0 && v.size() < static_cast<size_t>(p.width))
      v.insert(neg ? 1 : 0, static_cast<size_t>(p.width) - v.size(), '0');
    s += v;
  }
  return s;
}

std::optional<std::map<std::string, std::string>> FilePattern::match(const std::string& name) const {
  if (name.size() > kMaxName || parts.empty()) return std::nullopt;
  Matcher m{parts, name, std::vector<std::vector<char>>(parts.size(), std::vector<char>(name.size() + 1, 0)), {}};
  if (!m.run(0, 0)) return std::nullopt;
  return m.out;
}

FilePattern parseFilePattern(const std::string& text, const std::set<std::string>& allowed, const std::string& what) {
  if (text.empty()) throw std::invalid_argument(what + " pattern is empty");
  if (text.size() > 255) throw std::invalid_argument(what + " pattern is longer than 255 characters");
  for (char c : text)
    if (c == '/' || c == '\\' || c == '|' || c == '\0' || static_cast<unsigned char>(c) < 0x20)
      throw std::invalid_argument(what + " pattern '" + text +
                                  "' must be a plain file name (no '/', '\\', '|' or control characters)");
  if (text.find("..") != std::string::npos) throw std::invalid_argument(what + " pattern must not contain '..'");
  FilePattern p;
  p.text = text;
  std::string lit;
  std::set<std::string> seen;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '}') throw std::invalid_argument(what + " pattern '" + text + "' has a '}' without '{'");
    if (c != '{') {
      lit += c;
      continue;
    }
    const size_t close = text.find('}', i);
    if (close == std::string::npos) throw std::invalid_argument(what + " pattern '" + text + "' has an unclosed '{'");
    std::string body = text.substr(i + 1, close - i - 1);
    int width = 0;
    if (const size_t colon = body.find(':'); colon != std::string::npos) {
      const std::string w = body.substr(colon + 1);
      if (w.empty() || w.size() > 2 || w.find_first_not_of("0123456789") != std::string::npos)
        throw std::invalid_argument(what + " pattern field '{" + body + "}': width must be digits, e.g. {x:03}");
      width = std::stoi(w);
      body = body.substr(0, colon);
    }
    if (!allowed.count(body)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "{" : ", {") + a + "}";
      throw std::invalid_argument(what + " pattern field '{" + body + "}' is unknown (known: " + list + ")");
    }
    if (!seen.insert(body).second) throw std::invalid_argument(what + " pattern uses {" + body + "} twice");
    if (!p.parts.empty() && lit.empty())
      throw std::invalid_argument(what + " pattern '" + text + "': fields must be separated by text");
    p.parts.push_back({lit, body, width});
    lit.clear();
    i = close;
  }
  if (p.parts.size() > kMaxFields) throw std::invalid_argument(what + " pattern has more than 8 fields");
  p.parts.push_back({lit, "", 0});
  return p;
}

}  // namespace hl
