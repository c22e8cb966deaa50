#pragma once
// Form fields from an option table (util/option_table.h): label, unit, range, tooltip (help,
// source and the --set name) and visibility (OptionField::applies) all come from the rows, so
// the GUI's forms cannot drift from files and flags.
//
//   FormBinder<PlaybackOptions> b(&value, check);
//   auto fields = tableFormFields(b, matchOptionTable(), [](auto& o) -> auto& { return o.features.match; });
//   auto* form = new OptionsForm(std::move(fields), b.check());

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/angles.h"
#include "util/option_table.h"
#include "widgets/options_form.h"

namespace hl {

// The row's label: OptionSpec::label, else its key without the unit suffix the editor shows.
QString optionLabel(const OptionSpec& f);
// The editor's shape for a row: kind, unit suffix, range, decimals and tooltip (no accessors).
FormField optionFormField(const OptionSpec& f, double default_value);

// `sub` maps the bound value to the struct the table describes. Degrees rows are shown in
// degrees; fields that do not apply to the current value are hidden. `section`: only its rows
// ("" = all). The table must outlive the fields (the tables are static).
template <class T, class U, class Sub>
std::vector<FormField> tableFormFields(const FormBinder<T>& b, const OptionTable<U>& table, Sub sub,
                                       const std::string& section = "") {
  const T defaults{};
  std::vector<FormField> out;
  for (const OptionField<U>& row : table) {
    if (!section.empty() && row.section != section) continue;
    const OptionField<U>* f = &row;
    const OptionValue d = f->get(sub(defaults));
    const double dv = std::holds_alternative<double>(d) ? std::get<double>(d) : 0.0;
    const bool degrees = f->kind == OptionKind::Degrees;
    FormField field = b.bind(
        optionFormField(*f, degrees ? rad2deg(dv) : dv),
        [f, sub, degrees](const T& o) -> FormValue {
          FormValue v = f->get(sub(o));
          return degrees ? FormValue(rad2deg(std::get<double>(v))) : v;
        },
        [f, sub, degrees](T& o, const FormValue& v) {
          try {
            f->set(sub(o), degrees ? FormValue(deg2rad(std::get<double>(v))) : v);
          } catch (const std::invalid_argument&) {
            // outside the row's range: the editor's range prevents it; the value stays as it was
          }
        });
    if (f->applies) field.shown = [f, sub, value = b.value()] { return f->appliesTo(sub(*value)); };
    out.push_back(std::move(field));
  }
  return out;
}

}  // namespace hl
