#pragma once
// What a drag and drop onto the window means: the dataset folder of the first local URL
// (a folder itself, or the folder of a file dropped from inside a dataset, like dataset.yaml).
//
//   if (QString dir = hl::gui::datasetDirFromMime(*event->mimeData()); !dir.isEmpty()) open(dir);

#include <QString>

class QMimeData;

namespace hl::gui {

// Empty when the data holds no local file or folder.
QString datasetDirFromMime(const QMimeData& mime);

}  // namespace hl::gui
