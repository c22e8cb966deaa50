#include "util/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hl {

namespace {

constexpr const char* kMagic = "hominglab-journal 1 ";

std::runtime_error fileError(const std::filesystem::path& p, const std::string& what) {
  return std::runtime_error(p.string() + ": " + what);
}

std::string readAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw fileError(p, "cannot read the journal");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Parses records from `text` after the header; returns the byte length of the valid prefix.
size_t parseRecords(const std::string& text, size_t pos, std::map<long long, std::string>& out) {
  while (pos < text.size()) {
    const size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) break;
    std::istringstream line(text.substr(pos, eol - pos));
    std::string word, hash;
    long long unit = 0;
    size_t bytes = 0;
    if (!(line >> word >> unit >> bytes >> hash) || word != "unit") break;
    const size_t start = eol + 1;
    if (bytes > text.size() || start + bytes + 1 > text.size() || text[start + bytes] != '\n') break;
    std::string payload = text.substr(start, bytes);
    if (fnv1aHex(payload) != hash) break;
    out[unit] = std::move(payload);
    pos = start + bytes + 1;
  }
  return pos;
}

void writeAllFd(int fd, const std::string& s, const std::filesystem::path& p) {
  size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw fileError(p, std::string("cannot write the journal: ") + std::strerror(errno));
    }
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) throw fileError(p, std::string("cannot sync the journal: ") + std::strerror(errno));
}

}  // namespace

std::string fnv1aHex(const std::string& s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  static const char* kHex = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) out[static_cast<size_t>(i)] = kHex[h & 0xf];
  return out;
}

Journal::Journal(std::filesystem::path path, const std::string& fingerprint) : path_(std::move(path)) {
  const std::string header = std::string(kMagic) + fnv1aHex(fingerprint) + "\n";
  if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path());
  size_t valid = 0;
  bool fresh = true;
  if (std::filesystem::exists(path_)) {
    const std::string text = readAll(path_);
    // A kill while the header was being written leaves a prefix of it: start afresh.
    const bool torn_header = text.size() < header.size() && header.compare(0, text.size(), text) == 0;
    if (!text.empty() && !torn_header) {
      if (text.rfind(kMagic, 0) != 0) throw fileError(path_, "not a HomingLab journal; delete it to start over");
      if (text.compare(0, header.size(), header) != 0)
        throw fileError(path_, "journal of a run with other options; delete it to start over");
      valid = parseRecords(text, header.size(), done_);
      resumed_ = done_.size();
      fresh = false;
    }
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw fileError(path_, std::string("cannot open the journal: ") + std::strerror(errno));
  // Cut a torn last record off, so that appends follow the valid prefix.
  if (::ftruncate(fd_, static_cast<off_t>(fresh ? 0 : valid)) != 0 || ::lseek(fd_, 0, SEEK_END) < 0) {
    ::close(fd_);
    throw fileError(path_, std::string("cannot prepare the journal: ") + std::strerror(errno));
  }
  if (fresh) writeAllFd(fd_, header, path_);
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

bool Journal::has(long long unit) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_.count(unit) != 0;
}

std::map<long long, std::string> Journal::done() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_;
}

void Journal::record(long long unit, const std::string& payload) {
  const std::string rec = "unit " + std::to_string(unit) + " " + std::to_string(payload.size()) + " " +
                          fnv1aHex(payload) + "\n" + payload + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  if (fd_ < 0) throw fileError(path_, "journal already removed");
  writeAllFd(fd_, rec, path_);
  done_[unit] = payload;
}

void Journal::remove() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace hl
