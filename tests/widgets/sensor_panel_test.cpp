#include "widgets/sensor_panel.h"

#include <gtest/gtest.h>

#include "geometry/angles.h"
#include "sample_dataset.h"
#include "widgets/display_format.h"

namespace hl {
namespace {

const QString kDash = QString::fromUtf8("\u2014");

TEST(DisplayFormat, AbsentAndPresent) {
  EXPECT_EQ(absentText(), kDash);
  EXPECT_EQ(formatDegrees(std::nullopt), kDash);
  EXPECT_EQ(formatDegrees(std::numeric_limits<double>::quiet_NaN()), kDash);
  EXPECT_EQ(formatDegrees(deg2rad(30.0)), QString::fromUtf8("30.0°"));
  EXPECT_EQ(formatDegrees(deg2rad(-2.54), 2), QString::fromUtf8("-2.54°"));
  EXPECT_EQ(formatMetres(1.234), "1.23 m");
  EXPECT_EQ(formatSeconds(12.0), "12.000 s");
}

TEST(SensorPanel, AbsentValuesShowADash) {
  SensorPanel p;
  Snapshot s;
  s.id = "bare";
  p.setSnapshot(s, SonarConfig::pioneer3at());
  EXPECT_EQ(p.value(SensorPanel::kId), "bare");
  for (const char* f : {SensorPanel::kSet, SensorPanel::kTimestamp, SensorPanel::kTruthX, SensorPanel::kTruthY,
                        SensorPanel::kTruthHeading, SensorPanel::kTruthTilt, SensorPanel::kCell, SensorPanel::kImuRoll,
                        SensorPanel::kImuPitch, SensorPanel::kCompass})
    EXPECT_EQ(p.value(f), kDash) << f;
  for (int k = 0; k < kSonarCount; ++k) EXPECT_EQ(p.value(SensorPanel::sonarField(k)), kDash) << k;
  EXPECT_TRUE(p.value("no_such_field").isEmpty());
}

TEST(SensorPanel, PresentValuesAreFormatted) {
  SensorPanel p;
  const Snapshot s = test::sampleSnapshot(0);  // every reading present
  p.setSnapshot(s, SonarConfig::pioneer3at());
  EXPECT_EQ(p.value(SensorPanel::kId), "s0");
  EXPECT_EQ(p.value(SensorPanel::kSet), "home");
  EXPECT_EQ(p.value(SensorPanel::kImuRoll), QString::fromUtf8("2.5°"));
  EXPECT_EQ(p.value(SensorPanel::kImuPitch), QString::fromUtf8("-1.5°"));
  EXPECT_EQ(p.value(SensorPanel::kCompass), QString::fromUtf8("30.0°"));
  EXPECT_EQ(p.value(SensorPanel::kTimestamp), "100.000 s");
  EXPECT_EQ(p.value(SensorPanel::kTruthX), "0.000 m");
  EXPECT_EQ(p.value(SensorPanel::kTruthHeading), QString::fromUtf8("0.0°"));
  EXPECT_EQ(p.value(SensorPanel::kCell), "0, 0");
  EXPECT_EQ(p.value(SensorPanel::sonarField(0)), "0.50 m");
  EXPECT_EQ(p.value(SensorPanel::sonarField(15)), "4.25 m");
}

TEST(SensorPanel, ClearResetsEverything) {
  SensorPanel p;
  p.setSnapshot(test::sampleSnapshot(0), SonarConfig::pioneer3at());
  p.clear();
  EXPECT_EQ(p.value(SensorPanel::kId), kDash);
  EXPECT_EQ(p.value(SensorPanel::kCompass), kDash);
  EXPECT_EQ(p.value(SensorPanel::sonarField(3)), kDash);
}

}  // namespace
}  // namespace hl
