#include "command_line.h"

#include <algorithm>

#include <QCommandLineParser>

#include "dataset/load.h"
#include "util/csv.h"

namespace hl::gui {

CommandLine parseCommandLine(const QStringList& arguments) {
  QCommandLineParser p;
  p.setApplicationDescription("HomingLab: visual homing workbench.");
  const QCommandLineOption help_opt = p.addHelpOption();
  const QCommandLineOption version_opt = p.addVersionOption();
  const QCommandLineOption select_opt("select", "Select the snapshot with this id.", "ID");
  const QCommandLineOption shot_opt("screenshot",
                                    "Write the main window, once the dataset and its first snapshot are shown, "
                                    "to FILE (PNG) and exit.",
                                    "FILE");
  p.addOption(select_opt);
  p.addOption(shot_opt);
  QString formats;
  for (const auto& f : datasetFormats()) formats += (formats.isEmpty() ? "" : ", ") + QString::fromStdString(f);
  const QCommandLineOption format_opt("format", "Force a dataset format: " + formats + ".", "FORMAT");
  const QCommandLineOption spacing_opt("spacing", "bielefeld: grid cell spacing in m.", "M");
  const QCommandLineOption intr_opt("intrinsics", "rgbd-poses, tum-rgbd, stereo-pair, euroc: FX,FY,CX,CY in px.",
                                    "FX,FY,CX,CY");
  const QCommandLineOption depth_opt("depth-scale", "rgbd-poses, tum-rgbd: metres per depth unit.", "M");
  const QCommandLineOption base_opt("baseline", "stereo-pair: baseline in m.", "M");
  const QCommandLineOption gap_opt("max-gap", "tum-rgbd, euroc: largest time gap when pairing, s.", "S");
  const QCommandLineOption axes_opt("imu-axes", "tum-rgbd, euroc: sensor axes giving robot x,y,z.", "AXES");
  for (const auto* o : {&format_opt, &spacing_opt, &intr_opt, &depth_opt, &base_opt, &gap_opt, &axes_opt})
    p.addOption(*o);
  p.addPositionalArgument("DATASET_DIR", "Dataset folder to open.", "[DATASET_DIR]");

  CommandLine cl;
  const bool ok = p.parse(arguments);
  // Parsed before QCoreApplication exists, so Qt cannot name the program itself.
  cl.help_text = p.helpText().replace("<executable_name>", "hominglab");
  if (!ok) {
    cl.error = p.errorText();
    return cl;
  }
  cl.help = p.isSet(help_opt) || p.isSet("help-all");
  cl.version = p.isSet(version_opt);
  cl.select = p.value(select_opt);
  cl.screenshot = p.value(shot_opt);
  // Load options, checked as the CLI checks them.
  auto number = [&](const QCommandLineOption& o, std::optional<double>& out) {
    if (!p.isSet(o)) return;
    const auto v = parseNumber(p.value(o).toStdString());
    if (!v) cl.error = "--" + o.names().front() + ": '" + p.value(o) + "' is not a number";
    out = v;
  };
  if (p.isSet(format_opt)) {
    cl.load.format = p.value(format_opt).toStdString();
    const auto names = datasetFormats();
    if (cl.load.format != "auto" && std::find(names.begin(), names.end(), cl.load.format) == names.end())
      cl.error = "--format: unknown format '" + p.value(format_opt) + "' (" + formats + ")";
  }
  number(spacing_opt, cl.load.spacing_m);
  number(depth_opt, cl.load.depth_scale_m);
  number(base_opt, cl.load.baseline_m);
  std::optional<double> gap;
  number(gap_opt, gap);
  if (gap) cl.load.max_time_gap_s = *gap;
  if (p.isSet(axes_opt)) cl.load.imu_axes = p.value(axes_opt).toStdString();
  if (p.isSet(intr_opt)) {
    const QStringList parts = p.value(intr_opt).split(',');
    std::vector<double> v;
    for (const auto& s : parts)
      if (auto x = parseNumber(s.toStdString())) v.push_back(*x);
    if (parts.size() != 4 || v.size() != 4)
      cl.error = "--intrinsics: expected FX,FY,CX,CY, got '" + p.value(intr_opt) + "'";
    else
      cl.load.intrinsics = LoadIntrinsics{v[0], v[1], v[2], v[3]};
  }
  if (const std::string problem = cl.load.check(); cl.error.isEmpty() && !problem.empty())
    cl.error = QString::fromStdString(problem);
  if (!cl.error.isEmpty()) return cl;
  const QStringList pos = p.positionalArguments();
  if (pos.size() > 1) {
    cl.error = "expected at most one dataset folder, got " + QString::number(pos.size());
  } else if (!pos.isEmpty()) {
    cl.dataset = pos.front();
  }
  if (cl.error.isEmpty() && !cl.select.isEmpty() && cl.dataset.isEmpty()) cl.error = "--select needs a DATASET_DIR";
  return cl;
}

}  // namespace hl::gui
