#include "dataset_options.h"

#include <QCryptographicHash>
#include <QFileInfo>

#include "widgets/options_panel.h"

namespace hl::gui {

QString DatasetOptions::group(const QString& dataset_path) {
  // QSettings keys cannot hold a path ('/' nests groups): the folder's hash names the group.
  const QString path = QFileInfo(dataset_path).absoluteFilePath();
  return "datasets/" + QCryptographicHash::hash(path.toUtf8(), QCryptographicHash::Sha1).toHex().left(16);
}

bool DatasetOptions::has(const QString& dataset_path) const {
  settings_->beginGroup(group(dataset_path));
  const bool saved = settings_->contains("path");
  settings_->endGroup();
  return saved;
}

void DatasetOptions::save(const QString& dataset_path, const OptionsPanel& panel) {
  if (dataset_path.isEmpty()) return;
  settings_->beginGroup(group(dataset_path));
  settings_->setValue("path", QFileInfo(dataset_path).absoluteFilePath());  // for people reading the file
  panel.save(*settings_);
  settings_->endGroup();
}

QString DatasetOptions::restore(const QString& dataset_path, const QString& previous, OptionsPanel& panel) {
  if (has(dataset_path)) {
    settings_->beginGroup(group(dataset_path));
    panel.restore(*settings_);
    settings_->endGroup();
    return QObject::tr("options remembered for this dataset");
  }
  return previous.isEmpty() ? QObject::tr("options of the last session")
                            : QObject::tr("options carried over from %1").arg(previous);
}

}  // namespace hl::gui
