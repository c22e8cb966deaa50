#include "option_flags.h"

#include <stdexcept>

#include <CLI/CLI.hpp>

#include "util/errors.h"

namespace hl::cli {

namespace {

// "" when `text` is a valid value of the field, else the message (the file reader's).
std::string validate(const OptionSpec& f, const std::string& text) {
  try {
    parseOptionValue(f, text, "", 0);
    return "";
  } catch (const DatasetError& e) {
    return e.message();
  }
}

std::string helpText(const OptionSpec& f, bool mention_set) {
  std::string h = f.help;
  if (const std::string u = f.displayUnit(); !u.empty() && f.kind != OptionKind::Choice) h += " [" + u + "]";
  if (f.kind == OptionKind::Choice) h += " (" + joinNames(f.choices) + ")";
  return mention_set ? h + "; --set " + f.name() : h;
}

}  // namespace

void OptionFlags::bind(CLI::App& app, const OptionSpec& spec, const std::string& default_text,
                       std::function<void(const OptionValue&)> set, bool dedicated) {
  bindings_.push_back({&spec, std::move(set)});
  given_.emplace_back();
  if (!dedicated || spec.flag.empty()) return;
  std::optional<std::string>& slot = given_.back();
  if (spec.kind == OptionKind::Flag) {
    app.add_flag_function(
        spec.flag, [&slot](std::int64_t n) { slot = n > 0 ? "true" : "false"; },
        helpText(spec, mention_set) + " (default " + default_text + ")");
    return;
  }
  app.add_option_function<std::string>(
         spec.flag, [&slot](const std::string& s) { slot = s; }, helpText(spec, mention_set))
      ->default_str(default_text)
      ->type_name(spec.kind == OptionKind::Integer  ? "INT"
                  : spec.kind == OptionKind::Choice ? "NAME"
                  : spec.kind == OptionKind::Text   ? "TEXT"
                                                    : "FLOAT")
      ->check(CLI::Validator([&spec](std::string& s) { return validate(spec, s); }, "", ""));
}

const OptionFlags::Binding* OptionFlags::find(const std::string& name) const {
  for (const auto& b : bindings_)
    if (b.spec->name() == name) return &b;
  return nullptr;
}

void OptionFlags::addSet(CLI::App& app) {
  app.add_option("--set", sets_,
                 "set any option by name, as in files: SECTION.KEY=VALUE (repeatable; docs/options.md lists them; "
                 "applied after --preset and the other flags)")
      ->type_name("SECTION.KEY=VALUE")
      ->allow_extra_args(false)  // one value per --set: a positional argument after it stays one
      ->check(CLI::Validator(
          [this](std::string& s) -> std::string {
            const auto eq = s.find('=');
            if (eq == std::string::npos) return "expected SECTION.KEY=VALUE, got '" + s + "'";
            const Binding* b = find(s.substr(0, eq));
            if (!b) {
              std::vector<std::string> names;
              for (const auto& x : bindings_) names.push_back(x.spec->name());
              return "unknown option '" + s.substr(0, eq) + "' (known: " + joinNames(names) + ")";
            }
            const std::string e = validate(*b->spec, s.substr(eq + 1));
            return e.empty() ? "" : b->spec->name() + ": " + e;
          },
          "", ""));
}

void OptionFlags::apply() const {
  for (size_t i = 0; i < bindings_.size(); ++i)
    if (given_[i]) {
      const OptionSpec& spec = *bindings_[i].spec;
      try {
        bindings_[i].set(parseOptionValue(spec, *given_[i], "command line", 0));
      } catch (const std::invalid_argument& e) {  // a text field's own check: name the flag given
        std::string m = e.what();
        if (m.rfind(spec.name() + ": ", 0) == 0) m = m.substr(spec.name().size() + 2);
        throw std::invalid_argument(spec.flag.substr(0, spec.flag.find(',')) + ": " + m);
      }
    }
  for (const std::string& s : sets_) {
    const auto eq = s.find('=');
    const Binding* b = find(s.substr(0, eq));
    b->set(parseOptionValue(*b->spec, s.substr(eq + 1), "--set", 0));
  }
}

bool OptionFlags::given(const std::string& name) const {
  for (size_t i = 0; i < bindings_.size(); ++i)
    if (given_[i] && bindings_[i].spec->name() == name) return true;
  for (const std::string& s : sets_)
    if (s.substr(0, s.find('=')) == name) return true;
  return false;
}

}  // namespace hl::cli
