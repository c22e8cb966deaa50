#pragma once
// The command line of `hominglab`:
//   hominglab [DATASET_DIR] [--select ID] [--screenshot FILE.png] [load options]
// The load options are hominglab-cli's (--format, --spacing, --intrinsics, --baseline, ...),
// for recordings whose folder does not say everything (e.g. a stereo pair's calibration).
//
//   hl::gui::CommandLine cl = hl::gui::parseCommandLine(app.arguments());
//   if (!cl.error.isEmpty()) { print(cl.error); return 2; }

#include <QString>
#include <QStringList>

#include "dataset/import_options.h"

namespace hl::gui {

struct CommandLine {
  QString dataset;     // folder to open at start; empty for none
  QString select;      // snapshot id to select once the dataset is open
  QString screenshot;  // PNG to write once the first snapshot is shown, then exit
  LoadOptions load;    // how to open `dataset`
  bool help = false;
  bool version = false;
  QString help_text;  // the usage, for --help and errors
  QString error;      // non-empty when the arguments are wrong
};

// `arguments` includes the program name first, as QCoreApplication::arguments() does.
CommandLine parseCommandLine(const QStringList& arguments);

}  // namespace hl::gui
