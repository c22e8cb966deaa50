#include "eval/field_option_tables.h"

#include <stdexcept>

#include "homing/registry.h"
#include "util/csv.h"
#include "util/option_builders.h"
#include "util/text_lists.h"

namespace hl {

namespace {

std::string methodsText(const GridFieldOptions& o) {
  return o.methods == drivableMethodNames() ? "all" : joinItemList(o.methods);
}

void setMethods(GridFieldOptions& o, const std::string& text) {
  if (text == "all") {
    o.methods = drivableMethodNames();  // every method with a direction
    return;
  }
  std::vector<std::string> names = parseItemList(text);
  for (const std::string& name : names) methodInfo(name);  // throws naming the known methods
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
    b.optionalPositive("step_m", HL_OPTION(o.step),
                       {.help = "step of the simulated walk along the field (empty: the smaller grid spacing)",
                        .source = "HomingLab",
                        .flag = "--rr-step",
                        .unit = "m"});
    b.optionalPositive("radius_m", HL_OPTION(o.radius),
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
