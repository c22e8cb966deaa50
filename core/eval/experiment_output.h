#pragma once
// What an experiment produces: named text files (CSV, JSON, SVG) and a summary for the
// terminal. Experiments compute everything first and write last, so a cancelled run writes
// nothing; each file is written atomically (util/atomic_file.h).
//
//   hl::ExperimentOutput out;
//   out.files.push_back({"bon-fields.csv", csv});
//   hl::writeExperimentOutput("results/bon", out);   // creates the folder if needed

#include <filesystem>
#include <string>
#include <vector>

namespace hl {

struct ExperimentFile {
  std::string name;     // file name inside the output folder: letters, digits, '-', '_', '.'
  std::string content;  // the file's bytes
};

struct ExperimentOutput {
  std::vector<ExperimentFile> files;
  std::string summary;  // a short table for the terminal
};

// Creates `dir` (and parents) and writes every file atomically. Throws std::invalid_argument
// for a bad or repeated file name (checked before anything is written), std::runtime_error
// (or std::filesystem::filesystem_error) when writing fails.
void writeExperimentOutput(const std::filesystem::path& dir, const ExperimentOutput& out);

}  // namespace hl
