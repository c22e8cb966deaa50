#pragma once
// Opening a saved playback run (trajectory.csv + run.json, as `hominglab-cli playback` and
// the GUI write them) as a PlaybackJob. The run's world is rebuilt from the options in
// run.json (world, world seed, view and size, seed), so every step's view can be rendered
// again; a grid run is rebuilt when the open dataset is the run's (same root folder). Without
// either the trajectory still shows, but the steps' views cannot.
//
//   PlaybackJob job = loadSavedRun("runs/rhsv-1", open_dataset);

#include <memory>

#include <QString>

#include "workbench_jobs.h"

namespace hl::gui {

// Throws hl::DatasetError naming the file and field for a malformed run.
PlaybackJob loadSavedRun(const QString& dir, const std::shared_ptr<const Dataset>& open_dataset);

}  // namespace hl::gui
