#include "util/output_path.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace hl {

namespace fs = std::filesystem;

namespace {

std::string named(const std::string& option, const fs::path& path) {
  return (option.empty() ? std::string() : option + " ") + path.string();
}

// The absolute, link-free form of a path that may not exist yet.
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : r;
}

}  // namespace

std::string fileKind(const fs::file_status& s) {
  switch (s.type()) {
    case fs::file_type::regular: return "a regular file";
    case fs::file_type::directory: return "a folder";
    case fs::file_type::symlink: return "a symbolic link";
    case fs::file_type::block: return "a block device";
    case fs::file_type::character: return "a character device";
    case fs::file_type::fifo: return "a named pipe";
    case fs::file_type::socket: return "a socket";
    case fs::file_type::not_found: return "missing";
    default: return "an unknown kind of file";
  }
}

OutputTarget resolveOutput(const std::string& option, const fs::path& path, OutputUse use) {
  if (path.empty()) throw std::invalid_argument(named(option, path) + ": empty output path");
  std::error_code ec;
  const fs::file_status link = fs::symlink_status(path, ec);
  OutputTarget t{path, false};
  if (fs::is_symlink(link)) {
    const fs::path target = fs::read_symlink(path, ec);
    if (ec) throw std::runtime_error(named(option, path) + ": cannot read the symbolic link: " + ec.message());
    if (!fs::exists(fs::status(path, ec)))
      throw std::invalid_argument(named(option, path) + " is a symbolic link to " + target.string() +
                                  ", which does not exist: refusing to write through it");
    t.path = fs::canonical(path, ec);  // every link of a chain followed: only the file is replaced
    if (ec) throw std::runtime_error(named(option, path) + ": cannot resolve the symbolic link: " + ec.message());
  }
  const fs::file_status s = fs::status(path, ec);  // follows links
  switch (s.type()) {
    case fs::file_type::not_found:
    case fs::file_type::regular: return t;
    case fs::file_type::fifo:
    case fs::file_type::character:
      if (use == OutputUse::FileOrStream) {
        t.stream = true;
        return t;
      }
      throw std::invalid_argument(named(option, path) + " is " + fileKind(s) +
                                  ": this output has sibling files and is replaced atomically, so it must be a "
                                  "regular file");
    default:
      throw std::invalid_argument(named(option, path) + " is " + fileKind(s) + ", not a regular file: refusing to " +
                                  "replace it");
  }
}

bool pathWithin(const fs::path& inner, const fs::path& outer) {
  auto parts = [](const fs::path& p) {
    std::vector<fs::path> v;
    for (const auto& c : resolved(p))
      if (!c.empty() && c != ".") v.push_back(c);
    return v;
  };
  const auto in = parts(inner), out = parts(outer);
  return out.size() <= in.size() && std::equal(out.begin(), out.end(), in.begin());
}

void refuseOutputInside(const std::string& option, const fs::path& out, const fs::path& input,
                        const std::string& input_kind) {
  if (out.empty() || input.empty()) return;
  if (pathWithin(out, input))
    throw std::invalid_argument(named(option, out) + " is " + (pathWithin(input, out) ? "the " : "inside the ") +
                                input_kind + " " + input.string() + " being read: refusing to write there");
}

}  // namespace hl
