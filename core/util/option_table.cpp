#include "util/option_table.h"

#include <cmath>
#include <sstream>

#include "geometry/angles.h"  // header only: deg2rad and rad2deg as the rest of the code has them
#include "util/csv.h"
#include "util/errors.h"
#include "util/yaml_util.h"

namespace hl {

namespace {}  // namespace

// formatDegrees' rounded text when it reads back exactly, else a neighbouring double of
// rad2deg(radians).
std::string formatDegreesExact(double radians) {
  const std::string rounded = formatDegrees(radians);
  if (const auto d = parseNumber(rounded); d && deg2rad(*d) == radians) return rounded;
  const double centre = rad2deg(radians);
  double lo = centre, hi = centre;
  for (int k = 0; k < 16; ++k) {
    if (deg2rad(hi) == radians) return formatNumber(hi + 0.0);
    if (deg2rad(lo) == radians) return formatNumber(lo + 0.0);
    hi = std::nextafter(hi, std::numeric_limits<double>::infinity());
    lo = std::nextafter(lo, -std::numeric_limits<double>::infinity());
  }
  return formatNumber(centre + 0.0);  // not reachable from any decimal degrees: nearest
}

namespace {

bool isReal(OptionKind k) { return k == OptionKind::Number || k == OptionKind::Degrees || k == OptionKind::Metres; }

std::string rangeText(const OptionSpec& f) {
  if (f.kind == OptionKind::Integer) {
    const bool lo = f.min != std::numeric_limits<int>::min() && f.min != std::numeric_limits<long long>::min();
    const bool hi = f.max != std::numeric_limits<int>::max() && f.max != std::numeric_limits<long long>::max();
    if (lo && hi) return std::to_string(f.min) + " to " + std::to_string(f.max);
    if (lo) return ">= " + std::to_string(f.min);
    if (hi) return "<= " + std::to_string(f.max);
    return "";
  }
  if (f.kind == OptionKind::Choice) return joinNames(f.choices);
  if (!isReal(f.kind)) return "";
  const bool lo = std::isfinite(f.lo), hi = std::isfinite(f.hi);
  if (lo && hi) return formatNumber(f.lo) + " to " + formatNumber(f.hi);
  if (lo) return ">= " + formatNumber(f.lo);
  if (hi) return "<= " + formatNumber(f.hi);
  return "";
}

std::string cell(std::string s) {  // a markdown table cell: no pipes, no newlines
  for (char& c : s)
    if (c == '|' || c == '\n') c = c == '|' ? '/' : ' ';
  return s;
}

}  // namespace

std::string toString(OptionKind k) {
  switch (k) {
    case OptionKind::Number: return "number";
    case OptionKind::Degrees: return "degrees";
    case OptionKind::Metres: return "metres";
    case OptionKind::Integer: return "integer";
    case OptionKind::Flag: return "flag";
    case OptionKind::Choice: return "choice";
    case OptionKind::Text: return "text";
  }
  return "?";
}

std::string OptionSpec::displayUnit() const {
  if (kind == OptionKind::Degrees) return "°";
  if (kind == OptionKind::Metres) return "m";
  return unit;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

OptionValue parseOptionValue(const OptionSpec& f, const std::string& text, const std::filesystem::path& file,
                             int line) {
  const std::string name = f.name();
  const auto fail = [&](const std::string& message) -> OptionValue { throw DatasetError(file, line, name, message); };
  OptionValue v;
  switch (f.kind) {
    case OptionKind::Number:
    case OptionKind::Metres:
    case OptionKind::Degrees: {
      const auto d = parseNumber(text);
      if (!d) return fail(text.empty() ? "expected a finite number" : "expected a finite number, got '" + text + "'");
      if (*d < f.lo || *d > f.hi) return fail("must be in " + rangeText(f) + ", got " + text);
      v = f.kind == OptionKind::Degrees ? deg2rad(*d) : *d;
      break;
    }
    case OptionKind::Integer: {
      const auto i = parseInteger(text);
      if (!i) return fail("expected an integer, got '" + text + "'");
      if (*i < f.min || *i > f.max)
        return fail("must be between " + std::to_string(f.min) + " and " + std::to_string(f.max) + ", got " + text);
      v = *i;
      break;
    }
    case OptionKind::Flag:
      if (text != "true" && text != "false") return fail("expected true or false, got '" + text + "'");
      v = text == "true";
      break;
    case OptionKind::Choice: {
      for (const auto& c : f.choices)
        if (c == text) return text;
      return fail("expected one of " + joinNames(f.choices) + ", got '" + text + "'");
    }
    case OptionKind::Text: return text;
  }
  return v;
}

std::string formatOptionValue(const OptionSpec& f, const OptionValue& v) {
  if (const double* d = std::get_if<double>(&v))
    return f.kind == OptionKind::Degrees ? formatDegreesExact(*d) : formatNumber(*d);
  if (const long long* i = std::get_if<long long>(&v)) return std::to_string(*i);
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  return std::get<std::string>(v);
}

void checkOptionValue(const OptionSpec& f, const OptionValue& v) {
  const std::string n = f.name();
  const bool ok = isReal(f.kind)                  ? std::holds_alternative<double>(v)
                  : f.kind == OptionKind::Integer ? std::holds_alternative<long long>(v)
                  : f.kind == OptionKind::Flag    ? std::holds_alternative<bool>(v)
                                                  : std::holds_alternative<std::string>(v);
  if (!ok) throw std::invalid_argument(n + ": wrong value type for this field");
  if (const long long* i = std::get_if<long long>(&v); i && (*i < f.min || *i > f.max))
    throw std::invalid_argument(n + ": must be between " + std::to_string(f.min) + " and " + std::to_string(f.max));
  if (const double* d = std::get_if<double>(&v); d && f.kind != OptionKind::Degrees && (*d < f.lo || *d > f.hi))
    throw std::invalid_argument(n + ": must be in " + rangeText(f));
  if (const std::string* s = std::get_if<std::string>(&v); s && f.kind == OptionKind::Choice) {
    for (const auto& c : f.choices)
      if (c == *s) return;
    throw std::invalid_argument(n + ": unknown choice '" + *s + "'");
  }
}

std::string fingerprintText(const OptionValues& values) {
  std::string out;
  for (const auto& [f, v] : values) out += f->name() + "=" + formatOptionValue(*f, v) + ";";
  return out;
}

std::string optionsYamlText(const OptionValues& values) {
  std::ostringstream out;
  std::string section;
  for (const auto& [f, v] : values) {
    if (f->section != section) {
      section = f->section;
      out << "\n" << section << ":\n";
    }
    out << "  " << f->key << ": " << formatOptionValue(*f, v) << "\n";
  }
  return out.str();
}

std::string optionsMarkdown(const OptionValues& values) {
  std::ostringstream out;
  out << "| option | type | default | unit | range | what it does | source |\n"
      << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& [f, v] : values) {
    std::string name = "`" + f->name() + "`";
    if (!f->flag.empty()) name += " (`" + f->flag.substr(0, f->flag.find(',')) + "`)";
    out << "| " << name << " | " << toString(f->kind) << " | `" << formatOptionValue(*f, v) << "` | "
        << cell(f->displayUnit()) << " | " << cell(rangeText(*f)) << " | " << cell(f->help) << " | " << cell(f->source)
        << " |\n";
  }
  return out.str();
}

}  // namespace hl
