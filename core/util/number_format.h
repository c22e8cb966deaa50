#pragma once
// Locale-independent number text for the experiments' CSV, SVG and tables (std::to_chars, so
// a GUI that set a decimal-comma locale still writes "1.5"), identical on every run.
//
//   std::string s = hl::formatFixed(3.14159, 2);   // "3.14"; -0.001 at 2 decimals -> "0.00"
//   std::string g = hl::formatShort(0.25);         // "0.25": up to 6 decimals, zeros trimmed

#include <string>

namespace hl {

// `decimals` digits after the point; a result that rounds to zero has no minus sign.
std::string formatFixed(double v, int decimals);

// Up to `max_decimals` digits, trailing zeros (and a trailing point) removed.
std::string formatShort(double v, int max_decimals = 6);

}  // namespace hl
