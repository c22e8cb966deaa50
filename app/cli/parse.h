#pragma once
// CLI11 glue shared by the subcommands: parse argument vectors, print help and errors to
// the command's streams, and map failures to exit codes.
//
//   CLI::App app{"describe a dataset"};  app.add_option(...);
//   if (auto rc = parseArgs(app, args, io)) return *rc;   // help printed or usage error

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "jobs/progress.h"

namespace hl::cli {

std::optional<int> parseArgs(CLI::App& app, const std::vector<std::string>& args, Io io);

// Call inside `catch (...)`: prints the exception being handled and returns its exit code:
// bad input (DatasetError, invalid options, std::invalid_argument) 2, Cancelled 130, else 1.
int reportException(const std::string& command, Io io);

// JSON text for output, indented by one; bytes that are not UTF-8 (a Latin-1 folder name, a
// damaged "about" line) become U+FFFD instead of aborting the dump.
std::string jsonText(const nlohmann::json& j);

// Removes what interrupted runs writing `target` left beside it (partial folders and
// temporaries of processes that are gone), saying so on stderr.
void reportStaleRemoved(const std::string& command, const std::string& target, Io io);

// "3x4" -> {3, 4}; "1.5,2" -> {1.5, 2}. Throw CLI::ValidationError with the option's name.
std::pair<int, int> parseSize(const std::string& text, const std::string& option);

// "3/8" -> {3, 8}: shard K (1-based) of N. Throws CLI::ValidationError naming the option.
std::pair<int, int> parseShard(const std::string& text, const std::string& option);
// "a,,b" -> {"a", "b"}: the items of a comma-separated option, empty ones dropped.
std::vector<std::string> splitList(const std::string& text);

// --method: "all" -> every method of the table; "a,b" -> {"a", "b"}, each checked against the
// table (CLI::ValidationError naming `option` and the known methods). methodListHelp() is its help.
std::vector<std::string> parseMethodList(const std::string& text, const std::string& option);
std::string methodListHelp();

std::vector<double> parseNumbers(const std::string& text, const std::string& option, size_t min_count,
                                 size_t max_count);

}  // namespace hl::cli
