#pragma once
// An append-only record of finished work units, so that a killed run resumes where it
// stopped (field pairs, experiment trials). Each record is flushed and fsync'ed before
// record() returns; a record torn by a kill fails its checksum and is dropped (and cut off)
// when the journal is opened again.
//
//   hl::Journal j(out / ".field.journal", options_fingerprint);
//   for (int k = 0; k < n; ++k)
//     if (!j.has(k)) j.record(k, computeRows(k));     // thread-safe
//   writeOutputs(j.done());  j.remove();             // the final files are written first
//
// File: a first line "hominglab-journal 1 <fnv1a-64 of the fingerprint, hex>", then per
// record a line "unit <k> <bytes> <fnv1a-64 of the payload, hex>" followed by the payload
// bytes and a newline.

#include <filesystem>
#include <map>
#include <mutex>
#include <string>

namespace hl {

// 64-bit FNV-1a of `s`, as 16 lowercase hex digits (stable across runs and machines).
std::string fnv1aHex(const std::string& s);

class Journal {
 public:
  // Opens or creates `path` (and its folder). Throws std::runtime_error naming the file if it
  // cannot be opened, or if it exists with another fingerprint (a run with other options:
  // the message says to delete it to start over).
  Journal(std::filesystem::path path, const std::string& fingerprint);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  bool has(long long unit) const;
  // Units finished so far (those found at open plus those recorded since), by unit.
  std::map<long long, std::string> done() const;
  size_t resumed() const { return resumed_; }  // units that were found at open
  // Appends one unit durably. Throws std::runtime_error naming the file on a write error.
  void record(long long unit, const std::string& payload);
  // Deletes the file (call after the final outputs are written).
  void remove();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  mutable std::mutex mutex_;
  std::map<long long, std::string> done_;
  size_t resumed_ = 0;
  int fd_ = -1;
};

}  // namespace hl
