#include "util/yaml_util.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "util/csv.h"
#include "util/errors.h"

namespace hl {

namespace {

std::string keyText(const YAML::Node& k) { return k.IsScalar() ? k.Scalar() : std::string("(not a scalar)"); }

// Edit distance, for suggesting the known key a typo meant.
size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

void checkDuplicates(const YamlCtx& y, const YAML::Node& n, const std::string& field, int depth) {
  if (depth > 64) return;  // yaml-cpp has parsed it already; deeper nesting is not ours
  if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i) checkDuplicates(y, n[i], field + "[" + std::to_string(i) + "]", depth + 1);
  } else if (n.IsMap()) {
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string k = keyText(it->first);
      const std::string f = field.empty() ? k : field + "." + k;
      if (!seen.insert(k).second) y.fail(it->first, f, "key '" + k + "' appears twice in one mapping");
      checkDuplicates(y, it->second, f, depth + 1);
    }
  }
}

}  // namespace

YAML::Node YamlCtx::parse(const std::string& text) const {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw DatasetError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML syntax error: " + e.msg);
  }
  checkDuplicates(*this, root, "", 0);
  return root;
}

void YamlCtx::onlyKeys(const YAML::Node& map, const std::vector<std::string>& known, const std::string& field) const {
  if (!map.IsMap()) return;  // the caller's shape check names that
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string k = keyText(it->first);
    if (std::find(known.begin(), known.end(), k) != known.end()) continue;
    std::string best;
    size_t best_d = 3;  // suggest only close matches
    for (const auto& c : known)
      if (const size_t d = editDistance(k, c); d < best_d) best_d = d, best = c;
    std::string list;
    for (const auto& c : known) list += (list.empty() ? "" : ", ") + c;
    fail(it->first, field.empty() ? k : field + "." + k,
         "unknown key '" + k + "'" + (best.empty() ? "" : " (did you mean '" + best + "'?)") + "; known: " + list);
  }
}

int YamlCtx::lineOf(const YAML::Node& n) const {
  if (!n.IsDefined()) return 0;
  const int l = n.Mark().line;
  return l >= 0 ? l + 1 : 0;
}

void YamlCtx::fail(const YAML::Node& at, const std::string& field, const std::string& message) const {
  throw DatasetError(file, lineOf(at), field, message);
}

YAML::Node YamlCtx::required(const YAML::Node& map, const std::string& key, const std::string& field) const {
  if (!map.IsMap()) fail(map, field, "expected a mapping containing '" + key + "'");
  YAML::Node n = map[key];
  if (!n.IsDefined() || n.IsNull()) fail(map, field, "required field is missing");
  return n;
}

double YamlCtx::number(const YAML::Node& n, const std::string& field) const {
  if (!n.IsScalar()) fail(n, field, "expected a number");
  const auto v = parseNumber(n.Scalar());
  if (!v) fail(n, field, "expected a finite number, got '" + n.Scalar() + "'");
  return *v;
}

std::optional<double> YamlCtx::optionalNumber(const YAML::Node& map, const std::string& key,
                                              const std::string& field) const {
  if (!map.IsMap()) return std::nullopt;
  YAML::Node n = map[key];
  if (!n.IsDefined() || n.IsNull()) return std::nullopt;
  return number(n, field);
}

int YamlCtx::integer(const YAML::Node& n, const std::string& field, int min, int max) const {
  if (!n.IsScalar()) fail(n, field, "expected an integer");
  const auto v = parseInteger(n.Scalar());
  if (!v) fail(n, field, "expected an integer, got '" + n.Scalar() + "'");
  if (*v < min || *v > max)
    fail(n, field, "must be between " + std::to_string(min) + " and " + std::to_string(max) + ", got " + n.Scalar());
  return static_cast<int>(*v);
}

std::string YamlCtx::text(const YAML::Node& n, const std::string& field) const {
  if (!n.IsScalar()) fail(n, field, "expected text");
  return n.Scalar();
}

bool YamlCtx::boolean(const YAML::Node& n, const std::string& field) const {
  const std::string s = text(n, field);
  if (s == "true") return true;
  if (s == "false") return false;
  fail(n, field, "expected true or false, got '" + s + "'");
}

std::vector<double> YamlCtx::numbers(const YAML::Node& n, const std::string& field, size_t min_count,
                                     size_t max_count) const {
  if (!n.IsSequence()) fail(n, field, "expected a list of numbers");
  if (n.size() < min_count || n.size() > max_count)
    fail(n, field,
         min_count == max_count ? "expected " + std::to_string(min_count) + " numbers, got " + std::to_string(n.size())
                                : "expected " + std::to_string(min_count) + " to " + std::to_string(max_count) +
                                      " numbers, got " + std::to_string(n.size()));
  std::vector<double> out;
  for (size_t i = 0; i < n.size(); ++i) out.push_back(number(n[i], field + "[" + std::to_string(i) + "]"));
  return out;
}

std::string formatNumber(double v) {
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, ptr) : std::to_string(v);
}

std::string formatSignificant(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return formatNumber(std::strtod(buf, nullptr));
}

std::string formatDegrees(double radians) {
  const double deg = radians * (180.0 / 3.14159265358979323846);
  return formatNumber(std::round(deg * 1e9) / 1e9 + 0.0);  // + 0.0 turns -0 into 0
}

}  // namespace hl
