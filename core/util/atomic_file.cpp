#include "util/atomic_file.h"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace hl {

namespace fs = std::filesystem;

void writeFileAtomic(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()));
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << text;
    f.flush();
    if (!f) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write " + path.string());
    }
  }
  fs::rename(tmp, path);  // atomic within one file system
}

}  // namespace hl
