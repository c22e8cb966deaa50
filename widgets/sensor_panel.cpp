#include "widgets/sensor_panel.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QVBoxLayout>

#include "widgets/display_format.h"

namespace hl {

QString SensorPanel::sonarField(int k) { return QString("sonar_%1").arg(k); }

SensorPanel::SensorPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);

  auto* snap_box = new QGroupBox(tr("Snapshot"));
  auto* snap_form = new QFormLayout(snap_box);
  addRow(snap_form, tr("ID"), kId);
  addRow(snap_form, tr("Set"), kSet);
  addRow(snap_form, tr("Timestamp"), kTimestamp);
  addRow(snap_form, tr("Grid cell"), kCell);
  layout->addWidget(snap_box);

  auto* truth_box = new QGroupBox(tr("Ground truth"));
  auto* truth_form = new QFormLayout(truth_box);
  addRow(truth_form, tr("X"), kTruthX);
  addRow(truth_form, tr("Y"), kTruthY);
  addRow(truth_form, tr("Heading"), kTruthHeading);
  addRow(truth_form, tr("Tilt (roll, pitch)"), kTruthTilt);
  layout->addWidget(truth_box);

  auto* imu_box = new QGroupBox(tr("IMU and compass"));
  auto* imu_form = new QFormLayout(imu_box);
  addRow(imu_form, tr("Roll"), kImuRoll);
  addRow(imu_form, tr("Pitch"), kImuPitch);
  addRow(imu_form, tr("Compass"), kCompass);
  layout->addWidget(imu_box);

  auto* sonar_box = new QGroupBox(tr("Sonar"));
  auto* sonar_form = new QFormLayout(sonar_box);
  for (int k = 0; k < kSonarCount; ++k)
    sonar_labels_[static_cast<size_t>(k)] = addRow(sonar_form, QString("s%1").arg(k + 1), sonarField(k));
  layout->addWidget(sonar_box);
  layout->addStretch(1);

  clear();
}

QLabel* SensorPanel::addRow(QFormLayout* form, const QString& label, const QString& field) {
  auto* value = new QLabel;
  value->setObjectName(field);
  value->setTextInteractionFlags(Qt::TextSelectableByMouse);
  form->addRow(label, value);
  return value;
}

void SensorPanel::set(const QString& field, const QString& text) {
  if (auto* l = findChild<QLabel*>(field)) l->setText(text);
}

QString SensorPanel::value(const QString& field) const {
  const auto* l = findChild<QLabel*>(field);
  return l ? l->text() : QString();
}

void SensorPanel::clear() {
  for (auto* l : findChildren<QLabel*>()) {
    if (!l->objectName().isEmpty()) l->setText(absentText());
  }
}

void SensorPanel::setSnapshot(const Snapshot& s, const SonarConfig& sonar) {
  const auto text_or_absent = [](const std::string& t) { return t.empty() ? absentText() : QString::fromStdString(t); };
  set(kId, text_or_absent(s.id));
  set(kSet, text_or_absent(s.set));
  set(kTimestamp, formatSeconds(s.timestamp));
  set(kCell, s.cell ? QString("%1, %2").arg(s.cell->i).arg(s.cell->j) : absentText());

  const auto& gt = s.ground_truth;
  set(kTruthX, formatMetres(gt ? std::optional(gt->x) : std::nullopt, 3));
  set(kTruthY, formatMetres(gt ? std::optional(gt->y) : std::nullopt, 3));
  set(kTruthHeading, formatDegrees(gt ? std::optional(gt->heading) : std::nullopt));
  set(kTruthTilt, gt ? formatDegrees(gt->tilt.roll) + ", " + formatDegrees(gt->tilt.pitch) : absentText());

  set(kImuRoll, formatDegrees(s.imu ? std::optional(s.imu->roll) : std::nullopt));
  set(kImuPitch, formatDegrees(s.imu ? std::optional(s.imu->pitch) : std::nullopt));
  set(kCompass, formatDegrees(s.compass));

  for (int k = 0; k < kSonarCount; ++k) {
    const auto i = static_cast<size_t>(k);
    set(sonarField(k), formatMetres(s.sonar ? std::optional((*s.sonar)[i]) : std::nullopt));
    // The row label carries the transducer's direction, which depends on the dataset.
    auto* form = qobject_cast<QFormLayout*>(sonar_labels_[i]->parentWidget()->layout());
    if (auto* label = form ? qobject_cast<QLabel*>(form->labelForField(sonar_labels_[i])) : nullptr)
      label->setText(QString("s%1 (%2)").arg(k + 1).arg(formatDegrees(sonar.angles[i], 0)));
  }
}

}  // namespace hl
