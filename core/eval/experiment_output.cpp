#include "eval/experiment_output.h"

#include <cctype>
#include <set>
#include <stdexcept>

#include "util/atomic_file.h"

namespace hl {

void writeExperimentOutput(const std::filesystem::path& dir, const ExperimentOutput& out) {
  std::set<std::string> names;
  for (const auto& f : out.files) {
    bool ok = !f.name.empty() && f.name.size() <= 200 && f.name.front() != '.';
    for (char c : f.name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.');
    if (!ok) throw std::invalid_argument("experiment output: bad file name '" + f.name + "'");
    if (!names.insert(f.name).second) throw std::invalid_argument("experiment output: file '" + f.name + "' twice");
  }
  std::filesystem::create_directories(dir);
  for (const auto& f : out.files) writeFileAtomic(dir / f.name, f.content);
}

}  // namespace hl
