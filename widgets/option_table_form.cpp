#include "widgets/option_table_form.h"

#include <algorithm>
#include <climits>
#include <stdexcept>

namespace hl {

namespace {

// Decimals that show `v` exactly, plus two for finer edits, in [3, 8].
int decimalsFor(double v) {
  int d = 0;
  while (d < 8 &&
         std::fabs(std::round(v * std::pow(10.0, d)) / std::pow(10.0, d) - v) > 1e-12 * std::max(1.0, std::fabs(v)))
    ++d;
  return std::clamp(d + 2, 3, 8);
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

QString optionLabel(const OptionSpec& f) {
  if (!f.label.empty()) return QString::fromStdString(f.label);
  std::string label = f.key;
  for (const char* unit : {"_deg", "_m"})
    if (endsWith(label, unit)) label.resize(label.size() - std::string(unit).size());  // the editor shows the unit
  return QString::fromStdString(label);
}

FormField optionFormField(const OptionSpec& f, double default_value) {
  FormField out;
  out.key = f.name();
  out.label = optionLabel(f);
  std::string tip = f.help;
  if (!f.source.empty()) tip += "\nSource: " + f.source;
  tip += "\n" + f.name() + " in option files, --set " + f.name() + "=VALUE";
  if (!f.flag.empty()) tip += " or " + f.flag.substr(0, f.flag.find(','));
  out.tooltip = QString::fromStdString(tip);
  const std::string unit = f.displayUnit();
  out.suffix = unit.empty() ? QString() : QString::fromStdString(unit == "°" ? unit : " " + unit);
  switch (f.kind) {
    case OptionKind::Number:
    case OptionKind::Degrees:
    case OptionKind::Metres:
      out.kind = FormFieldKind::Number;
      out.min = std::isfinite(f.lo) ? f.lo : -1e6;
      out.max = std::isfinite(f.hi) ? f.hi : 1e6;
      out.decimals = decimalsFor(default_value);
      out.step = out.decimals >= 4 ? 0.01 : 0.1;
      break;
    case OptionKind::Integer:
      out.kind = FormFieldKind::Integer;
      out.min = static_cast<double>(std::max<long long>(f.min, INT_MIN));
      out.max = static_cast<double>(std::min<long long>(f.max, INT_MAX));
      break;
    case OptionKind::Flag: out.kind = FormFieldKind::Flag; break;
    case OptionKind::Choice:
      out.kind = FormFieldKind::Choice;
      out.choices = f.choices;
      break;
    case OptionKind::Text:  // only experiment, load and simulation tables have them; no form shows those
      throw std::logic_error(f.name() + ": a text option has no form editor");
  }
  return out;
}

}  // namespace hl
