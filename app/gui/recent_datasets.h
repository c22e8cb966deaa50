#pragma once
// The most recently opened dataset folders, newest first, kept in QSettings. Folders that
// no longer exist are pruned whenever the list is read.
//
//   hl::gui::RecentDatasets recent(&settings);
//   recent.add("/data/lab-stereo");
//   for (const QString& p : recent.paths()) menu->addAction(p);

#include <QString>
#include <QStringList>

class QSettings;

namespace hl::gui {

class RecentDatasets {
 public:
  static constexpr int kMaxEntries = 8;
  static constexpr const char* kSettingsKey = "recentDatasets";

  // `settings` is not owned and must outlive this object.
  explicit RecentDatasets(QSettings* settings);

  // Existing folders, newest first, at most kMaxEntries (prunes the stored list as a side effect).
  QStringList paths() const;
  // Moves (or puts) `path` to the front, as an absolute clean path.
  void add(const QString& path);
  void remove(const QString& path);
  void clear();

  // The pure rule: `path` first, no duplicates, missing folders dropped, at most `max` entries.
  static QStringList prune(const QStringList& paths, int max);

 private:
  QStringList stored() const;
  void store(const QStringList& paths) const;

  QSettings* settings_;
};

}  // namespace hl::gui
