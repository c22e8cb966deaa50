#include "parse.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <mutex>
#include <ostream>
#include <sstream>

#include "homing/registry.h"
#include "util/atomic_file.h"
#include "util/csv.h"
#include "util/errors.h"

namespace hl::cli {

std::optional<int> parseArgs(CLI::App& app, const std::vector<std::string>& args, Io io) {
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::CallForHelp&) {
    io.out << app.help();
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    io.err << app.get_name() << ": " << e.what() << "\n(run with --help for the options)\n";
    return kExitBadInput;
  }
  return std::nullopt;
}

void reportStaleRemoved(const std::string& command, const std::string& target, Io io) {
  for (const auto& p : removeStaleSiblings(target))
    io.err << command << ": removed " << p.string() << ", left by an interrupted run whose process is gone\n";
}

int reportException(const std::string& command, Io io) {
  try {
    throw;
  } catch (const Cancelled&) {
    io.err << "interrupted\n";
    return kExitInterrupted;
  } catch (const DatasetError& e) {
    io.err << "invalid: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const CLI::ValidationError& e) {
    io.err << command << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    io.err << command << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    io.err << command << ": error: " << e.what() << "\n";
    return kExitRuntime;
  }
}

std::vector<double> parseNumbers(const std::string& text, const std::string& option, size_t min_count,
                                 size_t max_count) {
  std::vector<double> out;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto v = parseNumber(part);
    if (!v) throw CLI::ValidationError(option, "'" + text + "' is not a comma-separated list of numbers");
    out.push_back(*v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.size() < min_count || out.size() > max_count)
    throw CLI::ValidationError(option, "'" + text + "' needs " + std::to_string(min_count) +
                                           (min_count == max_count ? "" : " to " + std::to_string(max_count)) +
                                           " numbers");
  return out;
}

std::pair<int, int> parseSize(const std::string& text, const std::string& option) {
  const size_t x = text.find('x');
  const auto a = parseInteger(text.substr(0, x)),
             b = x == std::string::npos ? std::nullopt : parseInteger(text.substr(x + 1));
  if (!a || !b || *a < 1 || *b < 1 || *a > 16384 || *b > 16384)
    throw CLI::ValidationError(option, "'" + text + "' is not a size like 320x240");
  return {static_cast<int>(*a), static_cast<int>(*b)};
}

std::pair<int, int> parseShard(const std::string& text, const std::string& option) {
  const size_t slash = text.find('/');
  const auto k = parseInteger(text.substr(0, slash)),
             n = slash == std::string::npos ? std::nullopt : parseInteger(text.substr(slash + 1));
  if (!k || !n || *n < 1 || *k < 1 || *k > *n || *n > 1000000)
    throw CLI::ValidationError(option, "'" + text + "' is not K/N with 1 <= K <= N (e.g. 3/8)");
  return {static_cast<int>(*k), static_cast<int>(*n)};
}

std::string jsonText(const nlohmann::json& j) {
  return j.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

std::vector<std::string> parseMethodList(const std::string& text, const std::string& option) {
  if (text == "all") return methodNames();
  const std::vector<std::string> names = splitList(text);
  if (names.empty()) throw CLI::ValidationError(option, "names no method");
  for (const auto& n : names) {
    try {
      methodInfo(n);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError(option, e.what());
    }
  }
  return names;
}

std::string methodListHelp() { return "a method, a comma-separated list, or all: " + methodNamesText(); }

}  // namespace hl::cli
