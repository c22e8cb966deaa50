// The playback transport: clamping, signals, stepping, keys, and timer-driven playing that
// stops at the last step.
#include <gtest/gtest.h>

#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QToolButton>

#include "widgets/playback_controls.h"

namespace hl {
namespace {

TEST(PlaybackControls, EmptyIsDisabled) {
  PlaybackControls c;
  EXPECT_EQ(c.stepCount(), 0);
  EXPECT_EQ(c.step(), 0);
  EXPECT_EQ(c.positionText(), "no steps");
  EXPECT_FALSE(c.findChild<QToolButton*>("play")->isEnabled());
  EXPECT_FALSE(c.findChild<QSlider*>("timeline")->isEnabled());
  QSignalSpy playing(&c, &PlaybackControls::playingChanged);
  c.play();
  EXPECT_FALSE(c.isPlaying());
  EXPECT_EQ(playing.count(), 0);
}

TEST(PlaybackControls, SetStepClampsAndEmitsOnce) {
  PlaybackControls c;
  QSignalSpy spy(&c, &PlaybackControls::stepChanged);
  c.setStepCount(5);
  EXPECT_EQ(spy.count(), 0);  // step 0 is still valid
  c.setStep(3);
  ASSERT_EQ(spy.count(), 1);
  EXPECT_EQ(spy.takeFirst().at(0).toInt(), 3);
  c.setStep(3);
  EXPECT_EQ(spy.count(), 0);
  c.setStep(99);
  ASSERT_EQ(spy.count(), 1);
  EXPECT_EQ(spy.takeFirst().at(0).toInt(), 4);
  EXPECT_EQ(c.positionText(), "step 5 / 5");
  EXPECT_EQ(c.findChild<QSlider*>("timeline")->value(), 4);
  c.setStep(-7);
  EXPECT_EQ(c.step(), 0);
  EXPECT_EQ(spy.count(), 1);
  // Shrinking the run pulls the step back into range.
  c.setStep(4);
  spy.clear();
  c.setStepCount(2);
  EXPECT_EQ(c.step(), 1);
  ASSERT_EQ(spy.count(), 1);
  EXPECT_EQ(spy.takeFirst().at(0).toInt(), 1);
}

TEST(PlaybackControls, StepForwardBackAndButtons) {
  PlaybackControls c;
  c.setStepCount(3);
  QSignalSpy spy(&c, &PlaybackControls::stepChanged);
  c.stepBack();  // at 0 already
  EXPECT_EQ(spy.count(), 0);
  c.stepForward();
  c.stepForward();
  c.stepForward();  // at the end already
  EXPECT_EQ(c.step(), 2);
  EXPECT_EQ(spy.count(), 2);
  c.stepBack();
  EXPECT_EQ(c.step(), 1);
  QTest::mouseClick(c.findChild<QToolButton*>("first"), Qt::LeftButton);
  EXPECT_EQ(c.step(), 0);
  QTest::mouseClick(c.findChild<QToolButton*>("last"), Qt::LeftButton);
  EXPECT_EQ(c.step(), 2);
  c.findChild<QSlider*>("timeline")->setValue(1);
  EXPECT_EQ(c.step(), 1);
}

TEST(PlaybackControls, KeysWhenFocused) {
  PlaybackControls c;
  c.setStepCount(4);
  c.show();
  c.activateWindow();
  c.setFocus();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&c));
  QTest::keyClick(&c, Qt::Key_Right);
  EXPECT_EQ(c.step(), 1);
  QTest::keyClick(&c, Qt::Key_End);
  EXPECT_EQ(c.step(), 3);
  QTest::keyClick(&c, Qt::Key_Left);
  EXPECT_EQ(c.step(), 2);
  QTest::keyClick(&c, Qt::Key_Home);
  EXPECT_EQ(c.step(), 0);
  QTest::keyClick(&c, Qt::Key_Space);
  EXPECT_TRUE(c.isPlaying());
  QTest::keyClick(&c, Qt::Key_Space);
  EXPECT_FALSE(c.isPlaying());
}

TEST(PlaybackControls, PlayAdvancesAndStopsAtTheEnd) {
  PlaybackControls c;
  c.setStepCount(4);
  c.setSpeed(100);  // clamped
  EXPECT_DOUBLE_EQ(c.speed(), PlaybackControls::kMaxSpeed);
  c.setSpeed(0.01);
  EXPECT_DOUBLE_EQ(c.speed(), PlaybackControls::kMinSpeed);
  c.setSpeed(20);
  QSignalSpy steps(&c, &PlaybackControls::stepChanged), playing(&c, &PlaybackControls::playingChanged);
  c.play();
  EXPECT_TRUE(c.isPlaying());
  ASSERT_EQ(playing.count(), 1);
  EXPECT_TRUE(playing.at(0).at(0).toBool());
  ASSERT_TRUE(playing.wait(3000));  // 3 steps at 20 per second
  EXPECT_FALSE(c.isPlaying());
  EXPECT_FALSE(playing.at(1).at(0).toBool());
  EXPECT_EQ(c.step(), 3);
  ASSERT_EQ(steps.count(), 3);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(steps.at(k).at(0).toInt(), k + 1);
  // Playing from the end restarts at the first step.
  steps.clear();
  c.play();
  ASSERT_GE(steps.count(), 1);
  EXPECT_EQ(steps.at(0).at(0).toInt(), 0);
  c.pause();
  EXPECT_FALSE(c.isPlaying());
  EXPECT_LT(c.step(), 3);
}

TEST(PlaybackControls, Label) {
  PlaybackControls c;
  c.setLabel("rhsv in world lab — stop-rule, not home (1.01 m from home, radius 0.50 m)");
  EXPECT_EQ(c.label(), "rhsv in world lab — stop-rule, not home (1.01 m from home, radius 0.50 m)");
}

}  // namespace
}  // namespace hl
