#pragma once
// The non-image readings of one snapshot: timestamp, ground-truth pose, grid cell, IMU roll
// and pitch, compass, and the sonar ring. Absent values show as "—". Each value is a label
// whose text can be read back by field name (used by tests and for copy and paste).
//
//   auto* panel = new hl::SensorPanel;
//   panel->setSnapshot(ds.snapshots[i], ds.sonar);
//   QString roll = panel->value(hl::SensorPanel::kImuRoll);     // "2.0°"

#include <array>

#include <QString>
#include <QWidget>

#include "dataset/dataset.h"

class QLabel;
class QFormLayout;

namespace hl {

class SensorPanel : public QWidget {
  Q_OBJECT

 public:
  // Field names for value().
  static constexpr const char* kId = "id";
  static constexpr const char* kSet = "set";
  static constexpr const char* kTimestamp = "timestamp";
  static constexpr const char* kTruthX = "truth_x";
  static constexpr const char* kTruthY = "truth_y";
  static constexpr const char* kTruthHeading = "truth_heading";
  static constexpr const char* kTruthTilt = "truth_tilt";
  static constexpr const char* kCell = "cell";
  static constexpr const char* kImuRoll = "imu_roll";
  static constexpr const char* kImuPitch = "imu_pitch";
  static constexpr const char* kCompass = "compass";
  // Field of sonar k (0-based, as in SonarRanges). On screen, as in snapshots.csv, they count from 1.
  static QString sonarField(int k);

  explicit SensorPanel(QWidget* parent = nullptr);

  void setSnapshot(const Snapshot& snapshot, const SonarConfig& sonar);
  // Every value back to "—".
  void clear();
  // Text currently shown for a field; empty for an unknown field.
  QString value(const QString& field) const;

 private:
  QLabel* addRow(QFormLayout* form, const QString& label, const QString& field);
  void set(const QString& field, const QString& text);

  std::array<QLabel*, kSonarCount> sonar_labels_{};
};

}  // namespace hl
