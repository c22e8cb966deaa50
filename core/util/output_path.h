#pragma once
// Where a command may write: checked before any work is done, so that a result never replaces
// something that is not an ordinary file and never lands inside the data being read.
//
//   const auto target = hl::resolveOutput("--out", out);        // std::invalid_argument naming both
//   hl::refuseOutputInside("--out", out, dataset.root);         // "... is inside the dataset ..."
//
// Rules: a symbolic link is followed to its target (the link itself stays); a dangling link,
// a folder, a block device or a socket is refused; a named pipe or a character device
// (/dev/null, /dev/stdout, a shell's >(...)) is refused unless the output may be a stream,
// and then it is written directly instead of atomically.

#include <filesystem>
#include <string>

namespace hl {

enum class OutputUse {
  File,          // a file that must be replaced atomically (results with siblings, journals)
  FileOrStream,  // a single output a user may pipe somewhere
};

struct OutputTarget {
  std::filesystem::path path;  // where the bytes go: the link's target for a symbolic link
  bool stream = false;         // write directly, in order, without a temporary file
};

// `option` names the flag in messages ("--out"); empty for internal files.
OutputTarget resolveOutput(const std::string& option, const std::filesystem::path& path,
                           OutputUse use = OutputUse::File);

// Refuses `out` when it is `input` or lies inside it (links resolved on both sides).
void refuseOutputInside(const std::string& option, const std::filesystem::path& out, const std::filesystem::path& input,
                        const std::string& input_kind = "dataset");

// True when `inner` is `outer` or lies inside it, after resolving links (for paths that
// need not exist yet: the existing part is resolved).
bool pathWithin(const std::filesystem::path& inner, const std::filesystem::path& outer);

// What `path` is, in words, for messages: "a named pipe", "a folder", ...
std::string fileKind(const std::filesystem::file_status& s);

}  // namespace hl
