#pragma once
// The Playback dock: the transport controls over a run's steps, the run's outcome (stop reason
// and its meaning, reached or not, final error, steps, path, collisions, time) and small linked
// plots over the steps (distance to home, direction error, matches used, step time). The
// controls, a click in a plot and showStep() move one cursor; only the first two emit
// stepChanged (showStep is how the application follows a cursor moved elsewhere).
//
//   auto* panel = new hl::PlaybackPanel;
//   panel->setRun(run, "rhsv in world lab");
//   connect(panel, &hl::PlaybackPanel::stepChanged, workbench, &Workbench::setCursor);
//
// Summary values are QLabels named "summary_<key>" (keys in summaryKeys()), so tests and
// screen readers find them; the same words as `hominglab-cli playback` and run.json.

#include <memory>

#include <QString>
#include <QStringList>
#include <QWidget>

#include "playback/playback.h"

class QLabel;

namespace hl {

class PlaybackControls;
class StepPlots;

class PlaybackPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlaybackPanel(QWidget* parent = nullptr);

  // The run (null = none: the empty state) and what it was, e.g. "hsv in world lab".
  void setRun(std::shared_ptr<const PlaybackRun> run, const QString& title);
  void clear() { setRun(nullptr, {}); }
  const PlaybackRun* run() const { return run_.get(); }
  // Moves the cursor without emitting stepChanged.
  void showStep(int step);

  PlaybackControls* controls() const { return controls_; }
  StepPlots* plots() const { return plots_; }
  // outcome, stop_reason, final_error, steps, path, collisions, time.
  static QStringList summaryKeys();
  QString summaryText(const QString& key) const;  // "" for an unknown key

 signals:
  void stepChanged(int step);

 private:
  QLabel* value(const QString& key) const;

  std::shared_ptr<const PlaybackRun> run_;
  PlaybackControls* controls_;
  StepPlots* plots_;
  QWidget* summary_;
};

}  // namespace hl
