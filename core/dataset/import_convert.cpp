#include "dataset/import_convert.h"

#include "dataset/load.h"
#include "dataset/native_format.h"

namespace hl {

namespace fs = std::filesystem;

void convertToNative(const Dataset& src, const fs::path& dest, bool overwrite, const JobContext& ctx) {
  std::error_code ec;
  if (fs::exists(dest, ec) && fs::equivalent(dest, src.root, ec))
    throw std::invalid_argument("the destination " + dest.string() + " is the source dataset");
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
