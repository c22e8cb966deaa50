#pragma once
// Whole-file writes that a kill never leaves half done: the text goes to a temporary file
// `.NAME.tmp-PID` in the target's folder, which is then renamed over the target (atomic within
// one file system). The target's rules are those of util/output_path.h: a symbolic link is
// written through (the link stays), a non-regular file is refused; an existing file keeps its
// permissions. A temporary is removed on every error path, and temporaries of the same name
// left by processes that no longer run (a kill -9) are removed by the next write.
//
//   hl::writeFileAtomic("results/field.json", json);   // std::runtime_error naming the file on a
//                                                      // write error, std::invalid_argument on a refused target
//   hl::writeOutput("/dev/stdout", json);              // a pipe or device is written directly

#include <filesystem>
#include <string>
#include <vector>

namespace hl {

void writeFileAtomic(const std::filesystem::path& path, const std::string& text);

// As writeFileAtomic, but a named pipe or character device is written directly (a stream).
void writeOutput(const std::filesystem::path& path, const std::string& text);

// Writes a new file inside a private folder of this process (a dataset being assembled):
// no temporary, since the folder itself is renamed into place when complete.
void writeFileNew(const std::filesystem::path& path, const std::string& text);

// Removes `.NAME.tmp-PID` / `.NAME.partial-PID` / `.NAME.old-PID` siblings of `target` whose
// process is gone; returns what was removed.
std::vector<std::filesystem::path> removeStaleSiblings(const std::filesystem::path& target);

// True while a process with this id exists (signals may not be deliverable to it).
bool processAlive(long pid);

}  // namespace hl
