#include "command_line.h"

#include <QCommandLineParser>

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
