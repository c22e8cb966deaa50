#include "recent_datasets.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace hl::gui {

namespace {
QString normalise(const QString& path) { return QDir::cleanPath(QFileInfo(path).absoluteFilePath()); }
}  // namespace

RecentDatasets::RecentDatasets(QSettings* settings) : settings_(settings) {}

QStringList RecentDatasets::prune(const QStringList& paths, int max) {
  QStringList out;
  for (const QString& p : paths) {
    if (out.size() >= max) break;
    const QString n = normalise(p);
    if (!p.isEmpty() && !out.contains(n) && QFileInfo(n).isDir()) out << n;
  }
  return out;
}

QStringList RecentDatasets::stored() const { return settings_->value(kSettingsKey).toStringList(); }

void RecentDatasets::store(const QStringList& paths) const { settings_->setValue(kSettingsKey, paths); }

QStringList RecentDatasets::paths() const {
  const QStringList before = stored();
  const QStringList after = prune(before, kMaxEntries);
  if (after != before) store(after);
  return after;
}

void RecentDatasets::add(const QString& path) {
  QStringList list = stored();
  list.prepend(normalise(path));
  store(prune(list, kMaxEntries));
}

void RecentDatasets::remove(const QString& path) {
  QStringList list = stored();
  list.removeAll(normalise(path));
  store(list);
}

void RecentDatasets::clear() { settings_->remove(kSettingsKey); }

}  // namespace hl::gui
