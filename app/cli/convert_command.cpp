// hominglab-cli convert SRC DST: any supported format in, the native format out. Also the
// --format/--spacing/... options every command that opens a dataset shares.
#include <ostream>

#include "commands.h"
#include "util/errors.h"
#include "dataset/import_convert.h"
#include "dataset/load.h"
#include "parse.h"

namespace hl::cli {

void addLoadOptions(CLI::App& app, LoadFlags& f) {
  std::string formats;
  for (const auto& n : datasetFormats()) formats += (formats.empty() ? "" : ", ") + n;
  app.add_option("--format", f.format, "force a format instead of detecting it: " + formats)->capture_default_str();
  app.add_option("--spacing", f.spacing, "bielefeld: grid cell spacing in m (else grid.yaml)");
  app.add_option("--intrinsics", f.intrinsics, "rgbd-poses, tum-rgbd, stereo-pair, euroc: FX,FY,CX,CY in px");
  app.add_option("--depth-scale", f.depth_scale, "rgbd-poses, tum-rgbd: metres per depth unit");
  app.add_option("--baseline", f.baseline, "stereo-pair: baseline in m");
  app.add_option("--max-gap", f.max_gap, "tum-rgbd, euroc: largest time gap when pairing, s")->capture_default_str();
  app.add_option("--imu-axes", f.imu_axes, "tum-rgbd, euroc: sensor axes giving robot x,y,z, e.g. z,-x,-y");
}

LoadOptions LoadFlags::options() const {
  LoadOptions o;
  o.format = format;
  o.spacing_m = spacing;
  o.depth_scale_m = depth_scale;
  o.baseline_m = baseline;
  o.max_time_gap_s = max_gap;
  o.imu_axes = imu_axes;
  if (!intrinsics.empty()) {
    const auto v = parseNumbers(intrinsics, "--intrinsics", 4, 4);
    o.intrinsics = LoadIntrinsics{v[0], v[1], v[2], v[3]};
  }
  return o;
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
    const Dataset ds = loadDataset(src, flags.options());
    const JobContext ctx(io.cancel, [&](double f, std::string_view) {
      if (!quiet) io.err << "\rconvert: " << static_cast<int>(f * 100) << " %" << std::flush;
    });
    convertToNative(ds, dst, force, ctx);
    if (!quiet) io.err << "\n";
    io.out << "wrote " << ds.snapshots.size() << " snapshots (" << ds.format << ") to " << dst << "\n";
    return kExitOk;
  } catch (const Cancelled&) {
    io.err << "\ninterrupted: nothing written to " << dst << "\n";
    return kExitInterrupted;
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
