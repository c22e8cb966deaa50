// Writing native datasets: images stream into a hidden partial folder that is renamed into
// place only when complete, so an interrupted write leaves nothing that looks like a dataset.
#include <unistd.h>
#include <fstream>

#include "dataset/image_io.h"
#include "dataset/native_format.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/output_path.h"

namespace hl {

namespace fs = std::filesystem;

namespace {

void checkId(const std::string& id) {
  if (id.empty() || id.size() > 200) throw std::invalid_argument("snapshot id must have 1 to 200 characters");
  for (char c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
      throw std::invalid_argument("snapshot id '" + id + "' may contain letters, digits, '-', '_' and '.' only");
  if (id[0] == '.') throw std::invalid_argument("snapshot id '" + id + "' must not start with '.'");
}

}  // namespace

NativeWriter::NativeWriter(fs::path dest, Dataset meta, bool overwrite)
    : dest_(std::move(dest)), meta_(std::move(meta)), overwrite_(overwrite) {
  meta_.snapshots.clear();
  if (dest_.filename().empty()) dest_ = dest_.parent_path();
  std::error_code ec;
  const fs::file_status existing = fs::symlink_status(dest_, ec);
  if (fs::exists(existing) && !overwrite_)
    throw std::runtime_error(dest_.string() + " already exists (use --force to replace it)");
  if (fs::exists(existing) && !fs::is_directory(existing))
    throw std::invalid_argument(dest_.string() + " is " + fileKind(existing) +
                                ", not a dataset folder: refusing to replace it, even with --force");
  for (const auto& v : meta_.views)
    if (auto p = v.check(); !p.empty()) throw std::invalid_argument("view '" + v.name + "': " + p);
  const fs::path parent = dest_.has_parent_path() ? dest_.parent_path() : fs::path(".");
  fs::create_directories(parent);
  removeStaleSiblings(dest_);
  tmp_ = parent / ("." + dest_.filename().string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(tmp_);
  fs::create_directory(tmp_);
}

NativeWriter::~NativeWriter() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

void NativeWriter::add(Snapshot snap, const std::vector<View>& views) {
  checkId(snap.id);
  for (const auto& s : meta_.snapshots)
    if (s.id == snap.id) throw std::invalid_argument("duplicate snapshot id '" + snap.id + "'");
  if (views.size() != meta_.views.size())
    throw std::invalid_argument("snapshot '" + snap.id + "' has " + std::to_string(views.size()) +
                                " views, the dataset " + std::to_string(meta_.views.size()));
  snap.views.clear();
  for (size_t i = 0; i < views.size(); ++i) {
    const ViewSpec& spec = meta_.views[i];
    const View& v = views[i];
    if (v.image.size() != spec.imageSize() || v.image.depth() != CV_8U)
      throw std::invalid_argument("snapshot '" + snap.id + "' view '" + spec.name +
                                  "': 8-bit image of the spec's size expected");
    ViewFiles f;
    f.image = snap.id + "_" + spec.name + ".png";
    writeFileNew(tmp_ / f.image, encodePng(v.image, f.image));
    if (spec.has_depth()) {
      if (v.depth.type() != CV_32FC1 || v.depth.size() != spec.imageSize())
        throw std::invalid_argument("snapshot '" + snap.id + "' view '" + spec.name +
                                    "': float depth of the image's size expected");
      f.depth = snap.id + "_" + spec.name + "_depth.png";
      writeFileNew(tmp_ / f.depth, encodePng(encodeDepth(v.depth, spec.depth), f.depth));
    }
    snap.views.push_back(f);
  }
  meta_.snapshots.push_back(std::move(snap));
}

void NativeWriter::commit() {
  if (committed_) return;
  if (meta_.snapshots.empty()) throw std::runtime_error("refusing to write an empty dataset");
  writeFileNew(tmp_ / "snapshots.csv", nativeCsv(meta_));
  writeFileNew(tmp_ / "dataset.yaml", nativeYaml(meta_));
  if (fs::exists(dest_)) {
    // Replace: move the old one aside first so that a failure leaves one complete copy.
    const fs::path old = tmp_.parent_path() / ("." + dest_.filename().string() + ".old-" + std::to_string(::getpid()));
    fs::remove_all(old);
    fs::rename(dest_, old);
    fs::rename(tmp_, dest_);
    fs::remove_all(old);
  } else {
    fs::rename(tmp_, dest_);
  }
  committed_ = true;
}

}  // namespace hl
