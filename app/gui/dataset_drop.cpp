#include "dataset_drop.h"

#include <QFileInfo>
#include <QMimeData>
#include <QUrl>

namespace hl::gui {

QString datasetDirFromMime(const QMimeData& mime) {
  if (!mime.hasUrls()) return {};
  for (const QUrl& url : mime.urls()) {
    if (!url.isLocalFile()) continue;
    const QFileInfo info(url.toLocalFile());
    if (info.isDir()) return info.absoluteFilePath();
    if (info.isFile()) return info.absolutePath();
  }
  return {};
}

}  // namespace hl::gui
