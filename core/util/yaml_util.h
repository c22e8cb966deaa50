#pragma once
// yaml-cpp access with errors that name file, line and field.
//
//   hl::YamlCtx y{file};
//   double s = y.number(node["scale_m"], "depth.scale_m");
//   y.onlyKeys(node, {"encoding", "scale_m"}, "depth");   // "depth.sacle_m: unknown key ..."

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace hl {

struct YamlCtx {
  std::filesystem::path file;

  // Throws DatasetError on syntax errors and on a key given twice in one mapping (yaml-cpp
  // would keep the first silently), naming the line of the second.
  YAML::Node parse(const std::string& text) const;
  // Refuses a key of `map` outside `known` (a typo would otherwise be ignored), naming it, its
  // line and the closest known key. `field` is the mapping's path ("" for the top level).
  void onlyKeys(const YAML::Node& map, const std::vector<std::string>& known, const std::string& field) const;
  [[noreturn]] void fail(const YAML::Node& at, const std::string& field, const std::string& message) const;
  int lineOf(const YAML::Node& n) const;  // 1-based, 0 if unknown

  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& field) const;
  double number(const YAML::Node& n, const std::string& field) const;
  std::optional<double> optionalNumber(const YAML::Node& map, const std::string& key, const std::string& field) const;
  int integer(const YAML::Node& n, const std::string& field, int min, int max) const;
  std::string text(const YAML::Node& n, const std::string& field) const;
  bool boolean(const YAML::Node& n, const std::string& field) const;
  std::vector<double> numbers(const YAML::Node& n, const std::string& field, size_t min_count, size_t max_count) const;
};

// Shortest text that reads back to the same double.
std::string formatNumber(double v);
// `digits` significant digits, shortest form (for fitted coefficients).
std::string formatSignificant(double v, int digits);
// Radians written as degrees, rounded to 1e-9 degree so that 30 degrees reads "30".
std::string formatDegrees(double radians);

}  // namespace hl
