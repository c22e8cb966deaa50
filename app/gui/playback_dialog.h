#pragma once
// Run > Playback: where a playbacks (a synthetic world, or the open grid
// dataset), from which start pose to which home, and with which method. The other playback
// options (steps, noise, seed, extractor) come from the options panel.
//
//   PlaybackDialog d(dataset, home_index, options_panel->options(), this);
//   if (d.exec() == QDialog::Accepted) workbench->runPlayback(d.request());

#include <memory>

#include <QDialog>

#include "dataset/dataset.h"
#include "workbench_jobs.h"

class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace hl::gui {

class PlaybackDialog : public QDialog {
  Q_OBJECT

 public:
  PlaybackDialog(std::shared_ptr<const Dataset> dataset, int home, PlaybackOptions options, QWidget* parent = nullptr);
  PlaybackRequest request() const;

  QComboBox* environmentBox() const { return environment_; }

 private:
  void environmentChanged();

  std::shared_ptr<const Dataset> dataset_;
  PlaybackOptions options_;
  QComboBox* environment_;
  QComboBox* view_;
  QSpinBox* world_seed_;
  QComboBox* method_;
  QComboBox* home_id_;
  QDoubleSpinBox *home_x_, *home_y_, *home_heading_;
  QDoubleSpinBox *start_x_, *start_y_, *start_heading_, *start_roll_, *start_pitch_;
};

}  // namespace hl::gui
