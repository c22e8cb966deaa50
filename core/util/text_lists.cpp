#include "util/text_lists.h"

#include <stdexcept>

#include "util/csv.h"

namespace hl {

std::vector<std::string> parseItemList(const std::string& text) {
  std::vector<std::string> out;
  if (trim(text).empty()) return out;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string item = trim(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (item.empty()) throw std::invalid_argument("empty item in '" + text + "'");
    out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string joinItemList(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& x : items) s += (s.empty() ? "" : ",") + x;
  return s;
}

std::vector<double> parseNumberList(const std::string& text, size_t min_count, size_t max_count,
                                    const std::string& what) {
  std::vector<double> v;
  try {
    for (const std::string& item : parseItemList(text)) {
      const auto d = parseNumber(item);
      if (!d) throw std::invalid_argument(item);
      v.push_back(*d);
    }
  } catch (const std::invalid_argument&) {
    v.clear();
  }
  if (v.empty() || v.size() < min_count || v.size() > max_count)
    throw std::invalid_argument("expected " + what + ", got '" + text + "'");
  return v;
}

std::pair<int, int> parseSizeText(const std::string& text, int min, int max) {
  const size_t x = text.find('x');
  const auto w = x == std::string::npos ? std::nullopt : parseInteger(text.substr(0, x));
  const auto h = x == std::string::npos ? std::nullopt : parseInteger(text.substr(x + 1));
  if (!w || !h || *w < min || *h < min || *w > max || *h > max)
    throw std::invalid_argument("'" + text + "' is not WIDTHxHEIGHT with sizes in [" + std::to_string(min) + ", " +
                                std::to_string(max) + "]");
  return {static_cast<int>(*w), static_cast<int>(*h)};
}

}  // namespace hl
