#pragma once
// Transport controls for stepping through a playback run: first, back, play/pause, forward,
// last, a timeline slider, a speed box (steps per second) and "step k / n". A QTimer drives
// playing; playing from the last step restarts at the first, and playing stops at the last.
// Keys while the controls have focus: Space play/pause, Left/Right one step, Home/End.
//
//   auto* controls = new hl::PlaybackControls;
//   controls->setStepCount(static_cast<int>(run.steps.size()));
//   controls->setLabel("rhsv in world lab — stop-rule, reached home (0.22 m from home, radius 0.50 m)");
//   connect(controls, &hl::PlaybackControls::stepChanged, map, &MapView::showStep);
//
// Steps are 0-based (0 .. stepCount() - 1); the label counts from 1 as people do.

#include <QString>
#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QSlider;
class QTimer;
class QToolButton;

namespace hl {

class PlaybackControls : public QWidget {
  Q_OBJECT

 public:
  static constexpr double kMinSpeed = 0.25, kMaxSpeed = 20.0;  // steps per second

  explicit PlaybackControls(QWidget* parent = nullptr);

  // 0 disables the controls (and pauses); the step is clamped into the new range.
  void setStepCount(int n);
  int stepCount() const { return count_; }
  int step() const { return step_; }
  // Clamped to the range; emits stepChanged only when the step changes.
  void setStep(int step);

  void play();
  void pause();
  bool isPlaying() const;
  void stepForward();
  void stepBack();

  // Clamped to [kMinSpeed, kMaxSpeed]; takes effect at once while playing.
  void setSpeed(double steps_per_second);
  double speed() const;

  void setLabel(const QString& text);
  QString label() const;
  QString positionText() const;  // "step 3 / 10", "no steps"

 signals:
  void stepChanged(int step);
  void playingChanged(bool playing);

 private:
  void togglePlay();
  void tick();
  void updateUi();

  int count_ = 0;
  int step_ = 0;
  QTimer* timer_;
  QToolButton* first_;
  QToolButton* back_;
  QToolButton* play_;
  QToolButton* forward_;
  QToolButton* last_;
  QSlider* slider_;
  QDoubleSpinBox* speed_;
  QLabel* position_;
  QLabel* label_;
};

}  // namespace hl
