// hominglab-cli convert SRC DST: any supported format in, the native format out. Also the
// --format/--spacing/... options every command that opens a dataset shares.
#include <ostream>

#include "commands.h"
#include "dataset/import_convert.h"
#include "dataset/load.h"
#include "dataset/load_option_table.h"
#include "parse.h"
#include "progress.h"
#include "util/errors.h"

namespace hl::cli {

void addLoadOptions(CLI::App& app, LoadFlags& f) {
  f.flags.mention_set = false;  // the commands' --set is for homing and feature options
  f.flags.add(app, loadOptionTable(), f.target);
}

LoadOptions LoadFlags::options() const {
  flags.apply();
  return target;
}

Dataset LoadFlags::load(const std::string& path, Io io) const {
  Dataset ds = loadDataset(path, options(), JobContext(io.cancel, {}));
  for (const std::string& w : ds.warnings) io.err << "warning: " << w << '\n';
  return ds;
}

int runConvert(const std::vector<std::string>& args, Io io) {
  CLI::App app{
      "Write a dataset of any supported format as a native dataset (dataset.yaml, snapshots.csv, PNGs).\n"
      "Views that importers compute (pan stacks, stereo depth, unwrapped panoramas) are written as images.\n"
      "An interrupted or failed run leaves nothing at DST."};
  app.name(args.empty() ? "convert" : args[0]);
  std::string src, dst;
  bool force = false, quiet = false;
  LoadFlags flags;
  app.add_option("SRC", src, "dataset folder to read")->required();
  app.add_option("DST", dst, "native dataset folder to write")->required();
  addLoadOptions(app, flags);
  app.add_flag("--force", force, "replace an existing DST");
  app.add_flag("--quiet,-q", quiet, "no progress on stderr");
  if (auto rc = parseArgs(app, args, io)) return *rc;
  try {
    const Dataset ds = flags.load(src, io);
    reportStaleRemoved("convert", dst, io);
    Progress progress("convert", io, quiet);
    convertToNative(ds, dst, force, JobContext(io.cancel, progress.fn()));
    progress.done();
    io.out << "wrote " << ds.snapshots.size() << " snapshots (" << ds.format << ") to " << dst << "\n";
    return kExitOk;
  } catch (const Cancelled&) {
    io.err << "interrupted: nothing written to " << dst << "\n";
    return kExitInterrupted;
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
