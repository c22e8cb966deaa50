#pragma once
// Options remembered per dataset: opening a dataset restores the options last used on it;
// a dataset opened for the first time keeps the options in use, and the window says they were
// carried over (an extractor chosen for one recording silently applied to the next was
// confusing). Kept in the window's QSettings under "datasets/<hash of the folder>".
//
//   DatasetOptions memory(settings);
//   memory.save(old_path, *options_panel);                       // leaving a dataset
//   QString origin = memory.restore(new_path, "lab-stereo", *options_panel);
//   // "options remembered for this dataset" or "options carried over from lab-stereo"

#include <QSettings>
#include <QString>

namespace hl {
class OptionsPanel;
}

namespace hl::gui {

class DatasetOptions {
 public:
  explicit DatasetOptions(QSettings* settings) : settings_(settings) {}

  void save(const QString& dataset_path, const OptionsPanel& panel);
  // Restores what was saved for the dataset (and says so), or leaves the panel as it is and
  // names where its options came from (`previous`: the dataset open before, "" for none).
  QString restore(const QString& dataset_path, const QString& previous, OptionsPanel& panel);
  bool has(const QString& dataset_path) const;

 private:
  static QString group(const QString& dataset_path);
  QSettings* settings_;
};

}  // namespace hl::gui
