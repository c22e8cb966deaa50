#include "dataset/import_convert.h"

#include "dataset/load.h"
#include "dataset/native_format.h"
#include "util/output_path.h"

namespace hl {

namespace fs = std::filesystem;

void convertToNative(const Dataset& src, const fs::path& dest, bool overwrite, const JobContext& ctx) {
  // Replacing DST must never touch SRC: refuse DST = SRC, DST inside SRC and DST containing SRC.
  if (pathWithin(dest, src.root))
    throw std::invalid_argument("the destination " + dest.string() +
                                (pathWithin(src.root, dest) ? " is" : " is inside") + " the source dataset " +
                                src.root.string());
  if (pathWithin(src.root, dest))
    throw std::invalid_argument("the destination " + dest.string() + " contains the source dataset " +
                                src.root.string() + ": replacing it would delete the source");
  Dataset meta = src;
  meta.snapshots.clear();
  if (!meta.description.empty()) meta.description += "; ";
  meta.description += "converted from format '" + src.format + "'";
  NativeWriter w(dest, meta, overwrite);
  const size_t n = src.snapshots.size();
  for (size_t i = 0; i < n; ++i) {
    ctx.throwIfCancelled();
    w.add(src.snapshots[i], loadViews(src, src.snapshots[i]));
    ctx.report(double(i + 1) / double(n), "converting");
  }
  ctx.throwIfCancelled();
  w.commit();
}

}  // namespace hl
