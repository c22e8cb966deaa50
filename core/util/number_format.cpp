#include "util/number_format.h"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace hl {

std::string formatFixed(double v, int decimals) {
  if (!std::isfinite(v)) throw std::invalid_argument("formatFixed: value must be finite");
  if (decimals < 0 || decimals > 17) throw std::invalid_argument("formatFixed: decimals must be in [0, 17]");
  std::array<char, 400> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, decimals);
  if (r.ec != std::errc()) throw std::runtime_error("formatFixed: number does not fit");
  std::string s(buf.data(), r.ptr);
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);  // "-0.00" -> "0.00"
  return s;
}

std::string formatShort(double v, int max_decimals) {
  std::string s = formatFixed(v, max_decimals);
  if (s.find('.') == std::string::npos) return s;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

}  // namespace hl
