#include "util/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "util/output_path.h"

namespace hl {

namespace fs = std::filesystem;

namespace {

std::runtime_error writeError(const fs::path& path, const std::string& why) {
  return std::runtime_error("cannot write " + path.string() + ": " + why);
}

// Writes all of `text` to a new or existing file opened with `flags`; false on any error
// (errno set), the descriptor closed either way.
bool writeAll(const fs::path& path, int flags, const std::string& text) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = n < 0 ? errno : EIO;
      ::close(fd);
      errno = e;
      return false;
    }
    done += static_cast<size_t>(n);
  }
  return ::close(fd) == 0;
}

void writeReplacing(const fs::path& target, const std::string& text) {
  removeStaleSiblings(target);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const fs::path tmp = dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()));
  if (!writeAll(tmp, O_WRONLY | O_CREAT | O_TRUNC, text)) {
    const std::string why = std::strerror(errno);
    std::error_code ec;
    fs::remove(tmp, ec);
    throw writeError(target, why);
  }
  std::error_code ec;
  const fs::file_status old = fs::status(target, ec);
  if (fs::is_regular_file(old)) fs::permissions(tmp, old.permissions(), ec);  // keep the file's mode
  fs::rename(tmp, target, ec);                                                // atomic within one file system
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw writeError(target, ec.message());
  }
}

void writeTarget(const OutputTarget& t, const std::string& text) {
  if (!t.stream) return writeReplacing(t.path, text);
  if (!writeAll(t.path, O_WRONLY, text)) throw writeError(t.path, std::strerror(errno));
}

}  // namespace

bool processAlive(long pid) {
  if (pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

std::vector<fs::path> removeStaleSiblings(const fs::path& target) {
  std::vector<fs::path> removed;
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string stem = "." + target.filename().string() + ".";
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= stem.size() || name.compare(0, stem.size(), stem) != 0) continue;
    const std::string rest = name.substr(stem.size());
    const size_t dash = rest.find('-');
    if (dash == std::string::npos) continue;
    const std::string kind = rest.substr(0, dash), pid = rest.substr(dash + 1);
    if ((kind != "tmp" && kind != "partial" && kind != "old") || pid.empty() || pid.size() > 9 ||
        pid.find_first_not_of("0123456789") != std::string::npos)
      continue;
    if (processAlive(std::stol(pid))) continue;
    std::error_code rm;
    fs::remove_all(it->path(), rm);
    if (!rm) removed.push_back(it->path());
  }
  return removed;
}

void writeFileAtomic(const fs::path& path, const std::string& text) {
  writeTarget(resolveOutput("", path, OutputUse::File), text);
}

void writeOutput(const fs::path& path, const std::string& text) {
  writeTarget(resolveOutput("", path, OutputUse::FileOrStream), text);
}

void writeFileNew(const fs::path& path, const std::string& text) {
  if (!writeAll(path, O_WRONLY | O_CREAT | O_EXCL, text)) {
    const int e = errno;
    std::error_code ec;
    if (e != EEXIST) fs::remove(path, ec);  // not someone else's file
    throw writeError(path, std::strerror(e));
  }
}

}  // namespace hl
