#include "eval/field_option_tables.h"

#include <stdexcept>

#include "homing/registry.h"
#include "util/csv.h"
#include "util/option_builders.h"
#include "util/yaml_util.h"

namespace hl {

namespace {

std::string methodsText(const GridFieldOptions& o) {
  if (o.methods == methodNames()) return "all";
  std::string s;
  for (const auto& m : o.methods) s += (s.empty() ? "" : ",") + m;
  return s;
}

void setMethods(GridFieldOptions& o, const std::string& text) {
  if (text == "all") {
    o.methods = methodNames();
    return;
  }
  std::vector<std::string> names;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    const std::string name = trim(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (name.empty()) throw std::invalid_argument("empty method name in '" + text + "'");
    methodInfo(name);  // throws naming the known methods
    names.push_back(name);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  o.methods = std::move(names);
}

std::string shardText(const GridFieldOptions& o) {
  return std::to_string(o.shard + 1) + "/" + std::to_string(o.shards);
}

void setShard(GridFieldOptions& o, const std::string& text) {
  const size_t slash = text.find('/');
  const auto k = slash == std::string::npos ? std::nullopt : parseInteger(text.substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : parseInteger(text.substr(slash + 1));
  if (!k || !n || *n < 1 || *k < 1 || *k > *n || *n > 1000000)
    throw std::invalid_argument("expected K/N with 1 <= K <= N, got '" + text + "'");
  o.shard = static_cast<int>(*k - 1);
  o.shards = static_cast<int>(*n);
}

// An optional positive number ("" = unset) of ReturnRatioOptions.
template <class Member>
auto optionalReal(Member member) {
  return std::pair{[member](const ReturnRatioOptions& o) {
                     const auto& v = member(o);
                     return v ? formatNumber(*v) : std::string();
                   },
                   [member](ReturnRatioOptions& o, const std::string& text) {
                     if (text.empty()) return member(o).reset();
                     const auto v = parseNumber(text);
                     if (!v || !(*v > 0)) throw std::invalid_argument("expected a positive number, got '" + text + "'");
                     member(o) = *v;
                   }};
}

}  // namespace

const OptionTable<GridFieldOptions>& fieldOptionTable() {
  static const OptionTable<GridFieldOptions> table = [] {
    OptionTable<GridFieldOptions> t;
    OptionTableBuilder<GridFieldOptions> b(t, "field");
    b.textAs("methods", methodsText, setMethods,
             {.help = "a method, a comma-separated list, or all: " + methodNamesText(), .flag = "--method"});
    b.integer("threads", HL_OPTION(o.threads),
              {.help = "pairs in parallel (0 = all cores); results do not depend on it", .flag = "--threads"}, 0, 4096);
    b.textAs("shard", shardText, setShard,
             {.help = "K/N: compute only pairs k with k mod N = K-1 and write only their rows (join the shards' CSVs "
                      "with `hominglab-cli merge`)",
              .flag = "--shard"});
    return t;
  }();
  return table;
}

const OptionTable<ReturnRatioOptions>& returnRatioOptionTable() {
  static const OptionTable<ReturnRatioOptions> table = [] {
    OptionTable<ReturnRatioOptions> t;
    OptionTableBuilder<ReturnRatioOptions> b(t, "return_ratio");
    const auto [sf, sp] = optionalReal(HL_OPTION(o.step));
    b.textAs("step_m", sf, sp,
             {.help = "step of the simulated walk along the field (empty: the smaller grid spacing)",
              .source = "HomingLab",
              .flag = "--rr-step",
              .unit = "m"});
    const auto [rf, rp] = optionalReal(HL_OPTION(o.radius));
    b.textAs("radius_m", rf, rp,
             {.help = "home is reached within this distance (empty: 1.5 smaller grid spacings)",
              .source = "HomingLab",
              .flag = "--rr-radius",
              .unit = "m"});
    b.textAs(
        "max_steps",
        [](const ReturnRatioOptions& o) { return o.max_steps ? std::to_string(*o.max_steps) : std::string(); },
        [](ReturnRatioOptions& o, const std::string& text) {
          if (text.empty()) return o.max_steps.reset();
          const auto v = parseInteger(text);
          if (!v || *v < 1 || *v > 1000000)
            throw std::invalid_argument("expected a positive integer, got '" + text + "'");
          o.max_steps = static_cast<int>(*v);
        },
        {.help = "step limit of a walk (empty: 2 (nx + ny))", .source = "HomingLab", .flag = "--rr-steps"});
    return t;
  }();
  return table;
}

}  // namespace hl
