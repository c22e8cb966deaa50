#pragma once
// Building an OptionTable: one call per field, with a generic accessor that serves both get
// and set. Include only where a table is defined.
//
//   OptionTable<MatchOptions> t;
//   OptionTableBuilder<MatchOptions> b(t, "match");
//   b.number("ratio", HL_OPTION(o.ratio), {.help = "Lowe's ratio test, 1 = off", .source = "Lowe 2004",
//            .flag = "--ratio"}, 0, 1);
//   b.choice("matcher", HL_OPTION(o.matcher), {"bf", "flann"}, {.help = "..."});
//   b.integer("seed", HL_OPTION(o.seed), {}, 0, INT_MAX).applies = [](const auto& o) { ... };

#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "util/csv.h"
#include "util/option_table.h"

// An accessor of one member: [](auto& o) -> auto& { return o.member; }.
#define HL_OPTION(expr) \
  [](auto& o) -> auto& { return expr; }

namespace hl {

// Designated initialisers name what they set; the default initialisers keep -Wextra quiet.
struct OptionDoc {
  std::string help{}, source{}, flag{}, unit{}, label{};
};

template <class T>
class OptionTableBuilder {
 public:
  OptionTableBuilder(OptionTable<T>& table, std::string section) : table_(table), section_(std::move(section)) {}

