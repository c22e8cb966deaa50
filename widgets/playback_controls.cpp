#include "widgets/playback_controls.h"

#include <algorithm>
#include <cmath>

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QShortcut>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

namespace hl {

namespace {

QToolButton* button(QWidget* parent, QStyle::StandardPixmap icon, const QString& name, const QString& tip) {
  auto* b = new QToolButton(parent);
  b->setIcon(parent->style()->standardIcon(icon));
  b->setObjectName(name);
  b->setToolTip(tip);
  b->setAutoRaise(true);
  return b;
}

}  // namespace

PlaybackControls::PlaybackControls(QWidget* parent) : QWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  timer_ = new QTimer(this);
  first_ = button(this, QStyle::SP_MediaSkipBackward, "first", tr("First step (Home)"));
  back_ = button(this, QStyle::SP_MediaSeekBackward, "back", tr("Step back (Left)"));
  play_ = button(this, QStyle::SP_MediaPlay, "play", tr("Play / pause (Space)"));
  forward_ = button(this, QStyle::SP_MediaSeekForward, "forward", tr("Step forward (Right)"));
  last_ = button(this, QStyle::SP_MediaSkipForward, "last", tr("Last step (End)"));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("timeline");
  slider_->setPageStep(1);
  speed_ = new QDoubleSpinBox(this);
  speed_->setObjectName("speed");
  speed_->setRange(kMinSpeed, kMaxSpeed);
  speed_->setDecimals(2);
  speed_->setSingleStep(0.25);
  speed_->setSuffix(tr(" steps/s"));
  speed_->setValue(2.0);
  speed_->setToolTip(tr("Playing speed"));
  position_ = new QLabel(this);
  position_->setObjectName("position");
  label_ = new QLabel(this);
  label_->setObjectName("label");
  label_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* row = new QHBoxLayout;
  for (QToolButton* b : {first_, back_, play_, forward_, last_}) row->addWidget(b);
  row->addWidget(slider_, 1);
  row->addWidget(position_);
  row->addWidget(speed_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(label_);
  layout->addLayout(row);

  connect(first_, &QToolButton::clicked, this, [this] { setStep(0); });
  connect(back_, &QToolButton::clicked, this, &PlaybackControls::stepBack);
  connect(play_, &QToolButton::clicked, this, &PlaybackControls::togglePlay);
  connect(forward_, &QToolButton::clicked, this, &PlaybackControls::stepForward);
  connect(last_, &QToolButton::clicked, this, [this] { setStep(count_ - 1); });
  connect(slider_, &QSlider::valueChanged, this, &PlaybackControls::setStep);
  connect(speed_, &QDoubleSpinBox::valueChanged, this,
          [this](double v) { timer_->setInterval(static_cast<int>(std::lround(1000.0 / v))); });
  connect(timer_, &QTimer::timeout, this, &PlaybackControls::tick);
  timer_->setInterval(static_cast<int>(std::lround(1000.0 / speed_->value())));

  // Only while the controls (or a child) have focus, so they do not steal keys from other panels.
  const std::pair<QKeySequence, void (PlaybackControls::*)()> keys[] = {
      {QKeySequence(Qt::Key_Space), &PlaybackControls::togglePlay},
      {QKeySequence(Qt::Key_Left), &PlaybackControls::stepBack},
      {QKeySequence(Qt::Key_Right), &PlaybackControls::stepForward}};
  for (const auto& [key, slot] : keys) {
    auto* s = new QShortcut(key, this, nullptr, nullptr, Qt::WidgetWithChildrenShortcut);
    connect(s, &QShortcut::activated, this, slot);
  }
  auto* home = new QShortcut(QKeySequence(Qt::Key_Home), this, nullptr, nullptr, Qt::WidgetWithChildrenShortcut);
  connect(home, &QShortcut::activated, this, [this] { setStep(0); });
  auto* end = new QShortcut(QKeySequence(Qt::Key_End), this, nullptr, nullptr, Qt::WidgetWithChildrenShortcut);
  connect(end, &QShortcut::activated, this, [this] { setStep(count_ - 1); });
  updateUi();
}

void PlaybackControls::setStepCount(int n) {
  count_ = std::max(0, n);
  if (count_ == 0) pause();
  {
    const QSignalBlocker block(slider_);
    slider_->setRange(0, std::max(0, count_ - 1));
  }
  setStep(step_);  // clamps (and announces) a step beyond the new end
  updateUi();
}

void PlaybackControls::setStep(int step) {
  const int s = std::clamp(step, 0, std::max(0, count_ - 1));
  if (s == step_) return;
  step_ = s;
  updateUi();
  emit stepChanged(step_);
}

void PlaybackControls::play() {
  if (count_ <= 1 || isPlaying()) return;
  if (step_ >= count_ - 1) setStep(0);
  timer_->start();
  updateUi();
  emit playingChanged(true);
}

void PlaybackControls::pause() {
  if (!isPlaying()) return;
  timer_->stop();
  updateUi();
  emit playingChanged(false);
}

bool PlaybackControls::isPlaying() const { return timer_->isActive(); }

void PlaybackControls::togglePlay() {
  if (isPlaying())
    pause();
  else
    play();
}

void PlaybackControls::stepForward() { setStep(step_ + 1); }
void PlaybackControls::stepBack() { setStep(step_ - 1); }

void PlaybackControls::tick() {
  setStep(step_ + 1);
  if (step_ >= count_ - 1) pause();
}

void PlaybackControls::setSpeed(double steps_per_second) {
  if (!std::isfinite(steps_per_second)) return;
  speed_->setValue(std::clamp(steps_per_second, kMinSpeed, kMaxSpeed));
}

double PlaybackControls::speed() const { return speed_->value(); }

void PlaybackControls::setLabel(const QString& text) { label_->setText(text); }
QString PlaybackControls::label() const { return label_->text(); }
QString PlaybackControls::positionText() const { return position_->text(); }

void PlaybackControls::updateUi() {
  const bool any = count_ > 0;
  for (QWidget* w : std::initializer_list<QWidget*>{first_, back_, play_, forward_, last_, slider_}) w->setEnabled(any);
  back_->setEnabled(any && step_ > 0);
  first_->setEnabled(any && step_ > 0);
  forward_->setEnabled(any && step_ < count_ - 1);
  last_->setEnabled(any && step_ < count_ - 1);
  play_->setEnabled(count_ > 1);
  play_->setIcon(style()->standardIcon(isPlaying() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  {
    const QSignalBlocker block(slider_);
    slider_->setValue(step_);
  }
  position_->setText(any ? tr("step %1 / %2").arg(step_ + 1).arg(count_) : tr("no steps"));
}

}  // namespace hl