  // A double member in its own unit.
  template <class Ref>
  OptionField<T>& number(const std::string& key, Ref ref, OptionDoc doc = {},
                         double lo = -std::numeric_limits<double>::infinity(),
                         double hi = std::numeric_limits<double>::infinity()) {
    OptionField<T>& f = add(key, OptionKind::Number, std::move(doc));
    f.lo = lo;
    f.hi = hi;
    bindReal(f, ref);
    return f;
  }
  // A double member in metres (key ends in _m).
  template <class Ref>
  OptionField<T>& metres(const std::string& key, Ref ref, OptionDoc doc = {}, double lo = 0.0,
                         double hi = std::numeric_limits<double>::infinity()) {
    OptionField<T>& f = add(key, OptionKind::Metres, std::move(doc));
    f.lo = lo;
    f.hi = hi;
    bindReal(f, ref);
    return f;
  }
  // A double member in radians, written in degrees (key ends in _deg).
  template <class Ref>
  OptionField<T>& degrees(const std::string& key, Ref ref, OptionDoc doc = {},
                          double lo_deg = -std::numeric_limits<double>::infinity(),
                          double hi_deg = std::numeric_limits<double>::infinity()) {
    OptionField<T>& f = add(key, OptionKind::Degrees, std::move(doc));
    f.lo = lo_deg;  // a Degrees field's range is in degrees, as its text
    f.hi = hi_deg;
    bindReal(f, ref);
    return f;
  }
  // Any integer member; [min, max] is what a file, flag or form may give.
  template <class Ref>
  OptionField<T>& integer(const std::string& key, Ref ref, OptionDoc doc = {},
                          long long min = std::numeric_limits<int>::min(),
                          long long max = std::numeric_limits<int>::max()) {
    OptionField<T>& f = add(key, OptionKind::Integer, std::move(doc));
    f.min = min;
    f.max = max;
    f.get = [ref](const T& o) -> OptionValue { return static_cast<long long>(ref(o)); };
    f.set = [ref, spec = static_cast<const OptionSpec&>(f)](T& o, const OptionValue& v) {
      checkOptionValue(spec, v);
      ref(o) = static_cast<std::remove_reference_t<decltype(ref(o))>>(std::get<long long>(v));
    };
    return f;
  }
  template <class Ref>
  OptionField<T>& flag(const std::string& key, Ref ref, OptionDoc doc = {}) {
    OptionField<T>& f = add(key, OptionKind::Flag, std::move(doc));
    f.get = [ref](const T& o) -> OptionValue { return static_cast<bool>(ref(o)); };
    f.set = [ref, spec = static_cast<const OptionSpec&>(f)](T& o, const OptionValue& v) {
      checkOptionValue(spec, v);
      ref(o) = std::get<bool>(v);
    };
    return f;
  }
  // An optional positive double member as text: "" = unset (the data decides), else a number > 0.
  template <class Ref>
  OptionField<T>& optionalPositive(const std::string& key, Ref ref, OptionDoc doc = {}) {
    return textAs(
        key,
        [ref](const T& o) {
          const auto& v = ref(o);
          return v ? formatOptionValue(OptionSpec{}, OptionValue(*v)) : std::string();
        },
        [ref](T& o, const std::string& text) {
          if (text.empty()) return ref(o).reset();
          const auto v = parseNumber(text);
          if (!v || !(*v > 0)) throw std::invalid_argument("expected a positive number, got '" + text + "'");
          ref(o) = *v;
        },
        std::move(doc));
  }
  // A Flag stored in another form (e.g. inverted): `get` returns it, `put` stores it.
  template <class Get, class Put>
  OptionField<T>& flagAs(const std::string& key, Get get, Put put, OptionDoc doc = {}) {
    OptionField<T>& f = add(key, OptionKind::Flag, std::move(doc));
    f.get = [get](const T& o) -> OptionValue { return static_cast<bool>(get(o)); };
    f.set = [put, spec = static_cast<const OptionSpec&>(f)](T& o, const OptionValue& v) {
      checkOptionValue(spec, v);
      put(o, std::get<bool>(v));
    };
    return f;
  }
  // A std::string member holding one of `choices`.
  template <class Ref>
  OptionField<T>& choice(const std::string& key, Ref ref, std::vector<std::string> choices, OptionDoc doc = {}) {
    OptionField<T>& f = add(key, OptionKind::Choice, std::move(doc));
    f.choices = std::move(choices);
    f.get = [ref](const T& o) -> OptionValue { return std::string(ref(o)); };
    f.set = [ref, spec = static_cast<const OptionSpec&>(f)](T& o, const OptionValue& v) {
      checkOptionValue(spec, v);
      ref(o) = std::get<std::string>(v);
    };
    return f;
  }
  // A std::string member holding any text (Text).
  template <class Ref>
  OptionField<T>& text(const std::string& key, Ref ref, OptionDoc doc = {}) {
    OptionField<T>& f = add(key, OptionKind::Text, std::move(doc));
    f.get = [ref](const T& o) -> OptionValue { return std::string(ref(o)); };
    f.set = [ref, spec = static_cast<const OptionSpec&>(f)](T& o, const OptionValue& v) {
      checkOptionValue(spec, v);
      ref(o) = std::get<std::string>(v);
    };
    return f;
  }
  // A Text field stored in another form (a list, a size): `format` gives its text, `parse`
  // stores a text or throws std::invalid_argument saying what is wrong.
  template <class Format, class Parse>
  OptionField<T>& textAs(const std::string& key, Format format, Parse parse, OptionDoc doc = {}) {
    OptionField<T>& f = add(key, OptionKind::Text, std::move(doc));
    f.get = [format](const T& o) -> OptionValue { return std::string(format(o)); };
    f.set = [parse, spec = static_cast<const OptionSpec&>(f)](T& o, const OptionValue& v) {
      checkOptionValue(spec, v);
      try {
        parse(o, std::get<std::string>(v));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(spec.name() + ": " + e.what());
      }
    };
    return f;
  }
  // An enum member: `parse` is its fromString (std::optional), toString(e) its name;
  // `choices` the names in enum order.
  template <class Ref, class Parse>
  OptionField<T>& enumeration(const std::string& key, Ref ref, Parse parse, std::vector<std::string> choices,
                              OptionDoc doc = {}) {
    OptionField<T>& f = add(key, OptionKind::Choice, std::move(doc));
    f.choices = std::move(choices);
    f.get = [ref](const T& o) -> OptionValue { return toString(ref(o)); };
    f.set = [ref, parse, spec = static_cast<const OptionSpec&>(f)](T& o, const OptionValue& v) {
      checkOptionValue(spec, v);
      ref(o) = *parse(std::get<std::string>(v));
    };
    return f;
  }

 private:
  OptionField<T>& add(const std::string& key, OptionKind kind, OptionDoc doc) {
    OptionField<T> f;
    f.section = section_;
    f.key = key;
    f.kind = kind;
    f.help = std::move(doc.help);
    f.source = std::move(doc.source);
    f.flag = std::move(doc.flag);
    f.unit = std::move(doc.unit);
    f.label = std::move(doc.label);
    table_.push_back(std::move(f));
    return table_.back();
  }
  template <class Ref>
  static void bindReal(OptionField<T>& f, Ref ref) {
    f.get = [ref](const T& o) -> OptionValue { return static_cast<double>(ref(o)); };
    f.set = [ref, spec = static_cast<const OptionSpec&>(f)](T& o, const OptionValue& v) {
      checkOptionValue(spec, v);
      ref(o) = std::get<double>(v);
    };
  }

  OptionTable<T>& table_;
  std::string section_;
};

}  // namespace hl
